#include "jl2p/nn/linear.hpp"

#include <cmath>

#include "jl2p/nn/products.hpp"

namespace jl2p::nn {

Linear::Linear(ParameterLayout& layout, const std::string& name, Index in_features,
               Index out_features)
    : in_(in_features),
      out_(out_features),
      weight_(layout.add(name + ".weight", out_features, in_features)),
      bias_(layout.add(name + ".bias", out_features, 1)) {}

template <typename Scalar>
void Linear::initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const {
  const double bound = 1.0 / std::sqrt(static_cast<double>(in_));
  init.uniform(params[weight_], bound);
  init.uniform(params[bias_], bound);
}

template <typename Scalar>
void Linear::forward(const ParameterBuffer<Scalar>& params,
                     const Eigen::Ref<const Matrix<Scalar>>& x,
                     Eigen::Ref<Matrix<Scalar>> y) const {
  assign_product(y, params[weight_], x);
  y.colwise() += params[bias_].col(0);
}

template <typename Scalar>
void Linear::backward(const ParameterBuffer<Scalar>& params,
                      const Eigen::Ref<const Matrix<Scalar>>& x,
                      const Eigen::Ref<const Matrix<Scalar>>& dy, ParameterBuffer<Scalar>& grads,
                      Matrix<Scalar>* dx) const {
  add_product(grads[weight_], dy, x.transpose());
  grads[bias_].col(0) += dy.rowwise().sum();
  if (dx != nullptr) assign_product(*dx, params[weight_].transpose(), dy);
}

#define JL2P_INSTANTIATE_LINEAR(S)                                                                 \
  template void Linear::initialize<S>(ParameterBuffer<S>&, ParameterInitializer&) const;           \
  template void Linear::forward<S>(const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&,  \
                                   Eigen::Ref<Matrix<S>>) const;                                   \
  template void Linear::backward<S>(const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&, \
                                    const Eigen::Ref<const Matrix<S>>&, ParameterBuffer<S>&,       \
                                    Matrix<S>*) const;
JL2P_INSTANTIATE_LINEAR(float)
JL2P_INSTANTIATE_LINEAR(double)
#undef JL2P_INSTANTIATE_LINEAR

}  // namespace jl2p::nn
