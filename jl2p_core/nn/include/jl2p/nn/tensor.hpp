// Matrix types of the neural-network layers.
//
// Convention of every layer in jl2p/nn: a batch is a column-major matrix whose COLUMNS are the
// samples (features x batch). A sequence batch is "time-major": the columns of step t are one
// contiguous block, so a whole sequence is (features x steps*batch) and one GEMM projects every
// time step at once. Variable-length batches use the packed layout of packed_sequences.hpp.
#pragma once

#include <Eigen/Core>

namespace jl2p::nn {

template <typename Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <typename Scalar>
using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <typename Scalar>
using MatrixMap = Eigen::Map<Matrix<Scalar>>;
template <typename Scalar>
using ConstMatrixMap = Eigen::Map<const Matrix<Scalar>>;

using Index = Eigen::Index;

}  // namespace jl2p::nn
