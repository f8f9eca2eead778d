// Every kernel set this CPU runs (jl2p/nn/kernels.hpp) against plain loops in double: the matrix
// products in every transposition and the recurrent cells' steps, within the rounding of float
// sums; and the choice of a set by name.
#include "jl2p/nn/kernels.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "jl2p/nn/products.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::nn::kernels {
namespace {

using ::testing::HasSubstr;

// A column-major matrix with a stride larger than its rows, as the layers' blocks have.
template <typename Scalar>
struct Strided {
  Index rows, cols, stride;
  std::vector<Scalar> data;
  Strided(Index r, Index c, std::mt19937& rng) : rows(r), cols(c), stride(r + 3) {
    std::uniform_real_distribution<double> u(-1, 1);
    data.resize(static_cast<std::size_t>(stride * std::max<Index>(c, 1)));
    for (Scalar& x : data) x = static_cast<Scalar>(u(rng));
  }
  Scalar& at(Index r, Index c) { return data[static_cast<std::size_t>(r + c * stride)]; }
  double get(Index r, Index c) const { return data[static_cast<std::size_t>(r + c * stride)]; }
  View<Scalar> view() { return {data.data(), rows, cols, stride}; }
  ConstView<Scalar> cview() const { return {data.data(), rows, cols, stride}; }
};

// The larger of `worst` and |error|, NaN if either is: a kernel that writes NaN fails.
double worse(double worst, double error) {
  return !(std::abs(error) <= worst) ? std::abs(error) : worst;
}

template <typename Scalar>
void check_gemm(const KernelSet& set, double tolerance) {
  std::mt19937 rng(7);
  struct Shape {
    Index m, n, k;
  };
  // Large enough for the blocked GEMM path, small (Eigen's lazy product), a vector, an empty sum.
  for (const Shape s : {Shape{70, 65, 130}, Shape{5, 3, 4}, Shape{37, 1, 19}, Shape{6, 4, 0}}) {
    for (int transpose = 0; transpose < 4; ++transpose) {
      const bool ta = (transpose & 1) != 0, tb = (transpose & 2) != 0;
      for (const int variant : {0, 1, 2, 3}) {  // assign or accumulate, alpha 1 or 0.5
        const bool accumulate = (variant & 1) != 0;
        const Strided<Scalar> a(ta ? s.k : s.m, ta ? s.m : s.k, rng);
        const Strided<Scalar> b(tb ? s.n : s.k, tb ? s.k : s.n, rng);
        Strided<Scalar> c(s.m, s.n, rng);
        const Strided<Scalar> before = c;
        const Scalar alpha = static_cast<Scalar>((variant & 2) != 0 ? 0.5 : 1.0);
        set.functions<Scalar>().gemm({c.view(), a.cview(), ta, b.cview(), tb, alpha, accumulate});
        double worst = 0;
        for (Index i = 0; i < s.m; ++i) {
          for (Index j = 0; j < s.n; ++j) {
            double sum = 0;
            for (Index p = 0; p < s.k; ++p) {
              sum += (ta ? a.get(p, i) : a.get(i, p)) * (tb ? b.get(j, p) : b.get(p, j));
            }
            const double expected = alpha * sum + (accumulate ? before.get(i, j) : 0.0);
            worst = worse(worst, c.get(i, j) - expected);
          }
        }
        EXPECT_LE(worst, tolerance * std::sqrt(static_cast<double>(s.k) + 1))
            << set.name << " " << s.m << "x" << s.n << "x" << s.k << " ta " << ta << " tb " << tb
            << " accumulate " << accumulate << " alpha " << alpha;
        // The padding between columns is never written.
        for (Index j = 0; j < s.n; ++j) {
          for (Index i = s.m; i < c.stride; ++i) ASSERT_EQ(c.get(i, j), before.get(i, j));
        }
      }
    }
  }
}

TEST(KernelsTest, EverySetMultipliesInEveryTranspositionWithinRounding) {
  for (const KernelSet* set : runnable_sets()) {
    check_gemm<float>(*set, 2e-6);
    check_gemm<double>(*set, 1e-14);
  }
}

double sigmoid(double x) {
  return 1 / (1 + std::exp(-x));
}

template <typename Scalar>
void check_lstm(const KernelSet& set, double tolerance) {
  std::mt19937 rng(11);
  const Index H = 19, n = 5;
  Strided<Scalar> gates(4 * H, n, rng), c_prev(H, n, rng), c(H, n, rng), h(H, n, rng);
  const Strided<Scalar> pre = gates;
  set.functions<Scalar>().lstm_step_forward({gates.view(), c_prev.cview(), c.view(), h.view()});
  Strided<Scalar> dh(H, n, rng), dc(H, n, rng), d_gates(4 * H, n, rng);
  const Strided<Scalar> dc_in = dc;
  set.functions<Scalar>().lstm_step_backward(
      {gates.cview(), c.cview(), c_prev.cview(), dh.cview(), dc.view(), d_gates.view()});
  double worst = 0;
  for (Index j = 0; j < n; ++j) {
    for (Index r = 0; r < H; ++r) {
      const double i = sigmoid(pre.get(r, j)), f = sigmoid(pre.get(H + r, j));
      const double g = std::tanh(pre.get(2 * H + r, j)), o = sigmoid(pre.get(3 * H + r, j));
      const double cell = f * c_prev.get(r, j) + i * g, tc = std::tanh(cell);
      const double d_c = dc_in.get(r, j) + dh.get(r, j) * o * (1 - tc * tc);
      const double expected[] = {i,
                                 f,
                                 g,
                                 o,
                                 cell,
                                 o * tc,
                                 d_c,
                                 d_c * g * i * (1 - i),
                                 d_c * c_prev.get(r, j) * f * (1 - f),
                                 d_c * i * (1 - g * g),
                                 dh.get(r, j) * tc * o * (1 - o)};
      const double got[] = {gates.get(r, j),
                            gates.get(H + r, j),
                            gates.get(2 * H + r, j),
                            gates.get(3 * H + r, j),
                            c.get(r, j),
                            h.get(r, j),
                            dc.get(r, j),
                            d_gates.get(r, j),
                            d_gates.get(H + r, j),
                            d_gates.get(2 * H + r, j),
                            d_gates.get(3 * H + r, j)};
      for (std::size_t q = 0; q < std::size(got); ++q) {
        worst = worse(worst, got[q] - expected[q]);
      }
    }
  }
  EXPECT_LE(worst, tolerance) << set.name;
}

template <typename Scalar>
void check_gru(const KernelSet& set, double tolerance) {
  std::mt19937 rng(13);
  const Index H = 21, n = 3;
  Strided<Scalar> gates(3 * H, n, rng), gh(3 * H, n, rng), h_prev(H, n, rng);
  Strided<Scalar> hidden_n(H, n, rng), h(H, n, rng);
  const Strided<Scalar> pre = gates;
  set.functions<Scalar>().gru_step_forward(
      {gates.view(), gh.cview(), h_prev.cview(), hidden_n.view(), h.view()});
  Strided<Scalar> dh(H, n, rng), d_gi(3 * H, n, rng), d_gh(3 * H, n, rng), dh_prev(H, n, rng);
  set.functions<Scalar>().gru_step_backward({gates.cview(), hidden_n.cview(), h_prev.cview(),
                                             dh.cview(), d_gi.view(), d_gh.view(), dh_prev.view()});
  double worst = 0;
  for (Index j = 0; j < n; ++j) {
    for (Index q = 0; q < H; ++q) {
      const double r = sigmoid(pre.get(q, j) + gh.get(q, j));
      const double z = sigmoid(pre.get(H + q, j) + gh.get(H + q, j));
      const double nn = std::tanh(pre.get(2 * H + q, j) + r * gh.get(2 * H + q, j));
      const double d = dh.get(q, j);
      const double d_n = d * (1 - z) * (1 - nn * nn);
      const double d_r = d_n * gh.get(2 * H + q, j) * r * (1 - r);
      const double d_z = d * (h_prev.get(q, j) - nn) * z * (1 - z);
      const double expected[] = {r,
                                 z,
                                 nn,
                                 gh.get(2 * H + q, j),
                                 (1 - z) * nn + z * h_prev.get(q, j),
                                 d_r,
                                 d_z,
                                 d_n,
                                 d_r,
                                 d_z,
                                 d_n * r,
                                 d * z};
      const double got[] = {
          gates.get(q, j), gates.get(H + q, j), gates.get(2 * H + q, j), hidden_n.get(q, j),
          h.get(q, j),     d_gi.get(q, j),      d_gi.get(H + q, j),      d_gi.get(2 * H + q, j),
          d_gh.get(q, j),  d_gh.get(H + q, j),  d_gh.get(2 * H + q, j),  dh_prev.get(q, j)};
      for (std::size_t k = 0; k < std::size(got); ++k) {
        worst = worse(worst, got[k] - expected[k]);
      }
    }
  }
  EXPECT_LE(worst, tolerance) << set.name;
}

TEST(KernelsTest, EverySetStepsTheRecurrentCellsWithinRounding) {
  for (const KernelSet* set : runnable_sets()) {
    check_lstm<float>(*set, 2e-6);
    check_lstm<double>(*set, 1e-14);
    check_gru<float>(*set, 2e-6);
    check_gru<double>(*set, 1e-14);
  }
}

// Every set blocks its products for the same L1 size whatever the CPU reports (48 KiB on some
// recent cores, 32 KiB on most x86-64 ones): the order of each sum, and so a training run's
// weights, is then the set's own, not the CPU's.
TEST(KernelsTest, EverySetBlocksItsProductsForOneL1SizeWhateverTheCpu) {
  for (const KernelSet* set : runnable_sets()) EXPECT_EQ(set->blocking_l1_bytes(), 32 * 1024);
}

TEST(KernelsTest, TheGenericSetRunsEverywhereAndTheActiveOneIsTheFastestUnlessForced) {
  const std::vector<const KernelSet*> sets = runnable_sets();
  ASSERT_FALSE(sets.empty());
  EXPECT_STREQ(sets.front()->name, "generic");
  if (std::getenv("JL2P_KERNELS") == nullptr) {
    EXPECT_EQ(&active(), sets.back());
    EXPECT_THAT(describe_active(), HasSubstr("chosen from the CPU"));
  }
  const KernelSet& before = active();
  for (const KernelSet* set : sets) {
    const ScopedSelection selection(set->name);
    EXPECT_EQ(&active(), set);
    EXPECT_THAT(describe_active(), HasSubstr(std::string(set->name) + " ("));
    EXPECT_THAT(describe_active(), HasSubstr("selected by the program"));
  }
  EXPECT_EQ(&active(), &before);  // each selection ended with its scope
}

TEST(KernelsTest, AnUnknownOrUnavailableSetIsOneErrorNamingIt) {
  const KernelSet& before = active();
  EXPECT_THAT(testing::input_error_of([] { select("avx1024"); }),
              HasSubstr("'avx1024' is not a kernel set (expected generic, avx2 or avx512)"));
  for (const KernelSet* set : built_sets()) {
    if (cpu_runs(*set)) continue;
    EXPECT_THAT(testing::input_error_of([&] { select(set->name); }),
                HasSubstr("this CPU cannot run the '" + std::string(set->name) + "' kernels"));
  }
  EXPECT_EQ(&active(), &before);  // a refused choice changes nothing
}

TEST(KernelsTest, TheProductHelpersCheckShapesAndResizePlainMatrices) {
  Matrix<double> a = Matrix<double>::Random(4, 3), b = Matrix<double>::Random(3, 2);
  Matrix<double> c;
  assign_product(c, a, b);
  EXPECT_TRUE(c.isApprox(a * b, 1e-14));
  const Matrix<double> e = Matrix<double>::Random(2, 3);
  add_product(c, a, e.transpose(), 2.0);
  EXPECT_TRUE(c.isApprox(a * b + 2 * a * e.transpose(), 1e-14));
  Matrix<double> d(2, 2);
  EXPECT_THROW(assign_product(d.leftCols(1), a, b), std::logic_error);
}

}  // namespace
}  // namespace jl2p::nn::kernels
