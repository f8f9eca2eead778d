#include "jl2p/nn/loss.hpp"

#include <stdexcept>
#include <string>

namespace jl2p::nn {
namespace {

template <typename Scalar>
void check_shapes(const Eigen::Ref<const Matrix<Scalar>>& prediction,
                  const Eigen::Ref<const Matrix<Scalar>>& target) {
  if (prediction.rows() != target.rows() || prediction.cols() != target.cols()) {
    throw std::logic_error("loss: prediction is " + std::to_string(prediction.rows()) + " x " +
                           std::to_string(prediction.cols()) + " but target is " +
                           std::to_string(target.rows()) + " x " + std::to_string(target.cols()));
  }
}

}  // namespace

template <typename Scalar>
Scalar smooth_l1_loss(const Eigen::Ref<const Matrix<Scalar>>& prediction,
                      const Eigen::Ref<const Matrix<Scalar>>& target, Matrix<Scalar>* gradient) {
  check_shapes<Scalar>(prediction, target);
  const auto diff = (prediction - target).array();
  const auto abs_diff = diff.abs();
  const Scalar value =
      (abs_diff < Scalar(1)).select(Scalar(0.5) * diff.square(), abs_diff - Scalar(0.5)).sum();
  if (gradient != nullptr) *gradient = diff.min(Scalar(1)).max(Scalar(-1)).matrix();
  return value;
}

template <typename Scalar>
Scalar l2_loss(const Eigen::Ref<const Matrix<Scalar>>& prediction,
               const Eigen::Ref<const Matrix<Scalar>>& target, Matrix<Scalar>* gradient) {
  check_shapes<Scalar>(prediction, target);
  const auto diff = (prediction - target).array();
  if (gradient != nullptr) *gradient = (Scalar(2) * diff).matrix();
  return diff.square().sum();
}

template <typename Scalar>
Scalar loss(LossKind kind, const Eigen::Ref<const Matrix<Scalar>>& prediction,
            const Eigen::Ref<const Matrix<Scalar>>& target, Matrix<Scalar>* gradient) {
  return kind == LossKind::kSmoothL1 ? smooth_l1_loss<Scalar>(prediction, target, gradient)
                                     : l2_loss<Scalar>(prediction, target, gradient);
}

#define JL2P_INSTANTIATE_LOSS(S)                                                                \
  template S smooth_l1_loss<S>(const Eigen::Ref<const Matrix<S>>&,                              \
                               const Eigen::Ref<const Matrix<S>>&, Matrix<S>*);                 \
  template S l2_loss<S>(const Eigen::Ref<const Matrix<S>>&, const Eigen::Ref<const Matrix<S>>&, \
                        Matrix<S>*);                                                            \
  template S loss<S>(LossKind, const Eigen::Ref<const Matrix<S>>&,                              \
                     const Eigen::Ref<const Matrix<S>>&, Matrix<S>*);
JL2P_INSTANTIATE_LOSS(float)
JL2P_INSTANTIATE_LOSS(double)
#undef JL2P_INSTANTIATE_LOSS

}  // namespace jl2p::nn
