// The plan decoder: the motion of a plan (motion_plan.hpp), frame by frame, conditioned on the
// clause each frame is in, the one that comes next and where in its span the frame is. The
// attributes enter as separate factors (one-hots), so a combination is the sum of what each
// factor does; a clause boundary is an input the decoder crosses, not something it must find.
//
//   for step t = 0..steps-1 (step t decodes frame t+1 from frame t):
//     input  [x_t; u_{t+1}]    x_0 = the first frame, x_t = y_{t-1}; u = plan_conditions
//     h_{t+1} = GRUCell(input, h_t),  h_0 = 0
//     y_t = x_t + Linear(h_{t+1})   (frame t+1, fed back: no teacher forcing)
// Tensor names: "plan.cell.{weight,bias}_{ih,hh}", "plan.out.{weight,bias}".
#pragma once

#include <memory>

#include "jl2p/model/motion_plan.hpp"
#include "jl2p/nn/gru.hpp"
#include "jl2p/nn/linear.hpp"
#include "jl2p/nn/parameters.hpp"

namespace jl2p::model {

using nn::ParameterBuffer;
using nn::ParameterLayout;

struct PlanDecoderConfig {
  Index hidden_size = 256;
  Index feature_dim = 68;
};

template <typename Scalar>
struct PlanDecoderCache {
  Index steps = 0, batch = 0;
  Matrix<Scalar> inputs;    // (F + C) x steps*batch: [x_t; u_{t+1}]
  Matrix<Scalar> gates;     // 3H x steps*batch
  Matrix<Scalar> hidden_n;  // H x steps*batch
  Matrix<Scalar> h;         // H x (steps+1)*batch: block 0 = h_0 = 0
  Matrix<Scalar> outputs;   // F x steps*batch
  Matrix<Scalar> gh;        // scratch
};

template <typename Scalar>
struct PlanGenerationWorkspace {
  Matrix<Scalar> condition_gates;  // 3H x steps*batch: W_iu u + b_ih of every step at once
  Matrix<Scalar> x, h, h_next, gates, hidden_n, gh;
};

class PlanDecoder {
 public:
  explicit PlanDecoder(const PlanDecoderConfig& config);

  const PlanDecoderConfig& config() const { return config_; }
  const std::shared_ptr<const ParameterLayout>& layout() const { return layout_; }

  template <typename Scalar>
  ParameterBuffer<Scalar> initial_parameters(std::uint64_t seed) const;

  // Decodes `steps` frames after first_frame (F x B), conditions (C x steps*B, time-major:
  // column t*B + b conditions frame t+1 of sample b). Returns cache.outputs (F x steps*B).
  // InputError for shapes that do not fit.
  template <typename Scalar>
  const Matrix<Scalar>& decode(const ParameterBuffer<Scalar>& params,
                               const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                               const Eigen::Ref<const Matrix<Scalar>>& conditions, Index steps,
                               PlanDecoderCache<Scalar>& cache) const;
  // The same frames (equal up to float rounding), for inference: the conditions' part of the
  // gates is one product for all steps, nothing is kept for a backward pass.
  template <typename Scalar>
  void generate(const ParameterBuffer<Scalar>& params,
                const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                const Eigen::Ref<const Matrix<Scalar>>& conditions, Index steps,
                PlanGenerationWorkspace<Scalar>& workspace, Matrix<Scalar>& outputs) const;
  // Adds the weight gradients given d_outputs (F x steps*B); sets d_first_frame if not null.
  template <typename Scalar>
  void backward(const ParameterBuffer<Scalar>& params, const PlanDecoderCache<Scalar>& cache,
                const Eigen::Ref<const Matrix<Scalar>>& d_outputs, ParameterBuffer<Scalar>& grads,
                Matrix<Scalar>* d_first_frame) const;

 private:
  void check(Index first_rows, Index first_cols, Index condition_rows, Index condition_cols,
             Index steps) const;

  PlanDecoderConfig config_;
  nn::GruCell cell_;
  nn::Linear output_;
  std::shared_ptr<const ParameterLayout> layout_;
};

}  // namespace jl2p::model
