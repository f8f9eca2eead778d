// The plan decoder and the plan: gradients against finite differences, generation equal to
// decoding, and plans that put clauses where the tables and a stated duration say.
#include "jl2p/model/plan_decoder.hpp"

#include <gtest/gtest.h>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/testing/gradient_check.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

Matrix<double> conditions_for(Index steps, Index batch) {
  Matrix<double> c = nn::testing::random_matrix(kPlanConditions, steps * batch, 9, 0.5);
  return c;
}

TEST(PlanDecoder, GradientsMatchFiniteDifferences) {
  const PlanDecoder decoder({.hidden_size = 4, .feature_dim = 3});
  ParameterBuffer<double> params = decoder.initial_parameters<double>(2);
  const Index steps = 4, B = 2;
  Matrix<double> first = nn::testing::random_matrix(3, B, 3);
  const Matrix<double> conditions = conditions_for(steps, B);
  const Matrix<double> target = nn::testing::random_matrix(3, steps * B, 4);
  PlanDecoderCache<double> cache;
  const auto loss = [&] {
    const Matrix<double>& y = decoder.decode<double>(params, first, conditions, steps, cache);
    return 0.5 * (y - target).squaredNorm();
  };
  loss();
  ParameterBuffer<double> grads(decoder.layout());
  Matrix<double> d_first;
  decoder.backward<double>(params, cache, cache.outputs - target, grads, &d_first);
  nn::testing::expect_gradients_match(params, grads, first, d_first, loss);
}

TEST(PlanDecoder, GenerateMakesTheFramesOfDecode) {
  const PlanDecoder decoder({.hidden_size = 16, .feature_dim = 5});
  const ParameterBuffer<double> params = decoder.initial_parameters<double>(7);
  const Index steps = 9, B = 3;
  const Matrix<double> first = nn::testing::random_matrix(5, B, 1);
  const Matrix<double> conditions = conditions_for(steps, B);
  PlanDecoderCache<double> cache;
  const Matrix<double> decoded = decoder.decode<double>(params, first, conditions, steps, cache);
  PlanGenerationWorkspace<double> workspace;
  Matrix<double> generated;
  decoder.generate<double>(params, first, conditions, steps, workspace, generated);
  EXPECT_LT((generated - decoded).norm(), 1e-12 * decoded.norm());
  EXPECT_THROW(
      decoder.generate<double>(params, first, conditions.leftCols(5), steps, workspace, generated),
      InputError);
}

TEST(MotionPlan, ClausesFollowTheTablesAndAStatedDurationIsItsSpan) {
  // Tables from the commands corpus's own performances.
  SynthOptions options;
  options.meanings = MeaningSet::kCommands;
  options.variation = Variation::kCanonical;
  std::vector<Performance> performances;
  for (std::uint64_t i = 0; i < 600; ++i)
    performances.push_back(performance_of(synth_sample(5, i, 12.5, options)));
  const PlanTables tables = PlanTables::fit(performances, 12.5);
  EXPECT_NEAR(tables.idle_before_s, 0.48, 0.05);
  const MotionPlan plan = plan_motion(
      parse_description("walk dir=forward seconds=4; wave side=left count=3", "t"), tables, "t");
  ASSERT_EQ(plan.clauses.size(), 2u);
  const PlannedClause& walk = plan.clauses[0];
  EXPECT_EQ(walk.clause.speed, Speed::kNormal);  // completed as the corpus animates it
  EXPECT_GT(walk.clause.count, 4);               // about 7 steps fill 4 s at a normal pace
  EXPECT_LT(walk.clause.count, 10);
  // The span holds the 4 s of stepping and the start and settling around it.
  EXPECT_GT(walk.end_s - walk.start_s, 4.0);
  EXPECT_LT(walk.end_s - walk.start_s, 5.0);
  EXPECT_NEAR(plan.clauses[1].start_s - walk.end_s, tables.idle_between_s, 1e-12);
  EXPECT_EQ(plan.clauses[1].clause.count, 3);
  // The conditions: the walk's frames say walk, the wave's say wave, the idle between says
  // what comes next.
  const Matrix<float> u = plan_conditions(plan, 12.5, static_cast<Index>(plan.duration_s * 12.5));
  const Index in_walk = static_cast<Index>((walk.start_s + 1) * 12.5);
  EXPECT_EQ(u(static_cast<Index>(Action::kWalk), in_walk), 1.0f);
  EXPECT_EQ(u(74, in_walk), 1.0f);
  EXPECT_EQ(u(37 + static_cast<Index>(Action::kWave), in_walk), 1.0f);  // next: the wave
  const Index in_wave = static_cast<Index>((plan.clauses[1].start_s + 0.5) * 12.5);
  EXPECT_EQ(u(static_cast<Index>(Action::kWave), in_wave), 1.0f);
  EXPECT_EQ(u(89, in_wave), 1.0f);  // clause 2
  EXPECT_THROW(plan_motion(Meaning{}, tables, "t"), InputError);
}

}  // namespace
}  // namespace jl2p::model
