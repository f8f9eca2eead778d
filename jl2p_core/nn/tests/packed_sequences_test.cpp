#include "jl2p/nn/packed_sequences.hpp"

#include <gtest/gtest.h>

#include <set>

#include "jl2p/util/error.hpp"

namespace jl2p::nn {
namespace {

TEST(PackedLayout, RanksLongestFirstAndPacksEachStepContiguously) {
  const std::vector<Index> lengths = {2, 4, 1, 4};
  const PackedLayout layout = PackedLayout::from_lengths(lengths);
  EXPECT_EQ(layout.batch_size(), 4);
  EXPECT_EQ(layout.max_length(), 4);
  EXPECT_EQ(layout.total_steps(), 11);
  // Ties keep batch order: samples 1, 3 (length 4), 0 (2), 2 (1).
  EXPECT_EQ(layout.sample_at(0), 1);
  EXPECT_EQ(layout.sample_at(1), 3);
  EXPECT_EQ(layout.sample_at(2), 0);
  EXPECT_EQ(layout.sample_at(3), 2);
  const std::vector<Index> sizes = {4, 3, 2, 2};
  const std::vector<Index> offsets = {0, 4, 7, 9};
  for (Index t = 0; t < 4; ++t) {
    EXPECT_EQ(layout.step_size(t), sizes[static_cast<std::size_t>(t)]);
    EXPECT_EQ(layout.step_offset(t), offsets[static_cast<std::size_t>(t)]);
  }
  // Every (sample, step) has its own column, and the running samples are a prefix.
  std::set<Index> columns;
  for (Index b = 0; b < 4; ++b) {
    for (Index t = 0; t < layout.length(b); ++t) {
      const Index c = layout.column(b, t);
      EXPECT_LT(c - layout.step_offset(t), layout.step_size(t));
      columns.insert(c);
    }
  }
  EXPECT_EQ(columns.size(), 11u);
}

TEST(PackedLayout, RejectsEmptySequences) {
  const std::vector<Index> lengths = {3, 0};
  try {
    PackedLayout::from_lengths(lengths);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jl2p::nn
