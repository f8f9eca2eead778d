// The command parser's network: gradients against finite differences (every tensor), and it
// learns to read a handful of commands, numbers included.
#include "jl2p/model/command_parser.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "jl2p/nn/optimizer.hpp"
#include "jl2p/testing/gradient_check.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Three sentences: "walk 3 steps", "wipe in circles for 2 s then look up", "xyz" (no clause);
// ids are made up.
std::vector<ParserInput> inputs() {
  return {{{2, 3, 4}, {kNaN, 3, kNaN}},
          {{5, 6, 7, 8, 9, 10}, {kNaN, kNaN, 2, kNaN, kNaN, kNaN}},
          {{1}, {kNaN}}};
}

// A slot's classes, head by head: action, direction, speed, side, rotation, angle, manner.
std::array<int, kParserHeads> classes(Action action, Direction direction = Direction::kNone,
                                      Side side = Side::kNone, Manner manner = Manner::kNone) {
  return {static_cast<int>(action), static_cast<int>(direction), 0, static_cast<int>(side), 0, 0,
          static_cast<int>(manner)};
}

std::vector<ParserTarget> targets() {
  std::vector<ParserTarget> t(3);
  t[0][0].classes = classes(Action::kWalk, Direction::kForward);
  t[0][0].positions[0] = {1};  // count: word 1
  t[1][0].classes = classes(Action::kWipe, Direction::kNone, Side::kRight, Manner::kCircles);
  t[1][0].positions[1] = {2};                                // duration: word 2
  t[1][1].classes = classes(Action::kLook, Direction::kUp);  // the last action, a new direction
  return t;
}

TEST(CommandParser, HeadsHaveAClassPerValueOfEachFactorAndTheActionsNoClause) {
  EXPECT_EQ(kHeadClasses, (std::array<Index, kParserHeads>{kActionCount + 1, kDirectionCount, 4, 4,
                                                           3, 4, kMannerCount}));
  EXPECT_EQ(kNoClause, kActionCount);
  Index offset = 0;
  for (std::size_t head = 0; head < kParserHeads; ++head) {
    EXPECT_EQ(kHeadOffsets[head], offset) << head;
    offset += kHeadClasses[head];
  }
  EXPECT_EQ(kHeadLogits, offset);
  EXPECT_EQ(SlotTarget{}.classes[0], kNoClause);
  for (std::size_t head = 1; head < kParserHeads; ++head) EXPECT_EQ(SlotTarget{}.classes[head], -1);
}

TEST(CommandParser, GradientsMatchFiniteDifferences) {
  const CommandParser parser(
      {.vocabulary_size = 11, .embedding_dim = 4, .hidden_size = 3, .slot_size = 5});
  ParameterBuffer<double> params = parser.initial_parameters<double>(3);
  // Larger weights than at initialisation: sharper attention and larger pointer scores, so
  // that every gradient stands well above the finite differences' rounding.
  params.flat() *= 4.0;
  ParserWorkspace<double> workspace;
  const auto in = inputs();
  const auto want = targets();
  ParameterBuffer<double> grads(parser.layout());
  const double loss = parser.loss<double>(params, in, want, workspace, &grads);
  EXPECT_GT(loss, 0);
  nn::testing::expect_parameter_gradients_match(
      params, grads, [&] { return parser.loss<double>(params, in, want, workspace, nullptr); });
}

TEST(CommandParser, LearnsToReadAFewCommandsAndTheirNumbers) {
  const CommandParser parser(
      {.vocabulary_size = 11, .embedding_dim = 8, .hidden_size = 12, .slot_size = 16});
  ParameterBuffer<float> params = parser.initial_parameters<float>(5);
  ParameterBuffer<float> grads(parser.layout());
  nn::Adam<float> adam(parser.layout(), {.learning_rate = 0.01, .lr_decay = 1});
  ParserWorkspace<float> workspace;
  const auto in = inputs();
  const auto want = targets();
  float loss = 0;
  // 800 steps: seven heads to learn in each of the five clauses.
  for (int step = 0; step < 800; ++step) {
    loss = parser.loss<float>(params, in, want, workspace, &grads);
    adam.step(params, grads);
  }
  EXPECT_LT(loss, 0.05f);
  const std::vector<ParserOutput> out = parser.predict<float>(params, in, workspace);
  const auto best = [](const std::vector<double>& p) {
    return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
  };
  EXPECT_EQ(best(out[0][0].probabilities[0]), 1);
  EXPECT_EQ(best(out[0][1].probabilities[0]), kNoClause);
  EXPECT_GT(out[0][0].word_probabilities[0][1], 0.9);
  EXPECT_EQ(out[0][0].word_probabilities[0][0], 0.0);  // not a number: never pointed at
  for (std::size_t head = 0; head < kParserHeads; ++head) {
    EXPECT_EQ(best(out[1][0].probabilities[head]), want[1][0].classes[head]) << head;
    EXPECT_EQ(best(out[1][1].probabilities[head]), want[1][1].classes[head]) << head;
  }
  EXPECT_GT(out[1][0].word_probabilities[1][2], 0.9);
  EXPECT_GT(out[1][0].none_probability[0], 0.9);
  EXPECT_EQ(best(out[2][0].probabilities[0]), kNoClause);
}

TEST(CommandParser, BadInputIsAClearError) {
  const CommandParser parser(
      {.vocabulary_size = 11, .embedding_dim = 4, .hidden_size = 3, .slot_size = 5});
  const ParameterBuffer<double> params = parser.initial_parameters<double>(3);
  ParserWorkspace<double> workspace;
  const std::vector<ParserInput> empty = {{{}, {}}};
  EXPECT_THROW(parser.predict<double>(params, empty, workspace), InputError);
  const std::vector<ParserInput> unknown_id = {{{42}, {kNaN}}};
  EXPECT_THROW(parser.predict<double>(params, unknown_id, workspace), InputError);
  const std::vector<ParserInput> no_values = {{{2, 3}, {kNaN}}};
  EXPECT_THROW(parser.predict<double>(params, no_values, workspace), InputError);
}

}  // namespace
}  // namespace jl2p::model
