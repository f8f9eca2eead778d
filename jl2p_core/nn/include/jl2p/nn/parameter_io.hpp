// Weights in a jl2p binary file (util/binary_file.hpp), by name, for the model file and
// checkpoints. Payload section written by write_parameters, little-endian:
//
//   u64 tensor count
//   per tensor, in layout order:
//     string name        (u64 length + bytes, e.g. "pe.lstm.weight_ih_l0")
//     u64 rows, u64 cols (rows = output size for weights; an embedding is dim x vocabulary)
//     float32 array      (u64 count = rows * cols, then the values COLUMN-major; transpose to
//                         get PyTorch's row-major (rows x cols) tensor, except that an embedding
//                         table's bytes are already PyTorch's (vocabulary x dim) weight)
#pragma once

#include <limits>

#include "jl2p/nn/parameters.hpp"
#include "jl2p/util/binary_file.hpp"

namespace jl2p::nn {

template <typename Scalar>
void write_parameters(BinaryWriter& writer, const ParameterBuffer<Scalar>& params);

// Fills `params`, whose layout says what must be there: the same tensors, names and shapes in
// the same order, finite values. Anything else is an InputError naming the file and tensor.
// `max_magnitude`: a value of larger magnitude fails the read (a damaged file; trained weights
// are far smaller, but optimiser moments need not be).
template <typename Scalar>
void read_parameters(BinaryReader& reader, ParameterBuffer<Scalar>& params,
                     double max_magnitude = std::numeric_limits<double>::infinity());

}  // namespace jl2p::nn
