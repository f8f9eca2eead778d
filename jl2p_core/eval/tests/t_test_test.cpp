// The paired t-test and the Student-t distribution against hand-computed values.
#include "jl2p/eval/t_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "jl2p/util/error.hpp"

namespace jl2p::eval {
namespace {

TEST(IncompleteBeta, MatchesClosedForms) {
  // I_x(1, 1) = x; I_x(2, 3) = sum_{j=2..4} C(4, j) x^j (1-x)^(4-j) = 0.3483 at x = 0.3.
  EXPECT_NEAR(regularized_incomplete_beta(1, 1, 0.37), 0.37, 1e-14);
  EXPECT_NEAR(regularized_incomplete_beta(2, 3, 0.3), 6 * 0.09 * 0.49 + 4 * 0.027 * 0.7 + 0.0081,
              1e-14);
  // Both branches of the continued fraction (x below and above (a + 1) / (a + b + 2)).
  EXPECT_NEAR(regularized_incomplete_beta(3, 2, 0.7), 1 - regularized_incomplete_beta(2, 3, 0.3),
              1e-14);
  EXPECT_EQ(regularized_incomplete_beta(2, 3, 0), 0);
  EXPECT_EQ(regularized_incomplete_beta(2, 3, 1), 1);
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(-1, 3, 0.5)));
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(2, 3, 1.5)));
}

TEST(StudentT, MatchesClosedFormsAndNumericIntegration) {
  // dof 1 is the Cauchy distribution: F(t) = 1/2 + atan(t) / pi.
  EXPECT_NEAR(student_t_cdf(2, 1), 0.5 + std::atan(2.0) / std::numbers::pi, 1e-13);
  // dof 2: F(t) = 1/2 + t / (2 sqrt(t^2 + 2)).
  EXPECT_NEAR(student_t_cdf(-1.5, 2), 0.5 - 1.5 / (2 * std::sqrt(1.5 * 1.5 + 2)), 1e-13);
  EXPECT_NEAR(student_t_cdf(0, 7), 0.5, 1e-15);
  // Two-tailed p values from Simpson integration of the t density (python3, 200000 intervals):
  // t = 2 with 30 dof: 0.054625044963; t = 3.5 with 59 dof: 0.000892466635; t = 0.5 with 200.5.
  EXPECT_NEAR(2 * student_t_cdf(-2.0, 30), 0.054625044963, 1e-10);
  EXPECT_NEAR(2 * student_t_cdf(-3.5, 59), 0.000892466635, 1e-11);
  EXPECT_NEAR(2 * (1 - student_t_cdf(0.5, 200.5)), 0.617623382623, 1e-10);
  EXPECT_EQ(student_t_cdf(std::numeric_limits<double>::infinity(), 3), 1);
  EXPECT_EQ(student_t_cdf(-std::numeric_limits<double>::infinity(), 3), 0);
}

TEST(PairedTTest, MatchesAHandComputedCaseWithTwoDegreesOfFreedom) {
  // d = b - a = (2, 1, 5): mean 8/3, sample variance 13/3, t = (8/3) / sqrt(13/9) = 8 / sqrt(13);
  // dof 2: p = 1 - t / sqrt(t^2 + 2) = 1 - 8 / sqrt(90) = 0.156725957288.
  const std::vector<double> a = {10, 20, 30};
  const std::vector<double> b = {12, 21, 35};
  const PairedTTest test = paired_t_test(a, b);
  EXPECT_EQ(test.pairs, 3u);
  EXPECT_NEAR(test.mean_difference, 8.0 / 3.0, 1e-14);
  EXPECT_NEAR(test.t, 8 / std::sqrt(13.0), 1e-13);
  EXPECT_EQ(test.dof, 2);
  EXPECT_NEAR(test.p_value, 1 - 8 / std::sqrt(90.0), 1e-13);
  EXPECT_NEAR(test.p_value, 0.156725957288, 1e-12);
  // Swapping the models flips t, keeps p.
  const PairedTTest swapped = paired_t_test(b, a);
  EXPECT_NEAR(swapped.t, -test.t, 1e-13);
  EXPECT_NEAR(swapped.p_value, test.p_value, 1e-13);
}

TEST(PairedTTest, MatchesHandComputedCasesWithOneAndFourDegreesOfFreedom) {
  // d = (1, 3): mean 2, sd sqrt(2), se 1, t = 2; Cauchy: p = 1 - (2 / pi) atan(2) = 0.295167235301.
  const PairedTTest one = paired_t_test(std::vector<double>{0, 0}, std::vector<double>{1, 3});
  EXPECT_NEAR(one.t, 2, 1e-14);
  EXPECT_NEAR(one.p_value, 0.295167235301, 1e-12);
  // d = (1, 0, 1, 1, 2): mean 1, variance 0.5, t = 1 / sqrt(0.1) = sqrt(10); dof 4, closed form
  // F(t) = 1/2 + 3/8 t / sqrt(u) (1 - t^2 / (12 u)), u = 1 + t^2 / 4: p = 0.034109423167.
  const PairedTTest four =
      paired_t_test(std::vector<double>{1, 2, 3, 4, 5}, std::vector<double>{2, 2, 4, 5, 7});
  EXPECT_NEAR(four.t, std::sqrt(10.0), 1e-13);
  EXPECT_EQ(four.dof, 4);
  EXPECT_NEAR(four.p_value, 0.034109423167, 1e-12);
  EXPECT_EQ(significance_mark(four.p_value), "*");
}

TEST(PairedTTest, IdenticalAndConstantDifferences) {
  const std::vector<double> a = {1, 2, 3};
  const PairedTTest same = paired_t_test(a, a);
  EXPECT_EQ(same.t, 0);
  EXPECT_EQ(same.p_value, 1);
  const PairedTTest shifted = paired_t_test(a, std::vector<double>{2, 3, 4});
  EXPECT_TRUE(std::isinf(shifted.t) && shifted.t > 0);
  EXPECT_EQ(shifted.p_value, 0);
}

TEST(PairedTTest, RejectsUnpairedTooFewAndNonFiniteValues) {
  EXPECT_THROW(paired_t_test(std::vector<double>{1, 2}, std::vector<double>{1, 2, 3}), InputError);
  EXPECT_THROW(paired_t_test(std::vector<double>{1}, std::vector<double>{1}), InputError);
  EXPECT_THROW(paired_t_test(std::vector<double>{1, std::nan("")}, std::vector<double>{1, 2}),
               InputError);
}

TEST(SignificanceMark, FollowsTable1) {
  EXPECT_EQ(significance_mark(0.0005), "***");
  EXPECT_EQ(significance_mark(0.005), "**");
  EXPECT_EQ(significance_mark(0.02), "*");
  EXPECT_EQ(significance_mark(0.2), "");
  EXPECT_EQ(significance_mark(0.001), "**");  // strict inequalities
}

}  // namespace
}  // namespace jl2p::eval
