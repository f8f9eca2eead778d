// Finite-difference gradient checks for the nn layers and the model (double precision).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "jl2p/nn/parameters.hpp"

namespace jl2p::nn::testing {

// Central-difference step; in double the truncation and rounding errors are then ~1e-11.
inline constexpr double kStep = 1e-5;
// The project's bar for every layer: relative error of analytic vs numerical gradients.
inline constexpr double kMaxRelativeError = 1e-6;

// Norm-wise relative error ||a - n|| / max(||a||, ||n||) (0 if both are 0).
inline double relative_error(const Eigen::Ref<const Matrix<double>>& analytic,
                             const Eigen::Ref<const Matrix<double>>& numerical) {
  const double scale = std::max(analytic.norm(), numerical.norm());
  return scale == 0 ? 0.0 : (analytic - numerical).norm() / scale;
}

// Numerical gradient of loss() w.r.t. every entry of `values` (modified in place, restored).
inline Matrix<double> numerical_gradient(Eigen::Ref<Matrix<double>> values,
                                         const std::function<double()>& loss) {
  Matrix<double> grad(values.rows(), values.cols());
  for (Index i = 0; i < values.size(); ++i) {
    double& v = values.data()[i];
    const double saved = v;
    v = saved + kStep;
    const double up = loss();
    v = saved - kStep;
    const double down = loss();
    v = saved;
    grad.data()[i] = (up - down) / (2 * kStep);
  }
  return grad;
}

// Checks every tensor of `params` against `analytic`; every trainable tensor must receive a
// non-zero gradient (so a check cannot pass by computing nothing), frozen ones a zero one.
inline void expect_parameter_gradients_match(ParameterBuffer<double>& params,
                                             const ParameterBuffer<double>& analytic,
                                             const std::function<double()>& loss) {
  for (const ParameterEntry& e : params.layout().entries()) {
    const ParamId id = *params.layout().find(e.name);
    const Matrix<double> numerical = numerical_gradient(params[id], loss);
    const Matrix<double> computed = analytic[id];
    if (!e.trainable) {
      EXPECT_EQ(computed.norm(), 0.0) << e.name << " is frozen but got a gradient";
      continue;
    }
    EXPECT_GT(computed.norm(), 0.0) << e.name << " got no gradient";
    EXPECT_LT(relative_error(computed, numerical), kMaxRelativeError)
        << e.name << "\nanalytic:\n"
        << computed << "\nnumerical:\n"
        << numerical;
  }
}

// Checks a layer's parameter gradients and its gradient w.r.t. its input.
inline void expect_gradients_match(ParameterBuffer<double>& params,
                                   const ParameterBuffer<double>& analytic,
                                   Eigen::Ref<Matrix<double>> input, const Matrix<double>& d_input,
                                   const std::function<double()>& loss) {
  expect_parameter_gradients_match(params, analytic, loss);
  EXPECT_LT(relative_error(d_input, numerical_gradient(input, loss)), kMaxRelativeError)
      << "gradient w.r.t. the input";
}

// A random matrix with entries uniform in [-scale, scale], deterministic for a seed.
inline Matrix<double> random_matrix(Index rows, Index cols, std::uint64_t seed,
                                    double scale = 1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  Matrix<double> m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
  return m;
}

}  // namespace jl2p::nn::testing
