// A strict reader of NumPy .npy files (format versions 1.0, 2.0 and 3.0), for the joint
// arrays of HumanML3D-style datasets. Accepts little-endian float32 or float64 ('<f4', '<f8')
// in C order; anything else (big-endian, Fortran order, objects, integers, a header that is
// not the dictionary NumPy writes, a data size that does not match the shape, a NaN) is one
// InputError naming the file and what is wrong.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace jl2p {

struct NpyArray {
  std::vector<std::size_t> shape;
  std::vector<double> values;  // C order, converted to double
};

NpyArray parse_npy(std::string_view bytes, const std::string& source);
NpyArray load_npy(const std::filesystem::path& path);

// Writes `values` with `shape` as a '<f4' or '<f8' .npy (version 1.0) to a byte string.
std::string npy_bytes(const std::vector<std::size_t>& shape, const std::vector<double>& values,
                      bool float32);

}  // namespace jl2p
