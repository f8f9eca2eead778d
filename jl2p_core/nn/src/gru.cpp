#include "jl2p/nn/gru.hpp"

#include <cmath>
#include <stdexcept>

#include "jl2p/nn/products.hpp"

namespace jl2p::nn {

GruCell::GruCell(ParameterLayout& layout, const std::string& name, const std::string& suffix,
                 Index input_size, Index hidden_size)
    : input_(input_size),
      hidden_(hidden_size),
      weight_ih_(layout.add(name + ".weight_ih" + suffix, 3 * hidden_size, input_size)),
      weight_hh_(layout.add(name + ".weight_hh" + suffix, 3 * hidden_size, hidden_size)),
      bias_ih_(layout.add(name + ".bias_ih" + suffix, 3 * hidden_size, 1)),
      bias_hh_(layout.add(name + ".bias_hh" + suffix, 3 * hidden_size, 1)) {}

template <typename Scalar>
void GruCell::initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const {
  const double bound = 1.0 / std::sqrt(static_cast<double>(hidden_));
  for (ParamId id : {weight_ih_, weight_hh_, bias_ih_, bias_hh_}) init.uniform(params[id], bound);
}

template <typename Scalar>
void GruCell::project_input(const ParameterBuffer<Scalar>& params,
                            const Eigen::Ref<const Matrix<Scalar>>& x,
                            Eigen::Ref<Matrix<Scalar>> gi) const {
  assign_product(gi, params[weight_ih_], x);
  gi.colwise() += params[bias_ih_].col(0);
}

template <typename Scalar>
void GruCell::step_forward(const ParameterBuffer<Scalar>& params,
                           const Eigen::Ref<const Matrix<Scalar>>& h_prev, GruStepRefs<Scalar> step,
                           Matrix<Scalar>& gh) const {
  const Index H = hidden_;
  gh.resize(3 * H, h_prev.cols());
  assign_product(gh, params[weight_hh_], h_prev);
  gh.colwise() += params[bias_hh_].col(0);
  kernels::active().functions<Scalar>().gru_step_forward(
      {kernel_view(step.gates), kernel_view(gh), kernel_view(h_prev), kernel_view(step.hidden_n),
       kernel_view(step.h_out)});
}

template <typename Scalar>
void GruCell::step_backward(const ParameterBuffer<Scalar>& params,
                            const Eigen::Ref<const Matrix<Scalar>>& gates,
                            const Eigen::Ref<const Matrix<Scalar>>& hidden_n,
                            const Eigen::Ref<const Matrix<Scalar>>& h_prev,
                            const Eigen::Ref<const Matrix<Scalar>>& dh,
                            Eigen::Ref<Matrix<Scalar>> d_gi, Eigen::Ref<Matrix<Scalar>> d_gh,
                            Eigen::Ref<Matrix<Scalar>> dh_prev) const {
  kernels::active().functions<Scalar>().gru_step_backward(
      {kernel_view(gates), kernel_view(hidden_n), kernel_view(h_prev), kernel_view(dh),
       kernel_view(d_gi), kernel_view(d_gh), kernel_view(dh_prev)});
  add_product(dh_prev, params[weight_hh_].transpose(), d_gh);
}

template <typename Scalar>
void GruCell::accumulate_weight_gradients(const Eigen::Ref<const Matrix<Scalar>>& x,
                                          const Eigen::Ref<const Matrix<Scalar>>& h_prev,
                                          const Eigen::Ref<const Matrix<Scalar>>& d_gi,
                                          const Eigen::Ref<const Matrix<Scalar>>& d_gh,
                                          ParameterBuffer<Scalar>& grads) const {
  add_product(grads[weight_ih_], d_gi, x.transpose());
  add_product(grads[weight_hh_], d_gh, h_prev.transpose());
  grads[bias_ih_].col(0) += d_gi.rowwise().sum();
  grads[bias_hh_].col(0) += d_gh.rowwise().sum();
}

template <typename Scalar>
void GruCell::input_gradient(const ParameterBuffer<Scalar>& params,
                             const Eigen::Ref<const Matrix<Scalar>>& d_gi,
                             Eigen::Ref<Matrix<Scalar>> dx) const {
  assign_product(dx, params[weight_ih_].transpose(), d_gi);
}

Gru::Gru(ParameterLayout& layout, const std::string& name, Index input_size, Index hidden_size)
    : cell_(layout, name, "_l0", input_size, hidden_size) {}

template <typename Scalar>
Matrix<Scalar> Gru::forward(const ParameterBuffer<Scalar>& params,
                            const Eigen::Ref<const Matrix<Scalar>>& input, Index steps,
                            GruCache<Scalar>& cache) const {
  const Index H = hidden_size();
  if (steps < 1 || input.rows() != input_size() || input.cols() % steps != 0) {
    throw std::logic_error("Gru::forward: input of " + std::to_string(input.rows()) + " x " +
                           std::to_string(input.cols()) + " is not " +
                           std::to_string(input_size()) + " x (" + std::to_string(steps) +
                           " steps * batch)");
  }
  const Index B = input.cols() / steps;
  cache.steps = steps;
  cache.batch = B;
  cache.input = input;
  cache.gates.resize(3 * H, steps * B);
  cache.hidden_n.resize(H, steps * B);
  cache.h.resize(H, (steps + 1) * B);
  cache.h.leftCols(B).setZero();
  cell_.project_input<Scalar>(params, cache.input, cache.gates);
  for (Index t = 0; t < steps; ++t) {
    cell_.step_forward<Scalar>(
        params, cache.h.middleCols(t * B, B),
        {cache.gates.middleCols(t * B, B), cache.hidden_n.middleCols(t * B, B),
         cache.h.middleCols((t + 1) * B, B)},
        cache.gh);
  }
  return cache.h.rightCols(B);
}

template <typename Scalar>
void Gru::backward(const ParameterBuffer<Scalar>& params, const GruCache<Scalar>& cache,
                   const Eigen::Ref<const Matrix<Scalar>>& d_last, ParameterBuffer<Scalar>& grads,
                   Matrix<Scalar>* d_input) const {
  const Index H = hidden_size();
  const Index B = cache.batch;
  const Index m = cache.steps * B;
  Matrix<Scalar> d_gi(3 * H, m), d_gh(3 * H, m);
  Matrix<Scalar> dh = d_last, dh_prev(H, B);
  for (Index t = cache.steps; t-- > 0;) {
    cell_.step_backward<Scalar>(params, cache.gates.middleCols(t * B, B),
                                cache.hidden_n.middleCols(t * B, B), cache.h.middleCols(t * B, B),
                                dh, d_gi.middleCols(t * B, B), d_gh.middleCols(t * B, B), dh_prev);
    dh.swap(dh_prev);
  }
  cell_.accumulate_weight_gradients<Scalar>(cache.input, cache.h.leftCols(m), d_gi, d_gh, grads);
  if (d_input != nullptr) {
    d_input->resize(input_size(), m);
    cell_.input_gradient<Scalar>(params, d_gi, *d_input);
  }
}

#define JL2P_INSTANTIATE_GRU(S)                                                                    \
  template void GruCell::initialize<S>(ParameterBuffer<S>&, ParameterInitializer&) const;          \
  template void GruCell::project_input<S>(                                                         \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&, Eigen::Ref<Matrix<S>>) const; \
  template void GruCell::step_forward<S>(                                                          \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&, GruStepRefs<S>, Matrix<S>&)   \
      const;                                                                                       \
  template void GruCell::step_backward<S>(                                                         \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&,                               \
      const Eigen::Ref<const Matrix<S>>&, const Eigen::Ref<const Matrix<S>>&,                      \
      const Eigen::Ref<const Matrix<S>>&, Eigen::Ref<Matrix<S>>, Eigen::Ref<Matrix<S>>,            \
      Eigen::Ref<Matrix<S>>) const;                                                                \
  template void GruCell::accumulate_weight_gradients<S>(                                           \
      const Eigen::Ref<const Matrix<S>>&, const Eigen::Ref<const Matrix<S>>&,                      \
      const Eigen::Ref<const Matrix<S>>&, const Eigen::Ref<const Matrix<S>>&, ParameterBuffer<S>&) \
      const;                                                                                       \
  template void GruCell::input_gradient<S>(                                                        \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&, Eigen::Ref<Matrix<S>>) const; \
  template Matrix<S> Gru::forward<S>(                                                              \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&, Index, GruCache<S>&) const;   \
  template void Gru::backward<S>(const ParameterBuffer<S>&, const GruCache<S>&,                    \
                                 const Eigen::Ref<const Matrix<S>>&, ParameterBuffer<S>&,          \
                                 Matrix<S>*) const;
JL2P_INSTANTIATE_GRU(float)
JL2P_INSTANTIATE_GRU(double)
#undef JL2P_INSTANTIATE_GRU

}  // namespace jl2p::nn
