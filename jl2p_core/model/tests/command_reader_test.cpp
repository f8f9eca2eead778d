// The parser's targets of a stated meaning and the meaning its heads' outputs decode to: every
// value of every clause factor and every action, with their numbers, make the round trip.
#include "jl2p/model/command_reader.hpp"

#include <gtest/gtest.h>

#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/model/motion_plan.hpp"

namespace jl2p::model {
namespace {

// "go 3 then 2.5 s": a count at word 1 and a duration at word 3.
std::vector<text::ReadWord> words() {
  std::vector<text::ReadWord> read(5);
  for (const auto& [i, surface] :
       {std::pair<std::size_t, const char*>{0, "go"}, {2, "then"}, {4, "s"}})
    read[i].surface = read[i].key = surface;
  read[1] = {.surface = "3", .key = "<num:int>", .value = 3, .read_as = ""};
  read[3] = {.surface = "2.5", .key = "<num:frac>", .value = 2.5, .read_as = ""};
  return read;
}

// What a parser sure of `target` says: 0.9 on each trained class (none where a head is not
// trained), 0.9 on the pointed words or on none.
ParserOutput sure_output(const ParserTarget& target, std::size_t word_count) {
  ParserOutput output;
  for (std::size_t k = 0; k < output.size(); ++k) {
    SlotOutput& slot = output[k];
    for (std::size_t head = 0; head < kParserHeads; ++head) {
      const auto classes = static_cast<std::size_t>(kHeadClasses[head]);
      slot.probabilities[head].assign(classes, 0.1 / double(classes - 1));
      slot.probabilities[head][static_cast<std::size_t>(std::max(target[k].classes[head], 0))] =
          0.9;
    }
    for (std::size_t pointer = 0; pointer < 2; ++pointer) {
      const std::vector<int>& positions = target[k].positions[pointer];
      slot.word_probabilities[pointer].assign(word_count, 0.0);
      slot.none_probability[pointer] = positions.empty() ? 0.9 : 0.05;
      if (!positions.empty())
        slot.word_probabilities[pointer][static_cast<std::size_t>(positions.front())] = 0.9;
    }
  }
  return output;
}

// The meaning decoded from a sure parser's outputs for `stated`'s targets.
Meaning round_trip(const Meaning& stated) {
  const std::optional<ParserTarget> target = parser_target(stated, words());
  if (!target) {
    ADD_FAILURE() << describe(stated) << ": no target";
    return {};
  }
  const ParsedCommand parsed = decode_parse(sure_output(*target, words().size()), words());
  EXPECT_TRUE(parsed.problems.empty()) << describe(stated);
  EXPECT_NEAR(parsed.confidence, 0.9, 1e-12) << describe(stated);
  return parsed.meaning;
}

TEST(CommandReader, EveryValueOfEveryFactorMakesTheRoundTrip) {
  int values = 0;
  for (std::size_t factor = 0; factor < kClauseFactorCount; ++factor) {
    for (int value = 0; value < kFactorClasses[factor]; ++value) {
      Clause clause;
      clause.action = Action::kWipe;  // a new action, counted and timed
      set_factor_class(clause, static_cast<ClauseFactor>(factor), value);
      EXPECT_EQ(factor_class(clause, static_cast<ClauseFactor>(factor)), value);
      const Meaning stated{{clause}};
      EXPECT_EQ(round_trip(stated), stated) << describe(stated);
      ++values;
    }
  }
  EXPECT_EQ(values, kActionCount + kDirectionCount + 4 + 4 + 3 + 4 + kMannerCount);
}

TEST(CommandReader, EveryActionCompletedMakesTheRoundTripWithItsNumbersInEverySlot) {
  for (int a = 0; a < kActionCount; ++a) {
    Clause clause;
    clause.action = static_cast<Action>(a);
    clause = completed_clause(clause);
    if (plan_counts(clause.action)) clause.count = 3;
    if (takes_duration(clause.action)) clause.duration_s = 2.5;
    // The action in the last slot after two others: no slot is left unchecked.
    Clause before = completed_clause(Clause{.action = Action::kPoint});
    const Meaning stated{{before, completed_clause(Clause{.action = Action::kLook}), clause}};
    EXPECT_EQ(round_trip(stated), stated) << describe(stated);
    EXPECT_EQ(round_trip(Meaning{{clause}}), Meaning{{clause}}) << describe(Meaning{{clause}});
  }
  EXPECT_EQ(round_trip(Meaning{}), Meaning{});  // "no clause" in every slot
}

TEST(CommandReader, WhatTheHeadsCannotSayHasNoTarget) {
  Clause turn{.action = Action::kTurn, .angle_deg = 45};
  EXPECT_FALSE(parser_target(Meaning{{turn}}, words()).has_value());  // no class of 45 degrees
  Clause nod{.action = Action::kNod, .count = 7};
  EXPECT_FALSE(parser_target(Meaning{{nod}}, words()).has_value());  // no word says 7
  const Clause clap{.action = Action::kClap};
  EXPECT_FALSE(parser_target(Meaning{{clap, clap, clap, clap}}, words()).has_value());
}

}  // namespace
}  // namespace jl2p::model
