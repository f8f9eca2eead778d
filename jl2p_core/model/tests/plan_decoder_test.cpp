// The plan decoder and the plan: gradients against finite differences, generation equal to
// decoding, and plans that put clauses where the tables and a stated duration say.
#include "jl2p/model/plan_decoder.hpp"

#include <gtest/gtest.h>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/testing/gradient_check.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/training/training_step.hpp"
#include "jl2p/util/binary_file.hpp"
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

// The head's three features count head_loss_weight times in the training loss, the other
// features once, and the gradient of the weighted loss is its finite differences.
TEST(PlanDecoder, TheHeadsLossWeightWeighsTheHeadsFeaturesOnly) {
  const PlanDecoder decoder({.hidden_size = 4, .feature_dim = kFeatureDim});
  ParameterBuffer<double> params = decoder.initial_parameters<double>(6);
  TrainingBatch<double> batch;
  batch.steps = 3;
  batch.sentences.resize(2);
  batch.poses = nn::testing::random_matrix(kFeatureDim, (batch.steps + 1) * 2, 7);
  batch.conditions = conditions_for(batch.steps, 2);
  for (const nn::LossKind kind : {nn::LossKind::kSmoothL1, nn::LossKind::kL2}) {
    SCOPED_TRACE(static_cast<int>(kind));
    const auto loss = [&](double weight) {
      ModelWorkspace<double> w;
      return plan_batch_loss<double>(decoder, params, batch, kind, weight, w, nullptr);
    };
    // Two more times the loss of the head's rows (BUN's x, y and z), and nothing else.
    PlanDecoderCache<double> cache;
    const Matrix<double>& outputs =
        decoder.decode<double>(params, batch.poses.leftCols(2), batch.conditions, 3, cache);
    const Index head = feature_column(kit::kBUN, 0);
    const double head_loss =
        nn::loss<double>(kind, outputs.middleRows(head, 3),
                         batch.poses.rightCols(3 * 2).middleRows(head, 3), nullptr);
    EXPECT_GT(head_loss, 1e-3);
    EXPECT_NEAR(loss(3) - loss(1), 2 * head_loss, 1e-9);
    ModelWorkspace<double> workspace;
    ParameterBuffer<double> grads(decoder.layout());
    plan_batch_loss<double>(decoder, params, batch, kind, 3.0, workspace, &grads);
    nn::testing::expect_parameter_gradients_match(params, grads, [&] { return loss(3); });
  }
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
  EXPECT_EQ(u(kInClauseRow, in_walk), 1.0f);
  EXPECT_EQ(u(kClauseFeatures + static_cast<Index>(Action::kWave), in_walk), 1.0f);  // next
  const Index in_wave = static_cast<Index>((plan.clauses[1].start_s + 0.5) * 12.5);
  EXPECT_EQ(u(static_cast<Index>(Action::kWave), in_wave), 1.0f);
  EXPECT_EQ(u(kClauseIndexRow + 1, in_wave), 1.0f);  // clause 2
  EXPECT_THROW(plan_motion(Meaning{}, tables, "t"), InputError);
}

// The rows of a clause's one-hots, counted here from the enums: action, direction, speed, side,
// rotation, angle, manner.
constexpr std::array<Index, 7> kFactorRows = {kActionCount, kDirectionCount, 4, 4, 3, 4,
                                              kMannerCount};

// What clause_features should say of `clause`, counted independently of it.
Eigen::VectorXf expected_features(const Clause& clause) {
  const std::array<int, 7> classes = {static_cast<int>(clause.action),
                                      static_cast<int>(clause.direction),
                                      static_cast<int>(clause.speed),
                                      static_cast<int>(clause.side),
                                      static_cast<int>(clause.rotation),
                                      clause.angle_deg == 90    ? 1
                                      : clause.angle_deg == 180 ? 2
                                      : clause.angle_deg == 360 ? 3
                                                                : 0,
                                      static_cast<int>(clause.manner)};
  Eigen::VectorXf features = Eigen::VectorXf::Zero(kClauseFeatures);
  Index at = 0;
  for (std::size_t f = 0; f < classes.size(); ++f) {
    features(at + classes[f]) = 1;
    at += kFactorRows[f];
  }
  features(at) = static_cast<float>(clause.count / 10.0);
  features(at + 1) = clause.count > 0 ? 1.0f : 0.0f;
  return features;
}

TEST(MotionPlan, TheConditionRowsAreCountedFromTheEnums) {
  Index one_hots = 0;
  for (const Index rows : kFactorRows) one_hots += rows;
  EXPECT_EQ(kClauseFeatures, one_hots + 2);
  EXPECT_EQ(kClauseFeatures, 62);  // 28 actions, 9 directions, 8 manners
  EXPECT_EQ(kInClauseRow, 2 * kClauseFeatures);
  EXPECT_EQ(kPlanConditions, kInClauseRow + 2 + 4 + 4 + 4 + 3 + 1 + 1);
}

// Every action (completed, with a count or a duration where it takes one) and every value of
// the factors the new actions brought, as the clause a frame is in and as the next one: each
// one-hot in its rows and nothing else (the 37-row layout wrote a 28-action one-hot past its
// rows into the next clause's).
TEST(MotionPlan, EveryClauseIsOneHotPerFactorInItsOwnRows) {
  std::vector<Clause> clauses;
  for (int a = 0; a < kActionCount; ++a) {
    Clause c = completed_clause(Clause{.action = static_cast<Action>(a)});
    c.count = plan_counts(c.action) ? 3 : 0;
    c.duration_s = takes_duration(c.action) ? 2 : 0;
    clauses.push_back(c);
  }
  for (int d = 0; d < kDirectionCount; ++d)
    clauses.push_back({.action = Action::kPoint, .direction = static_cast<Direction>(d)});
  for (int m = 0; m < kMannerCount; ++m)
    clauses.push_back({.action = Action::kWipe, .manner = static_cast<Manner>(m)});
  for (std::size_t i = 0; i < clauses.size(); ++i) {
    const Clause& next = clauses[(i + 1) % clauses.size()];
    MotionPlan plan{{{clauses[i], clauses[i], 0.5, 2.5}, {next, next, 3.0, 5.0}}, 5.5};
    const Matrix<float> u = plan_conditions(plan, 10, 55);
    ASSERT_EQ(u.rows(), kPlanConditions);
    // No pair here is a kneel before a stand up (conditioned apart: the test below).
    ASSERT_FALSE(clauses[i].action == Action::kKneel && next.action == Action::kStandUp);
    const auto in_first = u.col(10), in_idle = u.col(27), in_second = u.col(40);
    EXPECT_EQ(in_first.head(kClauseFeatures), expected_features(clauses[i])) << i;
    EXPECT_EQ(in_first.segment(kClauseFeatures, kClauseFeatures), expected_features(next)) << i;
    EXPECT_TRUE(in_idle.head(kClauseFeatures).isZero()) << i;
    EXPECT_EQ(in_idle.segment(kClauseFeatures, kClauseFeatures), expected_features(next)) << i;
    EXPECT_EQ(in_second.head(kClauseFeatures), expected_features(next)) << i;
    EXPECT_TRUE(in_second.segment(kClauseFeatures, kClauseFeatures).isZero()) << i;
    EXPECT_EQ(in_first(kInClauseRow), 1.0f);
    EXPECT_EQ(in_idle(kInClauseRow + 1), 1.0f);
    EXPECT_EQ(in_second(kClauseIndexRow + 1), 1.0f);
    EXPECT_FLOAT_EQ(in_first(kCountPhaseRow + 1),
                    static_cast<float>(std::cos(2 * std::numbers::pi * 0.25 * clauses[i].count)));
  }
}

// A kneel that stays down for the stand up after it is told apart from one that rises again:
// the decoder sees it, and the stand up, as from the knees; a lone kneel, a stand up after a
// sit and a stand up said to rise from the floor keep their own manners.
TEST(MotionPlan, AKneelThatStaysDownIsConditionedAsFromTheKnees) {
  const auto manners_seen = [](const std::vector<Clause>& clauses) {
    MotionPlan plan;
    double t = 0;
    for (const Clause& c : clauses) {
      plan.clauses.push_back({c, c, t, t + 2});
      t += 2;
    }
    plan.duration_s = t;
    const Matrix<float> u = plan_conditions(plan, 10, static_cast<Index>(t * 10));
    std::vector<Manner> manners;
    for (std::size_t c = 0; c < clauses.size(); ++c) {
      Clause seen = clauses[c];
      for (int m = 0; m < kMannerCount; ++m) {
        seen.manner = static_cast<Manner>(m);
        if (u.col(static_cast<Index>(c * 20 + 10)).head(kClauseFeatures) == expected_features(seen))
          manners.push_back(seen.manner);
      }
    }
    return manners;
  };
  const Clause kneel{.action = Action::kKneel}, stand_up{.action = Action::kStandUp},
      sit{.action = Action::kSit}, walk = completed_clause({.action = Action::kWalk});
  EXPECT_EQ(manners_seen({kneel, stand_up}), (std::vector{Manner::kKnees, Manner::kKnees}));
  EXPECT_EQ(manners_seen({walk, kneel, stand_up}),
            (std::vector{Manner::kNone, Manner::kKnees, Manner::kKnees}));
  EXPECT_EQ(manners_seen({kneel, walk}), (std::vector{Manner::kNone, Manner::kNone}));
  EXPECT_EQ(manners_seen({sit, stand_up}), (std::vector{Manner::kNone, Manner::kNone}));
  const Clause from_floor{.action = Action::kStandUp, .manner = Manner::kFloor};
  EXPECT_EQ(manners_seen({from_floor, walk}), (std::vector{Manner::kFloor, Manner::kNone}));
  // Kneeling, the knees are on the floor: "kneel, then get up off the floor" rises from them.
  EXPECT_EQ(manners_seen({kneel, from_floor}), (std::vector{Manner::kKnees, Manner::kKnees}));
}

// A performance of one clause spanning `span_s` from frame 5, at 10 fps.
Performance performance(const Clause& clause, double span_s) {
  return {Meaning{{clause}}, {{5, 5 + static_cast<int>(std::lround(span_s * 10))}}};
}

// Tables fitted on hand-made performances of the new counted and timed actions: counts, spans
// and durations per action and manner, and the tables' file round trip.
TEST(PlanTables, TheNewActionsAreCountedAndTimedPerManner) {
  std::vector<Performance> performances;
  for (int repeat = 0; repeat < 2; ++repeat) {
    for (int count = 3; count <= 6; ++count) {
      // A stroke back and forth takes 0.9 s, a circle 1.2 s; the hand is out 0.5 s less.
      for (const auto& [manner, stroke_s] :
           {std::pair{Manner::kBackAndForth, 0.9}, std::pair{Manner::kCircles, 1.2}}) {
        const Clause wipe{.action = Action::kWipe,
                          .count = count,
                          .side = Side::kRight,
                          .duration_s = count * stroke_s,
                          .manner = manner};
        performances.push_back(performance(wipe, 1.0 + count * stroke_s));
      }
      performances.push_back(performance({.action = Action::kNod, .count = count}, 0.5 * count));
      const Clause sit{.action = Action::kSit, .duration_s = 1.0 + count};
      performances.push_back(performance(sit, 3.0 + count));
    }
  }
  const PlanTables tables = PlanTables::fit(performances, 10);
  Clause wipe = completed_clause({.action = Action::kWipe});
  EXPECT_EQ(wipe.manner, Manner::kBackAndForth);
  EXPECT_EQ(tables.default_count(wipe), 5);  // the upper median of 3, 4, 5, 6
  EXPECT_NEAR(tables.span_for_count(wipe, 4), 1.0 + 4 * 0.9, 0.05);
  EXPECT_EQ(tables.count_for_duration(wipe, 4.5), 5);
  wipe.manner = Manner::kCircles;
  EXPECT_NEAR(tables.span_for_count(wipe, 4), 1.0 + 4 * 1.2, 0.05);
  EXPECT_EQ(tables.count_for_duration(wipe, 4.8), 4);
  const Clause nod{.action = Action::kNod};
  EXPECT_EQ(tables.default_count(nod), 5);
  EXPECT_NEAR(tables.span_for_count(nod, 2), 1.0, 0.05);
  const Clause sit{.action = Action::kSit};
  EXPECT_EQ(tables.default_count(sit), 0);  // no count
  EXPECT_NEAR(tables.span_for_duration(sit, 2.5), 4.5, 0.05);
  const MotionPlan plan = plan_motion(
      parse_description("wipe pattern=circles count=4; sit seconds=2", "t"), tables, "t");
  EXPECT_NEAR(plan.clauses[0].end_s - plan.clauses[0].start_s, 1.0 + 4 * 1.2, 0.05);
  EXPECT_NEAR(plan.clauses[1].end_s - plan.clauses[1].start_s, 4.0, 0.05);

  testing::TempDir dir;
  BinaryWriter writer;
  tables.write(writer);
  writer.write_file(dir / "tables.bin", "JL2PTEST", 1, Overwrite::kRefuse);
  BinaryReader reader = BinaryReader::open(dir / "tables.bin", "JL2PTEST", 1);
  const PlanTables back = PlanTables::read(reader);
  reader.expect_end();
  EXPECT_EQ(back.span_for_count(wipe, 4), tables.span_for_count(wipe, 4));
  EXPECT_EQ(back.count_for_duration(wipe, 4.8), 4);
  EXPECT_EQ(back.span_for_duration(sit, 2.5), tables.span_for_duration(sit, 2.5));
}

}  // namespace
}  // namespace jl2p::model
