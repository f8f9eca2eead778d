// The weights of a network as one contiguous buffer, addressed by name.
//
// A ParameterLayout lists every tensor of a model (name, shape, offset into the flat buffer,
// trainable or frozen). ParameterBuffer is a flat array of that layout's size: the same type
// holds the weights, their gradients and the optimiser's moments, so the optimiser, gradient
// clipping, the thread reduction and checkpointing are single loops over contiguous memory
// (llm.c style), and the model file walks `layout().entries()` to save weights by name.
// Each tensor is a column-major (rows x cols) matrix; a Linear weight is (out x in) like
// PyTorch's, an embedding table is (dim x vocab), i.e. one column per token. Every tensor starts
// on a 64-byte boundary (the buffer is 64-byte aligned and offsets are multiples of 16 scalars;
// the gaps hold zeros), where the AVX-512 kernels read it fastest (jl2p/nn/kernels.hpp) and
// where it sits in every run, so vectorised loops split it alike and results do not depend on
// where the allocator put it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "jl2p/nn/tensor.hpp"

namespace jl2p::nn {

// Handle of one tensor in a ParameterLayout.
struct ParamId {
  std::size_t index = 0;
};

struct ParameterEntry {
  std::string name;  // dotted path, PyTorch-style: "pe.lstm.weight_ih_l0"
  Index rows = 0;
  Index cols = 0;
  Index offset = 0;  // first element in the flat buffer
  bool trainable = true;
  Index size() const { return rows * cols; }
};

class ParameterLayout {
 public:
  // Declares a (rows x cols) tensor; names must be unique (std::logic_error otherwise).
  ParamId add(const std::string& name, Index rows, Index cols, bool trainable = true);
  const std::vector<ParameterEntry>& entries() const { return entries_; }
  const ParameterEntry& entry(ParamId id) const { return entries_.at(id.index); }
  std::optional<ParamId> find(const std::string& name) const;
  void set_trainable(ParamId id, bool trainable) { entries_.at(id.index).trainable = trainable; }
  // Number of scalars over all tensors.
  Index total_size() const { return total_size_; }
  // Length of the flat buffer: the tensors and the gaps that align them.
  Index buffer_size() const { return buffer_size_; }
  static constexpr Index kTensorAlignment = 16;  // scalars: 64 bytes of float, 128 of double
  // Number of scalars over the trainable tensors.
  Index trainable_size() const;

 private:
  std::vector<ParameterEntry> entries_;
  Index total_size_ = 0;
  Index buffer_size_ = 0;
};

// std::allocator with 64-byte alignment (C++17 aligned new), for the parameter buffers. Not
// Eigen's aligned_allocator: the program's Eigen aligns to 16 bytes (Ceres's setting).
template <typename T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};
  CacheLineAllocator() = default;
  template <typename U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlignment); }
  template <typename U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
};

template <typename Scalar>
class ParameterBuffer {
 public:
  ParameterBuffer() = default;
  // A zero-filled buffer of the layout's size; the layout is shared, never copied.
  explicit ParameterBuffer(std::shared_ptr<const ParameterLayout> layout)
      : layout_(std::move(layout)),
        data_(static_cast<std::size_t>(layout_->buffer_size()), Scalar(0)) {}

  const ParameterLayout& layout() const { return *layout_; }
  const std::shared_ptr<const ParameterLayout>& shared_layout() const { return layout_; }

  MatrixMap<Scalar> operator[](ParamId id) {
    const ParameterEntry& e = layout_->entry(id);
    return MatrixMap<Scalar>(data_.data() + e.offset, e.rows, e.cols);
  }
  ConstMatrixMap<Scalar> operator[](ParamId id) const {
    const ParameterEntry& e = layout_->entry(id);
    return ConstMatrixMap<Scalar>(data_.data() + e.offset, e.rows, e.cols);
  }

  Scalar* data() { return data_.data(); }
  const Scalar* data() const { return data_.data(); }
  Index size() const { return static_cast<Index>(data_.size()); }
  Eigen::Map<Vector<Scalar>> flat() { return Eigen::Map<Vector<Scalar>>(data_.data(), size()); }
  Eigen::Map<const Vector<Scalar>> flat() const {
    return Eigen::Map<const Vector<Scalar>>(data_.data(), size());
  }
  void set_zero() { std::fill(data_.begin(), data_.end(), Scalar(0)); }

  // The same values in another scalar type (double for gradient checks, float for training).
  template <typename Other>
  ParameterBuffer<Other> cast() const {
    ParameterBuffer<Other> out(layout_);
    out.flat() = flat().template cast<Other>();
    return out;
  }

 private:
  std::shared_ptr<const ParameterLayout> layout_;
  std::vector<Scalar, CacheLineAllocator<Scalar>> data_;  // 64-byte aligned (see the top)
};

// Deterministic initialisers (same numbers on every platform for a given seed).
class ParameterInitializer {
 public:
  explicit ParameterInitializer(std::uint64_t seed) : rng_(seed) {}
  // Uniform in [-bound, bound), PyTorch's default for LSTM/GRU (bound = 1/sqrt(hidden)) and
  // Linear (bound = 1/sqrt(in)).
  template <typename Scalar>
  void uniform(MatrixMap<Scalar> tensor, double bound);
  // Standard normal (Box-Muller), PyTorch's default for an embedding table.
  template <typename Scalar>
  void normal(MatrixMap<Scalar> tensor, double stddev);

 private:
  double next_unit();  // in [0, 1)
  std::mt19937_64 rng_;
};

}  // namespace jl2p::nn
