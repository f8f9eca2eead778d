// Adam (PyTorch's update rule) with exponential learning-rate decay, and gradient-norm clipping.
#pragma once

#include <cstdint>
#include <string_view>

#include "jl2p/nn/parameters.hpp"

namespace jl2p::nn {

struct AdamConfig {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
  // Multiplies the learning rate at every end_epoch() (PyTorch's ExponentialLR gamma).
  double lr_decay = 0.99;
};

// Moments live in ParameterBuffers of the model's layout; frozen tensors are never updated.
template <typename Scalar>
class Adam {
 public:
  Adam(std::shared_ptr<const ParameterLayout> layout, const AdamConfig& config);

  // One update from the gradients:
  //   m = b1 m + (1 - b1) g,  v = b2 v + (1 - b2) g^2,
  //   p -= lr / (1 - b1^k) * m / (sqrt(v) / sqrt(1 - b2^k) + eps)   (k = steps so far + 1).
  // With `only_prefix`, only tensors whose name starts with it are updated (and their
  // moments advanced): a stage that trains one sub-network keeps the rest fixed.
  void step(ParameterBuffer<Scalar>& params, const ParameterBuffer<Scalar>& grads,
            std::string_view only_prefix = {});
  // Learning rate *= lr_decay.
  void end_epoch() { learning_rate_ *= config_.lr_decay; }

  const AdamConfig& config() const { return config_; }
  double learning_rate() const { return learning_rate_; }
  std::int64_t steps() const { return steps_; }
  // State for checkpoints: moments, step count and current learning rate.
  const ParameterBuffer<Scalar>& first_moment() const { return m_; }
  const ParameterBuffer<Scalar>& second_moment() const { return v_; }
  void restore(std::int64_t steps, double learning_rate, const ParameterBuffer<Scalar>& m,
               const ParameterBuffer<Scalar>& v);

 private:
  AdamConfig config_;
  double learning_rate_;
  std::int64_t steps_ = 0;
  ParameterBuffer<Scalar> m_;
  ParameterBuffer<Scalar> v_;
};

// L2 norm of all gradients together (accumulated in double).
template <typename Scalar>
double gradient_norm(const ParameterBuffer<Scalar>& grads);

// PyTorch's clip_grad_norm_: if the total norm exceeds max_norm, scales every gradient by
// max_norm / (norm + 1e-6). Returns the norm before clipping.
template <typename Scalar>
double clip_gradient_norm(ParameterBuffer<Scalar>& grads, double max_norm);

}  // namespace jl2p::nn
