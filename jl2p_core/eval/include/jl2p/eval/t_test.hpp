// The two-tailed paired t-test of Table 1 (each model against the first, on per-sample APE),
// with the Student-t distribution computed from the regularised incomplete beta function
// (continued fraction evaluated by the modified Lentz method, as in Numerical Recipes 6.4).
#pragma once

#include <cstddef>
#include <span>
#include <string>

namespace jl2p::eval {

// I_x(a, b) for a, b > 0 and x in [0, 1], to about 1e-14 relative; NaN for arguments outside.
double regularized_incomplete_beta(double a, double b, double x);
// P(T <= t) for Student's t with `dof` > 0 degrees of freedom (infinite t allowed).
double student_t_cdf(double t, double dof);

struct PairedTTest {
  std::size_t pairs = 0;
  double mean_difference = 0;  // mean of (b - a)
  double t = 0;                // mean difference / (sample standard deviation / sqrt(n))
  double dof = 0;              // n - 1
  double p_value = 1;          // two-tailed: P(|T| >= |t|)
};

// Paired test of b against a (b[i] and a[i] measured on the same sample i). InputError if the
// sizes differ, fewer than 2 pairs are given, or a value is not finite. Identical differences
// give t = 0, p = 1 when they are all 0, and t = +-inf, p = 0 otherwise.
PairedTTest paired_t_test(std::span<const double> a, std::span<const double> b);

// The marks of Table 1: "***" p < 0.001, "**" p < 0.01, "*" p < 0.05, else "".
std::string significance_mark(double p_value);

}  // namespace jl2p::eval
