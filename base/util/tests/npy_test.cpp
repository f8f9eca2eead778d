#include "jl2p/util/npy.hpp"

#include <gtest/gtest.h>

#include "jl2p/testing/input_error.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

std::string npy_error(const std::string& bytes) {
  return testing::input_error_of([&] { parse_npy(bytes, "j.npy"); });
}

TEST(Npy, ReadsWhatNumpyWritesInFloat32AndFloat64) {
  const std::vector<double> values = {1.5, -2.25, 3e5, 0.1, 7, 8};
  for (const bool float32 : {true, false}) {
    const std::string bytes = npy_bytes({2, 3}, values, float32);
    // NumPy's layout: magic, version 1.0, header padded so the data is 64-byte aligned.
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
    EXPECT_EQ((bytes.size() - values.size() * (float32 ? 4 : 8)) % 64, 0u);
    EXPECT_NE(bytes.find("{'descr': '<f"), std::string::npos);
    const NpyArray array = parse_npy(bytes, "j.npy");
    EXPECT_EQ(array.shape, (std::vector<std::size_t>{2, 3}));
    ASSERT_EQ(array.values.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i)
      EXPECT_NEAR(array.values[i], values[i], float32 ? 1e-7 * std::abs(values[i]) + 1e-7 : 0.0);
  }
  // A version 2.0 header (4-byte length) and a 1-d shape written "(3,)".
  std::string v2 = npy_bytes({3}, {1, 2, 3}, false);
  const std::string header = v2.substr(10, v2.size() - 10 - 24);
  std::string rebuilt = std::string("\x93NUMPY\x02\x00", 8);
  const auto length = static_cast<std::uint32_t>(header.size());
  rebuilt.append(reinterpret_cast<const char*>(&length), 4);
  rebuilt += header + v2.substr(v2.size() - 24);
  EXPECT_EQ(parse_npy(rebuilt, "j.npy").values, (std::vector<double>{1, 2, 3}));
}

// A version 1.0 file with the given header dictionary and data bytes.
std::string with_header(const std::string& dictionary, const std::string& data) {
  const std::string header = dictionary + "\n";
  std::string bytes = std::string("\x93NUMPY\x01\x00", 8);
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  return bytes + header + data;
}

TEST(Npy, RejectsWhatItCannotReadExactly) {
  const std::string good = npy_bytes({2, 21, 3}, std::vector<double>(126, 1.0), true);
  EXPECT_EQ(npy_error("PK\x03\x04 not numpy"), "j.npy: not a .npy file (bad magic)");
  EXPECT_EQ(npy_error(good.substr(0, good.size() - 1)),
            "j.npy: npy data has 503 bytes, shape needs 504");
  EXPECT_EQ(npy_error(good.substr(0, 30)), "j.npy: truncated .npy header");
  std::string big_endian = good;
  big_endian.replace(big_endian.find("'<f4'"), 5, "'>f4'");
  EXPECT_EQ(npy_error(big_endian),
            "j.npy: npy dtype '>f4' is not supported (expected '<f4' or '<f8')");
  std::string fortran = good;
  fortran.replace(fortran.find("False"), 5, "True ");
  EXPECT_EQ(npy_error(fortran), "j.npy: npy array in Fortran order is not supported");
  std::string integers = good;
  integers.replace(integers.find("'<f4'"), 5, "'<i4'");
  EXPECT_NE(npy_error(integers).find("'<i4' is not supported"), std::string::npos);
  std::string nan_value = good;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  nan_value.replace(nan_value.size() - 8, 4, reinterpret_cast<const char*>(&nan), 4);
  EXPECT_EQ(npy_error(nan_value), "j.npy: npy value 124 is not a finite number");
  EXPECT_EQ(
      npy_error(with_header(
          "{'descr': '<f8', 'fortran_order': False, 'shape': (4294967296, 4294967296, 2), }", "")),
      "j.npy: npy shape is too large");
  EXPECT_EQ(
      npy_error(with_header("{'descr': '<f8', 'fortran_order': False, 'shape': (2, x), }", "")),
      "j.npy: npy header: shape has a bad dimension");
  EXPECT_EQ(npy_error(with_header("{'descr': '<f8', 'fortran_order': False, 'shape': 2, }", "")),
            "j.npy: npy header: shape '2' is not a tuple");
  std::string no_shape = good;
  no_shape.replace(no_shape.find("'shape'"), 7, "'shapo'");
  EXPECT_EQ(npy_error(no_shape), "j.npy: npy header has no 'shape'");
}

}  // namespace
}  // namespace jl2p
