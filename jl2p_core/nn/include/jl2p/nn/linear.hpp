// Fully connected layer y = W x + b over a batch of columns.
#pragma once

#include <string>

#include "jl2p/nn/parameters.hpp"

namespace jl2p::nn {

// The layer holds only the handles of its tensors (W: out x in, b: out x 1); the weights live in
// a ParameterBuffer, so one Linear serves float and double buffers alike.
class Linear {
 public:
  Linear() = default;
  // Declares "<name>.weight" and "<name>.bias".
  Linear(ParameterLayout& layout, const std::string& name, Index in_features, Index out_features);

  Index in_features() const { return in_; }
  Index out_features() const { return out_; }
  ParamId weight() const { return weight_; }
  ParamId bias() const { return bias_; }

  // PyTorch's default: W and b uniform in +-1/sqrt(in).
  template <typename Scalar>
  void initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const;

  // y (out x n) = W x (in x n) + b.
  template <typename Scalar>
  void forward(const ParameterBuffer<Scalar>& params, const Eigen::Ref<const Matrix<Scalar>>& x,
               Eigen::Ref<Matrix<Scalar>> y) const;

  // Adds dW += dy x^T and db += sum of dy's columns to `grads`; if dx is not null, sets
  // dx (in x n) = W^T dy.
  template <typename Scalar>
  void backward(const ParameterBuffer<Scalar>& params, const Eigen::Ref<const Matrix<Scalar>>& x,
                const Eigen::Ref<const Matrix<Scalar>>& dy, ParameterBuffer<Scalar>& grads,
                Matrix<Scalar>* dx) const;

 private:
  Index in_ = 0;
  Index out_ = 0;
  ParamId weight_;
  ParamId bias_;
};

}  // namespace jl2p::nn
