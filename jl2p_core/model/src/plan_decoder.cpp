#include "jl2p/model/plan_decoder.hpp"

#include <string>

#include "jl2p/nn/products.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {

PlanDecoder::PlanDecoder(const PlanDecoderConfig& config) : config_(config) {
  if (config.hidden_size < 1 || config.feature_dim < 1)
    throw InputError("plan decoder config", "sizes must be positive");
  ParameterLayout layout;
  cell_ = nn::GruCell(layout, "plan.cell", "", config.feature_dim + kPlanConditions,
                      config.hidden_size);
  output_ = nn::Linear(layout, "plan.out", config.hidden_size, config.feature_dim);
  layout_ = std::make_shared<const ParameterLayout>(std::move(layout));
}

template <typename Scalar>
ParameterBuffer<Scalar> PlanDecoder::initial_parameters(std::uint64_t seed) const {
  ParameterBuffer<Scalar> params(layout_);
  nn::ParameterInitializer init(seed);
  cell_.initialize(params, init);
  output_.initialize(params, init);
  return params;
}

void PlanDecoder::check(Index first_rows, Index first_cols, Index condition_rows,
                        Index condition_cols, Index steps) const {
  if (first_rows != config_.feature_dim || first_cols < 1 || steps < 1 ||
      condition_rows != kPlanConditions || condition_cols != steps * first_cols) {
    throw InputError("plan decoder", "first frames " + std::to_string(first_rows) + " x " +
                                         std::to_string(first_cols) + ", conditions " +
                                         std::to_string(condition_rows) + " x " +
                                         std::to_string(condition_cols) + " for " +
                                         std::to_string(steps) +
                                         " steps; expected F x B and C x steps*B");
  }
}

template <typename Scalar>
const Matrix<Scalar>& PlanDecoder::decode(const ParameterBuffer<Scalar>& params,
                                          const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                                          const Eigen::Ref<const Matrix<Scalar>>& conditions,
                                          Index steps, PlanDecoderCache<Scalar>& d) const {
  check(first_frame.rows(), first_frame.cols(), conditions.rows(), conditions.cols(), steps);
  const Index H = config_.hidden_size;
  const Index F = config_.feature_dim;
  const Index B = first_frame.cols();
  const Index m = steps * B;
  d.steps = steps;
  d.batch = B;
  d.inputs.resize(F + kPlanConditions, m);
  d.inputs.bottomRows(kPlanConditions) = conditions;
  d.gates.resize(3 * H, m);
  d.hidden_n.resize(H, m);
  d.h.resize(H, (steps + 1) * B);
  d.h.leftCols(B).setZero();
  d.outputs.resize(F, m);
  d.inputs.leftCols(B).topRows(F) = first_frame;
  for (Index t = 0; t < steps; ++t) {
    auto u = d.inputs.middleCols(t * B, B);
    auto gates = d.gates.middleCols(t * B, B);
    cell_.project_input<Scalar>(params, u, gates);
    auto h_next = d.h.middleCols((t + 1) * B, B);
    cell_.step_forward<Scalar>(params, d.h.middleCols(t * B, B),
                               {gates, d.hidden_n.middleCols(t * B, B), h_next}, d.gh);
    auto y = d.outputs.middleCols(t * B, B);
    output_.forward<Scalar>(params, h_next, y);
    y += u.topRows(F);
    if (t + 1 < steps) d.inputs.middleCols((t + 1) * B, B).topRows(F) = y;
  }
  return d.outputs;
}

template <typename Scalar>
void PlanDecoder::generate(const ParameterBuffer<Scalar>& params,
                           const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                           const Eigen::Ref<const Matrix<Scalar>>& conditions, Index steps,
                           PlanGenerationWorkspace<Scalar>& ws, Matrix<Scalar>& outputs) const {
  check(first_frame.rows(), first_frame.cols(), conditions.rows(), conditions.cols(), steps);
  const Index H = config_.hidden_size;
  const Index F = config_.feature_dim;
  const Index B = first_frame.cols();
  const auto w_ih = params[cell_.weight_ih()];  // 3H x (F + C): [x | u] columns
  const auto w_out = params[output_.weight()];
  nn::assign_product(ws.condition_gates, w_ih.rightCols(kPlanConditions), conditions);
  ws.condition_gates.colwise() += params[cell_.bias_ih()].col(0);
  outputs.resize(F, steps * B);
  ws.x = first_frame;
  ws.h.setZero(H, B);
  ws.gates.resize(3 * H, B);
  ws.hidden_n.resize(H, B);
  ws.h_next.resize(H, B);
  for (Index t = 0; t < steps; ++t) {
    ws.gates = ws.condition_gates.middleCols(t * B, B);
    nn::add_product(ws.gates, w_ih.leftCols(F), ws.x);
    cell_.step_forward<Scalar>(params, ws.h, {ws.gates, ws.hidden_n, ws.h_next}, ws.gh);
    ws.h.swap(ws.h_next);
    auto y = outputs.middleCols(t * B, B);
    nn::assign_product(y, w_out, ws.h);
    y.colwise() += params[output_.bias()].col(0);
    y += ws.x;
    ws.x = y;
  }
}

template <typename Scalar>
void PlanDecoder::backward(const ParameterBuffer<Scalar>& params, const PlanDecoderCache<Scalar>& d,
                           const Eigen::Ref<const Matrix<Scalar>>& d_outputs,
                           ParameterBuffer<Scalar>& grads, Matrix<Scalar>* d_first_frame) const {
  const Index H = config_.hidden_size;
  const Index F = config_.feature_dim;
  const Index B = d.batch;
  const Index steps = d.steps;
  const Index m = steps * B;
  if (d_outputs.rows() != F || d_outputs.cols() != m)
    throw std::logic_error("PlanDecoder::backward: d_outputs does not match the decode");
  Matrix<Scalar> d_y_total(F, m), d_gi(3 * H, m), d_gh(3 * H, m);
  Matrix<Scalar> g_x = Matrix<Scalar>::Zero(F, B);  // d loss / d x_{t+1}, from step t+1
  Matrix<Scalar> dh = Matrix<Scalar>::Zero(H, B);   // d loss / d h_{t+1}, from step t+1
  Matrix<Scalar> du(F + kPlanConditions, B), dh_prev(H, B);
  const auto w_out = params[output_.weight()];
  for (Index t = steps; t-- > 0;) {
    auto d_y = d_y_total.middleCols(t * B, B);
    d_y = d_outputs.middleCols(t * B, B) + g_x;
    nn::add_product(dh, w_out.transpose(), d_y);
    cell_.step_backward<Scalar>(params, d.gates.middleCols(t * B, B),
                                d.hidden_n.middleCols(t * B, B), d.h.middleCols(t * B, B), dh,
                                d_gi.middleCols(t * B, B), d_gh.middleCols(t * B, B), dh_prev);
    dh.swap(dh_prev);
    cell_.input_gradient<Scalar>(params, d_gi.middleCols(t * B, B), du);
    g_x = du.topRows(F) + d_y;  // x_t fed the cell and the residual of y_t
  }
  if (d_first_frame != nullptr) *d_first_frame = g_x;
  output_.backward<Scalar>(params, d.h.rightCols(m), d_y_total, grads, nullptr);
  cell_.accumulate_weight_gradients<Scalar>(d.inputs, d.h.leftCols(m), d_gi, d_gh, grads);
}

#define JL2P_INSTANTIATE_PLAN_DECODER(S)                                                          \
  template ParameterBuffer<S> PlanDecoder::initial_parameters<S>(std::uint64_t) const;            \
  template const Matrix<S>& PlanDecoder::decode<S>(                                               \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&,                              \
      const Eigen::Ref<const Matrix<S>>&, Index, PlanDecoderCache<S>&) const;                     \
  template void PlanDecoder::generate<S>(                                                         \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&,                              \
      const Eigen::Ref<const Matrix<S>>&, Index, PlanGenerationWorkspace<S>&, Matrix<S>&) const;  \
  template void PlanDecoder::backward<S>(const ParameterBuffer<S>&, const PlanDecoderCache<S>&,   \
                                         const Eigen::Ref<const Matrix<S>>&, ParameterBuffer<S>&, \
                                         Matrix<S>*) const;
JL2P_INSTANTIATE_PLAN_DECODER(float)
JL2P_INSTANTIATE_PLAN_DECODER(double)
#undef JL2P_INSTANTIATE_PLAN_DECODER

}  // namespace jl2p::model
