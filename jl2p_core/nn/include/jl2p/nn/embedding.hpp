// Lookup table from token ids to learned (or pre-trained, frozen) word vectors.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "jl2p/nn/parameters.hpp"

namespace jl2p::nn {

// Table "<name>.weight" of shape (dim x vocabulary): column k is the vector of token k (in memory
// the same bytes as PyTorch's row-major (vocabulary x dim) nn.Embedding weight).
class Embedding {
 public:
  Embedding() = default;
  Embedding(ParameterLayout& layout, const std::string& name, Index vocabulary_size, Index dim,
            bool trainable = true);

  Index vocabulary_size() const { return vocabulary_; }
  Index dim() const { return dim_; }
  ParamId weight() const { return weight_; }

  // PyTorch's default: standard normal entries.
  template <typename Scalar>
  void initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const;

  // out (dim x ids.size()): column k = vector of ids[k]. An id outside [0, vocabulary) is an
  // InputError naming it.
  template <typename Scalar>
  void forward(const ParameterBuffer<Scalar>& params, std::span<const std::int32_t> ids,
               Matrix<Scalar>& out) const;

  // Adds column k of d_out to the gradient of token ids[k] (repeated ids accumulate). Does
  // nothing when the table is frozen (not trainable in the layout).
  template <typename Scalar>
  void backward(std::span<const std::int32_t> ids, const Eigen::Ref<const Matrix<Scalar>>& d_out,
                ParameterBuffer<Scalar>& grads) const;

 private:
  Index vocabulary_ = 0;
  Index dim_ = 0;
  ParamId weight_;
};

}  // namespace jl2p::nn
