#include "jl2p/nn/embedding.hpp"

#include "jl2p/util/error.hpp"

namespace jl2p::nn {

Embedding::Embedding(ParameterLayout& layout, const std::string& name, Index vocabulary_size,
                     Index dim, bool trainable)
    : vocabulary_(vocabulary_size),
      dim_(dim),
      weight_(layout.add(name + ".weight", dim, vocabulary_size, trainable)) {}

template <typename Scalar>
void Embedding::initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const {
  init.normal(params[weight_], 1.0);
}

template <typename Scalar>
void Embedding::forward(const ParameterBuffer<Scalar>& params, std::span<const std::int32_t> ids,
                        Matrix<Scalar>& out) const {
  const auto table = params[weight_];
  out.resize(dim_, static_cast<Index>(ids.size()));
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (ids[k] < 0 || ids[k] >= vocabulary_) {
      throw InputError("embedding", "token id " + std::to_string(ids[k]) +
                                        " is outside the vocabulary of " +
                                        std::to_string(vocabulary_) + " words");
    }
    out.col(static_cast<Index>(k)) = table.col(ids[k]);
  }
}

template <typename Scalar>
void Embedding::backward(std::span<const std::int32_t> ids,
                         const Eigen::Ref<const Matrix<Scalar>>& d_out,
                         ParameterBuffer<Scalar>& grads) const {
  if (!grads.layout().entry(weight_).trainable) return;
  auto table = grads[weight_];
  for (std::size_t k = 0; k < ids.size(); ++k) {
    table.col(ids[k]) += d_out.col(static_cast<Index>(k));
  }
}

#define JL2P_INSTANTIATE_EMBEDDING(S)                                                           \
  template void Embedding::initialize<S>(ParameterBuffer<S>&, ParameterInitializer&) const;     \
  template void Embedding::forward<S>(const ParameterBuffer<S>&, std::span<const std::int32_t>, \
                                      Matrix<S>&) const;                                        \
  template void Embedding::backward<S>(std::span<const std::int32_t>,                           \
                                       const Eigen::Ref<const Matrix<S>>&, ParameterBuffer<S>&) \
      const;
JL2P_INSTANTIATE_EMBEDDING(float)
JL2P_INSTANTIATE_EMBEDDING(double)
#undef JL2P_INSTANTIATE_EMBEDDING

}  // namespace jl2p::nn
