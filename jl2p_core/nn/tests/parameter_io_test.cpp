#include "jl2p/nn/parameter_io.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "jl2p/testing/temp_dir.hpp"

namespace jl2p::nn {
namespace {

constexpr std::uint32_t kVersion = 1;

std::shared_ptr<const ParameterLayout> layout_with(Index bias_rows, const char* bias_name = "b") {
  ParameterLayout layout;
  layout.add("w", 3, 2);
  layout.add(bias_name, bias_rows, 1);
  return std::make_shared<const ParameterLayout>(layout);
}

std::string error_reading(const std::filesystem::path& path,
                          const std::shared_ptr<const ParameterLayout>& layout) {
  ParameterBuffer<float> params(layout);
  try {
    BinaryReader reader = BinaryReader::open(path, "JL2PTEST", kVersion);
    read_parameters(reader, params);
    reader.expect_end();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void write(const std::filesystem::path& path, const ParameterBuffer<float>& params) {
  BinaryWriter writer;
  write_parameters(writer, params);
  writer.write_file(path, "JL2PTEST", kVersion, Overwrite::kReplace);
}

TEST(ParameterIo, RoundTripsEveryTensorExactly) {
  testing::TempDir dir;
  ParameterBuffer<float> params(layout_with(3));
  ParameterInitializer init(3);
  init.uniform(params[ParamId{0}], 1.0);
  init.uniform(params[ParamId{1}], 1.0);
  write(dir / "w.bin", params);
  ParameterBuffer<float> loaded(params.shared_layout());
  BinaryReader reader = BinaryReader::open(dir / "w.bin", "JL2PTEST", kVersion);
  read_parameters(reader, loaded);
  reader.expect_end();
  EXPECT_EQ(loaded.flat(), params.flat());
}

TEST(ParameterIo, ShapeNameAndValueMismatchesNameTheTensor) {
  testing::TempDir dir;
  ParameterBuffer<float> params(layout_with(3));
  write(dir / "w.bin", params);
  EXPECT_NE(error_reading(dir / "w.bin", layout_with(4)).find("tensor 'b' is 3 x 1"),
            std::string::npos);
  EXPECT_NE(error_reading(dir / "w.bin", layout_with(3, "bias")).find("expects 'bias'"),
            std::string::npos);
  params[ParamId{1}](2, 0) = std::numeric_limits<float>::quiet_NaN();
  write(dir / "nan.bin", params);
  const std::string nan_error = error_reading(dir / "nan.bin", layout_with(3));
  EXPECT_NE(nan_error.find("non-finite value at index 2"), std::string::npos) << nan_error;
  EXPECT_NE(nan_error.find("nan.bin"), std::string::npos) << nan_error;
}

// A finite but absurd weight (a flipped exponent bit: 3e38) is refused when a bound is given,
// naming the tensor and the file, instead of turning every feature into infinity later.
TEST(ParameterIo, AnAbsurdlyLargeValueFailsABoundedRead) {
  testing::TempDir dir;
  ParameterBuffer<float> params(layout_with(3));
  params[ParamId{0}](0, 0) = 3e38f;
  write(dir / "big.bin", params);
  ParameterBuffer<float> loaded(params.shared_layout());
  BinaryReader unbounded = BinaryReader::open(dir / "big.bin", "JL2PTEST", kVersion);
  EXPECT_NO_THROW(read_parameters(unbounded, loaded));  // optimiser moments may be large
  BinaryReader bounded = BinaryReader::open(dir / "big.bin", "JL2PTEST", kVersion);
  try {
    read_parameters(bounded, loaded, 1e4);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.bin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("holds 3e+38 at index 0, beyond any trained weight"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace jl2p::nn
