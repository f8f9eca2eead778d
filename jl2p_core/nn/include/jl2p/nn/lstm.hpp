// Multi-layer LSTM over a variable-length batch, PyTorch's equations and tensor names.
//
// Per layer l (input x_t, previous h, c; gates stacked i, f, g, o in rows of 4H):
//   [i f g o] = W_ih x_t + b_ih + W_hh h_{t-1} + b_hh,  i, f, o = sigmoid, g = tanh
//   c_t = f * c_{t-1} + i * g,   h_t = o * tanh(c_t),   h_{-1} = c_{-1} = 0.
// Layer l > 0 reads layer l-1's h sequence. Inputs and every cached sequence use the packed
// layout (packed_sequences.hpp): padded steps are never computed, so they cannot affect the
// results or the gradients. The output is the top layer's last VALID hidden state per sample.
#pragma once

#include <string>
#include <vector>

#include "jl2p/nn/packed_sequences.hpp"
#include "jl2p/nn/parameters.hpp"

namespace jl2p::nn {

// Everything one forward pass keeps for its backward pass (reusable between calls: buffers
// are only reallocated when shapes grow). All sequences are packed (rows x total_steps).
template <typename Scalar>
struct LstmCache {
  struct Layer {
    Matrix<Scalar> gates;   // 4H x total: activated i, f, g, o
    Matrix<Scalar> c;       // H x total: cell state after each step
    Matrix<Scalar> h;       // H x total: hidden state after each step (next layer's input)
    Matrix<Scalar> h_prev;  // H x total: hidden state before each step (0 at t = 0)
    Matrix<Scalar> c_prev;  // H x total: cell state before each step
  };
  PackedLayout layout;
  Matrix<Scalar> input;  // in x total: the first layer's input
  std::vector<Layer> layers;
};

class Lstm {
 public:
  Lstm() = default;
  // Declares, for l = 0..layers-1, "<name>.weight_ih_l<l>" (4H x in_l), "weight_hh_l<l>"
  // (4H x H), "bias_ih_l<l>", "bias_hh_l<l>" (4H x 1).
  Lstm(ParameterLayout& layout, const std::string& name, Index input_size, Index hidden_size,
       int layers);

  Index input_size() const { return input_; }
  Index hidden_size() const { return hidden_; }
  int num_layers() const { return static_cast<int>(layers_.size()); }

  // PyTorch's default: everything uniform in +-1/sqrt(H).
  template <typename Scalar>
  void initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const;

  // input: packed (input_size x layout.total_steps()). Returns the top layer's hidden state at
  // each sample's last step, (H x batch) in the original sample order.
  template <typename Scalar>
  Matrix<Scalar> forward(const ParameterBuffer<Scalar>& params, const PackedLayout& layout,
                         const Eigen::Ref<const Matrix<Scalar>>& input,
                         LstmCache<Scalar>& cache) const;

  // d_last: gradient of the loss w.r.t. forward's output (H x batch). Adds the weight gradients
  // to `grads`; if d_input is not null, sets it to the gradient w.r.t. the packed input. If
  // d_top_sequence is not null, it is the gradient w.r.t. the top layer's whole packed hidden
  // sequence (H x total_steps, cache.layers.back().h: what an attention over the words reads),
  // added to d_last's.
  template <typename Scalar>
  void backward(const ParameterBuffer<Scalar>& params, const LstmCache<Scalar>& cache,
                const Eigen::Ref<const Matrix<Scalar>>& d_last, ParameterBuffer<Scalar>& grads,
                Matrix<Scalar>* d_input, const Matrix<Scalar>* d_top_sequence = nullptr) const;

 private:
  struct LayerParams {
    ParamId weight_ih, weight_hh, bias_ih, bias_hh;
  };
  Index input_ = 0;
  Index hidden_ = 0;
  std::vector<LayerParams> layers_;
};

}  // namespace jl2p::nn
