// The interface of one kernel set: plain structs of pointers and sizes, nothing of Eigen and no
// library type, because each kernel set is compiled for its own instruction set with a private
// copy of Eigen (jl2p_core/nn/src/kernels/kernel_set.inc) and only these structs cross between them
// and the rest of the program.
//
// Every matrix is column-major: element (r, c) of a View is data[r + c * stride], stride >= rows.
// Hidden size H is the rows of `h`; a step of n samples has n columns.
#pragma once

#include <cstddef>
#include <type_traits>

namespace jl2p::nn::kernels {

using Index = std::ptrdiff_t;

template <typename Scalar>
struct View {
  Scalar* data;
  Index rows;
  Index cols;
  Index stride;  // elements from one column to the next

  // A writable view reads as a read-only one.
  operator View<const Scalar>() const requires(!std::is_const_v<Scalar>) {
    return {data, rows, cols, stride};
  }
};
template <typename Scalar>
using ConstView = View<const Scalar>;

// c = alpha * op(a) * op(b), or c += that when `accumulate`; op transposes where asked. No
// operand overlaps c.
template <typename Scalar>
struct Gemm {
  View<Scalar> c;
  ConstView<Scalar> a;
  bool transpose_a;
  ConstView<Scalar> b;
  bool transpose_b;
  Scalar alpha;
  bool accumulate;
};

// One LSTM step (PyTorch's gate order i, f, g, o): `gates` (4H x n) holds the pre-activations
// and receives the activations; c = f * c_prev + i * g, h = o * tanh(c).
template <typename Scalar>
struct LstmStepForward {
  View<Scalar> gates;
  ConstView<Scalar> c_prev;
  View<Scalar> c;
  View<Scalar> h;
};

// Its backward: from the activations, c, c_prev and dh (H x n), adds the path through h to dc
// (H x n, in: from step t+1; out: d loss / d c of this step) and writes d_gates (4H x n, the
// pre-activations' gradient).
template <typename Scalar>
struct LstmStepBackward {
  ConstView<Scalar> gates;
  ConstView<Scalar> c;
  ConstView<Scalar> c_prev;
  ConstView<Scalar> dh;
  View<Scalar> dc;
  View<Scalar> d_gates;
};

// One GRU step (PyTorch's gate order r, z, n): `gates` (3H x n) holds W_ih x + b_ih and
// receives r, z, n; gh = W_hh h_prev + b_hh. hidden_n keeps gh's n rows (for the backward);
// h = (1 - z) * n + z * h_prev.
template <typename Scalar>
struct GruStepForward {
  View<Scalar> gates;
  ConstView<Scalar> gh;
  ConstView<Scalar> h_prev;
  View<Scalar> hidden_n;
  View<Scalar> h;
};

// Its backward, without the recurrent product: d_gi and d_gh (3H x n) are the gradients of the
// input and hidden pre-activations, dh_prev = dh * z (the caller adds W_hh^T d_gh).
template <typename Scalar>
struct GruStepBackward {
  ConstView<Scalar> gates;
  ConstView<Scalar> hidden_n;
  ConstView<Scalar> h_prev;
  ConstView<Scalar> dh;
  View<Scalar> d_gi;
  View<Scalar> d_gh;
  View<Scalar> dh_prev;
};

template <typename Scalar>
struct Functions {
  void (*gemm)(const Gemm<Scalar>&);
  void (*lstm_step_forward)(const LstmStepForward<Scalar>&);
  void (*lstm_step_backward)(const LstmStepBackward<Scalar>&);
  void (*gru_step_forward)(const GruStepForward<Scalar>&);
  void (*gru_step_backward)(const GruStepBackward<Scalar>&);
};

struct KernelSet {
  const char* name;          // what JL2P_KERNELS says: "generic", "avx2" or "avx512"
  const char* instructions;  // what it is compiled for, for `jl2p version`
  Functions<float> f32;
  Functions<double> f64;
  // The L1 size (bytes) the set's products are blocked for: fixed, not the CPU's, so that the
  // set's sums are the same on every CPU that runs it.
  std::ptrdiff_t (*blocking_l1_bytes)();

  template <typename Scalar>
  const Functions<Scalar>& functions() const {
    if constexpr (std::is_same_v<Scalar, float>) {
      return f32;
    } else {
      return f64;
    }
  }
};

// The kernel sets of this build, each defined in its own translation unit. The AVX ones exist on
// x86-64 builds only (JL2P_KERNELS_X86).
const KernelSet& generic_kernel_set();
#if defined(JL2P_KERNELS_X86)
const KernelSet& avx2_kernel_set();
const KernelSet& avx512_kernel_set();
#endif

}  // namespace jl2p::nn::kernels
