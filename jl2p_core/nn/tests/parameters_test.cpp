#include "jl2p/nn/parameters.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <stdexcept>

namespace jl2p::nn {
namespace {

TEST(ParameterLayout, TensorsStartOn64ByteBoundariesInDeclarationOrder) {
  ParameterLayout layout;
  const ParamId a = layout.add("a.weight", 3, 2);
  const ParamId b = layout.add("a.bias", 3, 1, /*trainable=*/false);
  const ParamId c = layout.add("b.weight", 16, 1);
  EXPECT_EQ(layout.entry(a).offset, 0);
  EXPECT_EQ(layout.entry(b).offset, 16);  // after a gap of 10 scalars
  EXPECT_EQ(layout.entry(c).offset, 32);
  EXPECT_EQ(layout.total_size(), 25);
  EXPECT_EQ(layout.buffer_size(), 48);
  auto shared = std::make_shared<const ParameterLayout>(layout);
  ParameterBuffer<float> floats(shared);
  ParameterBuffer<double> doubles(shared);
  for (const ParamId id : {a, b, c}) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(floats[id].data()) % 64, 0u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(doubles[id].data()) % 64, 0u);
  }
  EXPECT_EQ(layout.trainable_size(), 22);
  ASSERT_TRUE(layout.find("a.bias"));
  EXPECT_EQ(layout.find("a.bias")->index, b.index);
  EXPECT_FALSE(layout.find("a.missing"));
}

TEST(ParameterLayout, RejectsDuplicateNamesAndEmptyShapes) {
  ParameterLayout layout;
  layout.add("w", 2, 2);
  EXPECT_THROW(layout.add("w", 1, 1), std::logic_error);
  EXPECT_THROW(layout.add("v", 0, 3), std::logic_error);
}

TEST(ParameterBuffer, MapsAliasTheFlatBufferColumnMajor) {
  ParameterLayout layout;
  const ParamId w = layout.add("w", 2, 3);
  const ParamId b = layout.add("b", 2, 1);
  ParameterBuffer<float> buffer(std::make_shared<const ParameterLayout>(layout));
  EXPECT_EQ(buffer.size(), 18);  // w, a gap to the next 16 scalars, b
  EXPECT_EQ(buffer.flat().norm(), 0.0f);
  buffer[w](1, 2) = 5.0f;  // column 2, row 1 of a 2-row matrix: element 5
  buffer[b](0, 0) = 7.0f;
  EXPECT_EQ(buffer.data()[5], 5.0f);
  EXPECT_EQ(buffer.data()[16], 7.0f);
  const ParameterBuffer<double> copy = buffer.cast<double>();
  EXPECT_EQ(copy[w](1, 2), 5.0);
  buffer.set_zero();
  EXPECT_EQ(buffer.flat().norm(), 0.0f);
  EXPECT_EQ(copy[b](0, 0), 7.0);  // the cast is a deep copy
}

TEST(ParameterInitializer, IsDeterministicAndWithinBounds) {
  Matrix<double> a(50, 40), b(50, 40);
  ParameterInitializer first(42), second(42), other(43);
  first.uniform(MatrixMap<double>(a.data(), 50, 40), 0.25);
  second.uniform(MatrixMap<double>(b.data(), 50, 40), 0.25);
  EXPECT_EQ(a, b);
  EXPECT_LE(a.maxCoeff(), 0.25);
  EXPECT_GE(a.minCoeff(), -0.25);
  EXPECT_GT(a.maxCoeff(), 0.24);  // it does spread over the whole range
  other.uniform(MatrixMap<double>(b.data(), 50, 40), 0.25);
  EXPECT_NE(a, b);
  Matrix<double> n(100, 100);
  first.normal(MatrixMap<double>(n.data(), 100, 100), 2.0);
  const double mean = n.mean();
  const double stddev = std::sqrt((n.array() - mean).square().mean());
  EXPECT_NEAR(mean, 0.0, 0.06);
  EXPECT_NEAR(stddev, 2.0, 0.06);
}

}  // namespace
}  // namespace jl2p::nn
