#include "jl2p/nn/lstm.hpp"

#include <cmath>
#include <stdexcept>

#include "jl2p/nn/products.hpp"

namespace jl2p::nn {
namespace {

// The gradient w.r.t. the top layer's packed h sequence (H x total steps): d_top_sequence (0 if
// null) plus d_last (H x batch) at each sample's last step.
template <typename Scalar>
Matrix<Scalar> top_sequence_gradient(const PackedLayout& layout, Index H,
                                     const Eigen::Ref<const Matrix<Scalar>>& d_last,
                                     const Matrix<Scalar>* d_top_sequence) {
  const Index total = layout.total_steps();
  const Index B = layout.batch_size();
  Matrix<Scalar> d_h_seq = Matrix<Scalar>::Zero(H, total);
  if (d_top_sequence != nullptr) {
    if (d_top_sequence->rows() != H || d_top_sequence->cols() != total) {
      throw std::logic_error("Lstm::backward: d_top_sequence is not H x total steps");
    }
    d_h_seq = *d_top_sequence;
  }
  for (Index b = 0; b < B; ++b)
    d_h_seq.col(layout.column(b, layout.length(b) - 1)) += d_last.col(b);
  return d_h_seq;
}

}  // namespace

Lstm::Lstm(ParameterLayout& layout, const std::string& name, Index input_size, Index hidden_size,
           int layers)
    : input_(input_size), hidden_(hidden_size) {
  if (layers < 1) throw std::logic_error("Lstm '" + name + "': at least one layer is needed");
  for (int l = 0; l < layers; ++l) {
    const std::string suffix = "_l" + std::to_string(l);
    const Index in = l == 0 ? input_size : hidden_size;
    layers_.push_back({layout.add(name + ".weight_ih" + suffix, 4 * hidden_size, in),
                       layout.add(name + ".weight_hh" + suffix, 4 * hidden_size, hidden_size),
                       layout.add(name + ".bias_ih" + suffix, 4 * hidden_size, 1),
                       layout.add(name + ".bias_hh" + suffix, 4 * hidden_size, 1)});
  }
}

template <typename Scalar>
void Lstm::initialize(ParameterBuffer<Scalar>& params, ParameterInitializer& init) const {
  const double bound = 1.0 / std::sqrt(static_cast<double>(hidden_));
  for (const LayerParams& p : layers_) {
    for (ParamId id : {p.weight_ih, p.weight_hh, p.bias_ih, p.bias_hh}) {
      init.uniform(params[id], bound);
    }
  }
}

template <typename Scalar>
Matrix<Scalar> Lstm::forward(const ParameterBuffer<Scalar>& params, const PackedLayout& layout,
                             const Eigen::Ref<const Matrix<Scalar>>& input,
                             LstmCache<Scalar>& cache) const {
  const Index H = hidden_;
  const Index total = layout.total_steps();
  if (input.rows() != input_ || input.cols() != total) {
    throw std::logic_error("Lstm::forward: input is " + std::to_string(input.rows()) + " x " +
                           std::to_string(input.cols()) + ", expected " + std::to_string(input_) +
                           " x " + std::to_string(total));
  }
  cache.layout = layout;
  cache.input = input;
  cache.layers.resize(layers_.size());
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const LayerParams& p = layers_[l];
    typename LstmCache<Scalar>::Layer& L = cache.layers[l];
    const Matrix<Scalar>& x = l == 0 ? cache.input : cache.layers[l - 1].h;
    // Input projection of every step of every sample: one GEMM.
    L.gates.resize(4 * H, total);
    assign_product(L.gates, params[p.weight_ih], x);
    L.gates.colwise() += params[p.bias_ih].col(0) + params[p.bias_hh].col(0);
    L.c.resize(H, total);
    L.h.resize(H, total);
    L.h_prev.resize(H, total);
    L.c_prev.resize(H, total);
    const auto w_hh = params[p.weight_hh];
    for (Index t = 0; t < layout.max_length(); ++t) {
      const Index n = layout.step_size(t);
      const Index off = layout.step_offset(t);
      if (t == 0) {
        L.h_prev.middleCols(off, n).setZero();
        L.c_prev.middleCols(off, n).setZero();
      } else {
        // The n running samples are the first n of the previous step's block.
        const Index prev = layout.step_offset(t - 1);
        L.h_prev.middleCols(off, n) = L.h.middleCols(prev, n);
        L.c_prev.middleCols(off, n) = L.c.middleCols(prev, n);
        add_product(L.gates.middleCols(off, n), w_hh, L.h_prev.middleCols(off, n));
      }
      kernels::active().functions<Scalar>().lstm_step_forward(
          {kernel_view(L.gates.middleCols(off, n)), kernel_view(L.c_prev.middleCols(off, n)),
           kernel_view(L.c.middleCols(off, n)), kernel_view(L.h.middleCols(off, n))});
    }
  }
  Matrix<Scalar> last(H, layout.batch_size());
  const Matrix<Scalar>& top = cache.layers.back().h;
  for (Index b = 0; b < layout.batch_size(); ++b) {
    last.col(b) = top.col(layout.column(b, layout.length(b) - 1));
  }
  return last;
}

template <typename Scalar>
void Lstm::backward(const ParameterBuffer<Scalar>& params, const LstmCache<Scalar>& cache,
                    const Eigen::Ref<const Matrix<Scalar>>& d_last, ParameterBuffer<Scalar>& grads,
                    Matrix<Scalar>* d_input, const Matrix<Scalar>* d_top_sequence) const {
  const PackedLayout& layout = cache.layout;
  const Index H = hidden_;
  const Index total = layout.total_steps();
  const Index B = layout.batch_size();
  // Gradient w.r.t. the current layer's h sequence; starts as the top layer's.
  Matrix<Scalar> d_h_seq = top_sequence_gradient<Scalar>(layout, H, d_last, d_top_sequence);
  Matrix<Scalar> d_gates(4 * H, total);
  Matrix<Scalar> dh_carry(H, B), dc_carry(H, B), dh(H, B), dc(H, B);
  for (std::size_t l = layers_.size(); l-- > 0;) {
    const LayerParams& p = layers_[l];
    const typename LstmCache<Scalar>::Layer& L = cache.layers[l];
    const auto w_hh = params[p.weight_hh];
    Index carried = 0;  // columns of dh_carry/dc_carry that hold values from step t+1
    for (Index t = layout.max_length(); t-- > 0;) {
      const Index n = layout.step_size(t);
      const Index off = layout.step_offset(t);
      auto dh_t = dh.leftCols(n);
      auto dc_t = dc.leftCols(n);
      dh_t = d_h_seq.middleCols(off, n);
      dc_t.setZero();
      dh_t.leftCols(carried) += dh_carry.leftCols(carried);
      dc_t.leftCols(carried) += dc_carry.leftCols(carried);
      const auto g = L.gates.middleCols(off, n);
      auto dg = d_gates.middleCols(off, n);
      kernels::active().functions<Scalar>().lstm_step_backward(
          {kernel_view(g), kernel_view(L.c.middleCols(off, n)),
           kernel_view(L.c_prev.middleCols(off, n)), kernel_view(dh_t), kernel_view(dc_t),
           kernel_view(dg)});
      if (t > 0) {
        assign_product(dh_carry.leftCols(n), w_hh.transpose(), dg);
        dc_carry.leftCols(n) = dc_t.cwiseProduct(g.middleRows(H, H));
        carried = n;
      }
    }
    const Matrix<Scalar>& x = l == 0 ? cache.input : cache.layers[l - 1].h;
    add_product(grads[p.weight_ih], d_gates, x.transpose());
    const Index n0 = layout.step_size(0);  // step 0 has h_prev = 0: no recurrent gradient
    add_product(grads[p.weight_hh], d_gates.rightCols(total - n0),
                L.h_prev.rightCols(total - n0).transpose());
    const Vector<Scalar> d_bias = d_gates.rowwise().sum();
    grads[p.bias_ih].col(0) += d_bias;
    grads[p.bias_hh].col(0) += d_bias;
    if (l > 0) {
      assign_product(d_h_seq, params[p.weight_ih].transpose(), d_gates);
    } else if (d_input != nullptr) {
      assign_product(*d_input, params[p.weight_ih].transpose(), d_gates);
    }
  }
}

#define JL2P_INSTANTIATE_LSTM(S)                                                                \
  template void Lstm::initialize<S>(ParameterBuffer<S>&, ParameterInitializer&) const;          \
  template Matrix<S> Lstm::forward<S>(const ParameterBuffer<S>&, const PackedLayout&,           \
                                      const Eigen::Ref<const Matrix<S>>&, LstmCache<S>&) const; \
  template void Lstm::backward<S>(const ParameterBuffer<S>&, const LstmCache<S>&,               \
                                  const Eigen::Ref<const Matrix<S>>&, ParameterBuffer<S>&,      \
                                  Matrix<S>*, const Matrix<S>*) const;
JL2P_INSTANTIATE_LSTM(float)
JL2P_INSTANTIATE_LSTM(double)
#undef JL2P_INSTANTIATE_LSTM

}  // namespace jl2p::nn
