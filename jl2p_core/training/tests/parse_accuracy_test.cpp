// The parse accuracy (add_to_accuracy): whole meanings, clause counts and each field of
// kParseFieldNames, the manner among them, counted on hand-made meanings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <string_view>

#include "jl2p/model/clause_factors.hpp"
#include "jl2p/training/parser_training.hpp"

namespace jl2p::model {
namespace {

std::size_t field_index(std::string_view name) {
  const auto* found = std::find(kParseFieldNames.begin(), kParseFieldNames.end(), name);
  EXPECT_NE(found, kParseFieldNames.end()) << name;
  return static_cast<std::size_t>(found - kParseFieldNames.begin());
}

// "wipe the table with the right hand in circles 4 times, then throw underarm".
Meaning wipe_then_throw() {
  return {
      {Clause{
           .action = Action::kWipe, .count = 4, .side = Side::kRight, .manner = Manner::kCircles},
       Clause{.action = Action::kThrow, .manner = Manner::kUnderarm}}};
}

TEST(ParseAccuracy, TheFieldsAreTheClauseFactorsThenCountAndDuration) {
  EXPECT_EQ(kParseFieldNames.size(), kClauseFactorCount + 2);
  for (std::size_t f = 0; f < kClauseFactorCount; ++f) {
    std::string_view plural = kFactorNames[f];
    plural.remove_suffix(1);  // "manners" -> "manner"
    EXPECT_EQ(kParseFieldNames[f], plural);
  }
  EXPECT_EQ(field_index("count"), kClauseFactorCount);
  EXPECT_EQ(field_index("duration"), kClauseFactorCount + 1);
}

TEST(ParseAccuracy, AWrongMannerCountsAgainstTheMannerFieldAlone) {
  ParseAccuracy accuracy;
  const Meaning stated = wipe_then_throw();
  add_to_accuracy(accuracy, stated, stated);
  Meaning read = stated;
  read.clauses[0].manner = Manner::kBackAndForth;
  add_to_accuracy(accuracy, read, stated);
  EXPECT_EQ(accuracy.sentences, 2u);
  EXPECT_EQ(accuracy.exact, 1u);
  EXPECT_EQ(accuracy.clause_count, 2u);
  ASSERT_EQ(accuracy.clauses, 4u);
  const std::size_t manner = field_index("manner");
  for (std::size_t f = 0; f < kParseFieldNames.size(); ++f)
    EXPECT_EQ(accuracy.fields[f], f == manner ? 3u : 4u) << kParseFieldNames[f];
}

TEST(ParseAccuracy, AWrongClauseCountComparesNoField) {
  ParseAccuracy accuracy;
  Meaning read = wipe_then_throw();
  read.clauses.pop_back();
  add_to_accuracy(accuracy, read, wipe_then_throw());
  EXPECT_EQ(accuracy.sentences, 1u);
  EXPECT_EQ(accuracy.exact, 0u);
  EXPECT_EQ(accuracy.clause_count, 0u);
  EXPECT_EQ(accuracy.clauses, 0u);
  for (const std::size_t right : accuracy.fields) EXPECT_EQ(right, 0u);
}

}  // namespace
}  // namespace jl2p::model
