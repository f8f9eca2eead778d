// GRU cell and single-layer GRU over a fixed-length batch, PyTorch's equations and names.
//
// Gates stacked r, z, n in rows of 3H (PyTorch's order):
//   r = sigmoid(W_ir x + b_ir + W_hr h + b_hr)
//   z = sigmoid(W_iz x + b_iz + W_hz h + b_hz)
//   n = tanh(W_in x + b_in + r * (W_hn h + b_hn))
//   h' = (1 - z) * n + z * h
// GruCell is one step, for loops whose next input depends on the last output (the JL2P pose
// decoder); its backward is split so such a loop can store every step's gate gradients in
// contiguous matrices and form the weight gradients with one GEMM per weight at the end.
// Gru runs the cell over a whole (in x steps*batch) time-major sequence and projects the inputs
// of every step with a single GEMM.
#pragma once

#include <string>

#include "jl2p/nn/parameters.hpp"

namespace jl2p::nn {

// What one step keeps for its backward pass (blocks of the caller's matrices).
template <typename Scalar>
struct GruStepRefs {
  Eigen::Ref<Matrix<Scalar>> gates;     // 3H x n: on input W_i x + b_i; on output r, z, n
  Eigen::Ref<Matrix<Scalar>> hidden_n;  // H x n: W_hn h + b_hn (needed for dr)
  Eigen::Ref<Matrix<Scalar>> h_out;     // H x n: the new hidden state
};

class GruCell {
 public:
  GruCell() = default;
  // Declares "<name>.weight_ih<suffix>" (3H x in), "weight_hh<suffix>" (3H x H),
  // "bias_ih<suffix>", "bias_hh<suffix>" (3H x 1). Suffix "" names a GRUCell, "_l0" a GRU.
  GruCell(ParameterLayout& layout, const std::string& name, const std::string& suffix,
          Index input_size, Index hidden_size);

  Index input_size() const { return input_; }
  Index hidden_size() const { return hidden_; }
  ParamId weight_ih() const { return weight_ih_; }
  ParamId bias_ih() const { return bias_ih_; }

  // PyTorch's default: uniform in +-1/sqrt(H).
  template <typename Scalar>
  void initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const;

  // gi (3H x n) = W_ih x + b_ih, for one step or (time-major) for all steps at once.
  template <typename Scalar>
  void project_input(const ParameterBuffer<Scalar>& params,
                     const Eigen::Ref<const Matrix<Scalar>>& x,
                     Eigen::Ref<Matrix<Scalar>> gi) const;

  // One step from h_prev (H x n); step.gates must hold the input projection on entry.
  // gh is scratch space (3H x n, resized as needed).
  template <typename Scalar>
  void step_forward(const ParameterBuffer<Scalar>& params,
                    const Eigen::Ref<const Matrix<Scalar>>& h_prev, GruStepRefs<Scalar> step,
                    Matrix<Scalar>& gh) const;

  // Backward of one step given dh (gradient w.r.t. h_out). Writes the gradients of the
  // pre-activations of the input part (d_gi) and the hidden part (d_gh), and sets dh_prev to
  // the full gradient w.r.t. h_prev (z * dh + W_hh^T d_gh). Weight gradients: see below.
  template <typename Scalar>
  void step_backward(const ParameterBuffer<Scalar>& params,
                     const Eigen::Ref<const Matrix<Scalar>>& gates,
                     const Eigen::Ref<const Matrix<Scalar>>& hidden_n,
                     const Eigen::Ref<const Matrix<Scalar>>& h_prev,
                     const Eigen::Ref<const Matrix<Scalar>>& dh, Eigen::Ref<Matrix<Scalar>> d_gi,
                     Eigen::Ref<Matrix<Scalar>> d_gh, Eigen::Ref<Matrix<Scalar>> dh_prev) const;

  // Adds the weight gradients of many steps at once: x (in x m) and h_prev (H x m) are the
  // inputs of the m columns whose d_gi, d_gh (3H x m) step_backward produced.
  template <typename Scalar>
  void accumulate_weight_gradients(const Eigen::Ref<const Matrix<Scalar>>& x,
                                   const Eigen::Ref<const Matrix<Scalar>>& h_prev,
                                   const Eigen::Ref<const Matrix<Scalar>>& d_gi,
                                   const Eigen::Ref<const Matrix<Scalar>>& d_gh,
                                   ParameterBuffer<Scalar>& grads) const;

  // dx (in x m) = W_ih^T d_gi.
  template <typename Scalar>
  void input_gradient(const ParameterBuffer<Scalar>& params,
                      const Eigen::Ref<const Matrix<Scalar>>& d_gi,
                      Eigen::Ref<Matrix<Scalar>> dx) const;

 private:
  Index input_ = 0;
  Index hidden_ = 0;
  ParamId weight_ih_, weight_hh_, bias_ih_, bias_hh_;
};

template <typename Scalar>
struct GruCache {
  Index steps = 0;
  Index batch = 0;
  Matrix<Scalar> input;     // in x steps*batch
  Matrix<Scalar> gates;     // 3H x steps*batch: r, z, n
  Matrix<Scalar> hidden_n;  // H x steps*batch: W_hn h + b_hn
  Matrix<Scalar> h;         // H x (steps+1)*batch: block 0 = h0 = 0, block t+1 = output of t
  Matrix<Scalar> gh;        // scratch
};

class Gru {
 public:
  Gru() = default;
  // One layer, tensors named like PyTorch's nn.GRU: "<name>.weight_ih_l0", ...
  Gru(ParameterLayout& layout, const std::string& name, Index input_size, Index hidden_size);

  Index input_size() const { return cell_.input_size(); }
  Index hidden_size() const { return cell_.hidden_size(); }

  template <typename Scalar>
  void initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const {
    cell_.initialize(params, init);
  }

  // input: time-major (in x steps*batch), h0 = 0. Returns the last output (H x batch).
  template <typename Scalar>
  Matrix<Scalar> forward(const ParameterBuffer<Scalar>& params,
                         const Eigen::Ref<const Matrix<Scalar>>& input, Index steps,
                         GruCache<Scalar>& cache) const;

  // d_last: gradient w.r.t. forward's output. Adds the weight gradients to `grads`; if d_input
  // is not null, sets it to the gradient w.r.t. the input sequence.
  template <typename Scalar>
  void backward(const ParameterBuffer<Scalar>& params, const GruCache<Scalar>& cache,
                const Eigen::Ref<const Matrix<Scalar>>& d_last, ParameterBuffer<Scalar>& grads,
                Matrix<Scalar>* d_input) const;

 private:
  GruCell cell_;
};

}  // namespace jl2p::nn
