// One kernel set (jl2p/nn/kernel_interface.hpp), included by one translation unit per instruction
// set after it defines JL2P_KERNEL_SET (generic, avx2 or avx512); the build gives each unit its
// own -march (jl2p_core/nn/CMakeLists.txt).
//
// Eigen is included here under a private name (jl2p_eigen_<set>): the templates instantiated for
// one instruction set are then other symbols than the rest of the program's, so the linker can
// never hand AVX-512 code to a caller that runs on a CPU without it (or SSE code to a kernel).
// Only the plain structs of kernel_interface.hpp cross; this copy of Eigen allocates and frees its
// own scratch blocks, aligned as its packets need. Nothing else with external linkage may be
// instantiated here (scripts/check-isa.sh checks the program for it).
#ifndef JL2P_KERNEL_SET
#error "define JL2P_KERNEL_SET (generic, avx2 or avx512) before including kernel_set.inc"
#endif

#include <cstddef>

#include "jl2p/nn/kernel_interface.hpp"

#define JL2P_KERNEL_CAT_(a, b) a##b
#define JL2P_KERNEL_CAT(a, b) JL2P_KERNEL_CAT_(a, b)

// The global EIGEN_MALLOC_ALREADY_ALIGNED=1 (Ceres's setting) holds for 16-byte packets only;
// this copy works out its own (0 for AVX: 32- or 64-byte aligned scratch blocks).
#undef EIGEN_MALLOC_ALREADY_ALIGNED
#define Eigen JL2P_KERNEL_CAT(jl2p_eigen_, JL2P_KERNEL_SET)
#include <Eigen/Core>

namespace jl2p::nn::kernels::JL2P_KERNEL_SET {
namespace {

template <typename Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <typename Scalar>
using MutableMap = Eigen::Map<Matrix<Scalar>, Eigen::Unaligned, Eigen::OuterStride<>>;
template <typename Scalar>
using ConstMap = Eigen::Map<const Matrix<Scalar>, Eigen::Unaligned, Eigen::OuterStride<>>;

template <typename Scalar>
MutableMap<Scalar> map(View<Scalar> v) {
  return MutableMap<Scalar>(v.data, v.rows, v.cols, Eigen::OuterStride<>(v.stride));
}
template <typename Scalar>
ConstMap<Scalar> map(ConstView<Scalar> v) {
  return ConstMap<Scalar>(v.data, v.rows, v.cols, Eigen::OuterStride<>(v.stride));
}

template <typename Scalar, typename A, typename B>
void multiply(const Gemm<Scalar>& g, const A& a, const B& b) {
  MutableMap<Scalar> c = map(g.c);
  if (g.accumulate) {
    if (g.alpha == Scalar(1)) {
      c.noalias() += a * b;
    } else {
      c.noalias() += g.alpha * (a * b);
    }
  } else if (g.alpha == Scalar(1)) {
    c.noalias() = a * b;
  } else {
    c.noalias() = g.alpha * (a * b);
  }
}

// Eigen cuts a product's inner dimension into blocks sized from the L1 data cache it reads off
// the CPU and sums the blocks in turn, so on another L1 (48 KiB on some recent cores, 32 KiB on
// most x86-64 ones) the sums round otherwise and a training run drifts from the same run
// elsewhere. Fixed sizes make this set's results the same on every CPU that runs it; L2 and L3
// only set how rows and columns are cut, not the order of any sum (bytes).
constexpr std::ptrdiff_t kPinnedL1 = 32 * 1024, kPinnedL2 = 1024 * 1024, kPinnedL3 = 32 << 20;

void pin_cache_sizes() {
  static const bool pinned = [] {
    Eigen::setCpuCacheSizes(kPinnedL1, kPinnedL2, kPinnedL3);
    return true;
  }();
  (void)pinned;
}

std::ptrdiff_t blocking_l1_bytes() {
  pin_cache_sizes();
  return Eigen::l1CacheSize();
}

template <typename Scalar>
void gemm(const Gemm<Scalar>& g) {
  pin_cache_sizes();
  const ConstMap<Scalar> a = map(g.a);
  const ConstMap<Scalar> b = map(g.b);
  if (g.transpose_a && g.transpose_b) {
    multiply(g, a.transpose(), b.transpose());
  } else if (g.transpose_a) {
    multiply(g, a.transpose(), b);
  } else if (g.transpose_b) {
    multiply(g, a, b.transpose());
  } else {
    multiply(g, a, b);
  }
}

template <typename Scalar>
void lstm_step_forward(const LstmStepForward<Scalar>& k) {
  const Index H = k.c.rows;
  MutableMap<Scalar> g = map(k.gates);
  MutableMap<Scalar> c = map(k.c);
  g.topRows(2 * H) = g.topRows(2 * H).array().logistic();  // i, f
  g.middleRows(2 * H, H) = g.middleRows(2 * H, H).array().tanh();
  g.bottomRows(H) = g.bottomRows(H).array().logistic();  // o
  c = g.middleRows(H, H).cwiseProduct(map(k.c_prev)) +
      g.topRows(H).cwiseProduct(g.middleRows(2 * H, H));
  map(k.h) = g.bottomRows(H).cwiseProduct(c.array().tanh().matrix());
}

template <typename Scalar>
void lstm_step_backward(const LstmStepBackward<Scalar>& k) {
  const Index H = k.c.rows;
  const ConstMap<Scalar> g = map(k.gates);
  const auto gi = g.topRows(H).array();
  const auto gf = g.middleRows(H, H).array();
  const auto gg = g.middleRows(2 * H, H).array();
  const auto go = g.bottomRows(H).array();
  const auto dh = map(k.dh).array();
  MutableMap<Scalar> dc = map(k.dc);
  MutableMap<Scalar> dg = map(k.d_gates);
  const Matrix<Scalar> tanh_c = map(k.c).array().tanh().matrix();
  // h = o * tanh(c)
  dg.bottomRows(H) = (dh * tanh_c.array() * go * (1 - go)).matrix();
  dc.array() += dh * go * (1 - tanh_c.array().square());
  // c = f * c_prev + i * g
  dg.topRows(H) = (dc.array() * gg * gi * (1 - gi)).matrix();
  dg.middleRows(H, H) = (dc.array() * map(k.c_prev).array() * gf * (1 - gf)).matrix();
  dg.middleRows(2 * H, H) = (dc.array() * gi * (1 - gg.square())).matrix();
}

template <typename Scalar>
void gru_step_forward(const GruStepForward<Scalar>& k) {
  const Index H = k.h.rows;
  MutableMap<Scalar> g = map(k.gates);
  const ConstMap<Scalar> gh = map(k.gh);
  g.topRows(2 * H) = (g.topRows(2 * H) + gh.topRows(2 * H)).array().logistic().matrix();
  map(k.hidden_n) = gh.bottomRows(H);
  g.bottomRows(H) =
      (g.bottomRows(H).array() + g.topRows(H).array() * gh.bottomRows(H).array()).tanh().matrix();
  const auto z = g.middleRows(H, H).array();
  const auto n = g.bottomRows(H).array();
  map(k.h) = ((1 - z) * n + z * map(k.h_prev).array()).matrix();
}

template <typename Scalar>
void gru_step_backward(const GruStepBackward<Scalar>& k) {
  const Index H = k.dh.rows;
  const ConstMap<Scalar> gates = map(k.gates);
  const auto r = gates.topRows(H).array();
  const auto z = gates.middleRows(H, H).array();
  const auto n = gates.bottomRows(H).array();
  const auto d = map(k.dh).array();
  MutableMap<Scalar> d_gi = map(k.d_gi);
  MutableMap<Scalar> d_gh = map(k.d_gh);
  // n pre-activation: input part directly, hidden part through r.
  d_gi.bottomRows(H) = (d * (1 - z) * (1 - n.square())).matrix();
  d_gh.bottomRows(H) = (d_gi.bottomRows(H).array() * r).matrix();
  // r pre-activation (shared by input and hidden parts).
  d_gi.topRows(H) = (d_gi.bottomRows(H).array() * map(k.hidden_n).array() * r * (1 - r)).matrix();
  // z pre-activation.
  d_gi.middleRows(H, H) = (d * (map(k.h_prev).array() - n) * z * (1 - z)).matrix();
  d_gh.topRows(2 * H) = d_gi.topRows(2 * H);
  map(k.dh_prev) = (d * z).matrix();
}

template <typename Scalar>
constexpr Functions<Scalar> functions() {
  return {&gemm<Scalar>, &lstm_step_forward<Scalar>, &lstm_step_backward<Scalar>,
          &gru_step_forward<Scalar>, &gru_step_backward<Scalar>};
}

}  // namespace
}  // namespace jl2p::nn::kernels::JL2P_KERNEL_SET

namespace jl2p::nn::kernels {

const KernelSet& JL2P_KERNEL_CAT(JL2P_KERNEL_SET, _kernel_set)() {
  static constexpr KernelSet set{
      JL2P_KERNEL_SET_NAME, JL2P_KERNEL_SET_INSTRUCTIONS, JL2P_KERNEL_SET::functions<float>(),
      JL2P_KERNEL_SET::functions<double>(), &JL2P_KERNEL_SET::blocking_l1_bytes};
  return set;
}

}  // namespace jl2p::nn::kernels

#undef Eigen
