// Distances between predicted and ground-truth frames (the paper's d(x, y)), summed over every
// element like PyTorch's reduction="sum"; the caller divides by the batch size if it wants a mean.
#pragma once

#include "jl2p/nn/tensor.hpp"

namespace jl2p::nn {

enum class LossKind {
  kSmoothL1,  // PyTorch's SmoothL1Loss, beta = 1: 0.5 d^2 if |d| < 1, else |d| - 0.5
  kL2,        // PyTorch's MSELoss: d^2
};

// Returns the summed loss over all elements of prediction - target (same shapes). If gradient
// is not null it is set to d loss / d prediction (same shape).
template <typename Scalar>
Scalar smooth_l1_loss(const Eigen::Ref<const Matrix<Scalar>>& prediction,
                      const Eigen::Ref<const Matrix<Scalar>>& target, Matrix<Scalar>* gradient);

template <typename Scalar>
Scalar l2_loss(const Eigen::Ref<const Matrix<Scalar>>& prediction,
               const Eigen::Ref<const Matrix<Scalar>>& target, Matrix<Scalar>* gradient);

template <typename Scalar>
Scalar loss(LossKind kind, const Eigen::Ref<const Matrix<Scalar>>& prediction,
            const Eigen::Ref<const Matrix<Scalar>>& target, Matrix<Scalar>* gradient);

}  // namespace jl2p::nn
