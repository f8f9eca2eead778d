#include "jl2p/nn/parameters.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace jl2p::nn {

ParamId ParameterLayout::add(const std::string& name, Index rows, Index cols, bool trainable) {
  if (rows <= 0 || cols <= 0) {
    throw std::logic_error("ParameterLayout: tensor '" + name + "' has an empty shape");
  }
  if (find(name)) throw std::logic_error("ParameterLayout: duplicate tensor name '" + name + "'");
  const Index offset = (buffer_size_ + kTensorAlignment - 1) / kTensorAlignment * kTensorAlignment;
  entries_.push_back({name, rows, cols, offset, trainable});
  total_size_ += rows * cols;
  buffer_size_ = offset + rows * cols;
  return ParamId{entries_.size() - 1};
}

std::optional<ParamId> ParameterLayout::find(const std::string& name) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].name == name) return ParamId{i};
  }
  return std::nullopt;
}

Index ParameterLayout::trainable_size() const {
  Index n = 0;
  for (const ParameterEntry& e : entries_) n += e.trainable ? e.size() : 0;
  return n;
}

double ParameterInitializer::next_unit() {
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;
}

template <typename Scalar>
void ParameterInitializer::uniform(MatrixMap<Scalar> tensor, double bound) {
  for (Index i = 0; i < tensor.size(); ++i) {
    tensor.data()[i] = static_cast<Scalar>((2.0 * next_unit() - 1.0) * bound);
  }
}

template <typename Scalar>
void ParameterInitializer::normal(MatrixMap<Scalar> tensor, double stddev) {
  for (Index i = 0; i < tensor.size(); ++i) {
    const double u1 = 1.0 - next_unit();  // in (0, 1]
    const double u2 = next_unit();
    tensor.data()[i] = static_cast<Scalar>(stddev * std::sqrt(-2.0 * std::log(u1)) *
                                           std::cos(2.0 * std::numbers::pi * u2));
  }
}

template void ParameterInitializer::uniform<float>(MatrixMap<float>, double);
template void ParameterInitializer::uniform<double>(MatrixMap<double>, double);
template void ParameterInitializer::normal<float>(MatrixMap<float>, double);
template void ParameterInitializer::normal<double>(MatrixMap<double>, double);

}  // namespace jl2p::nn
