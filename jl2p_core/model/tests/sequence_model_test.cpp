#include "jl2p/model/sequence_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "jl2p/nn/optimizer.hpp"
#include "jl2p/testing/gradient_check.hpp"
#include "jl2p/testing/tiny_config.hpp"
#include "jl2p/training/training_step.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

using nn::testing::random_matrix;
using testing::tiny_config;

// Sentences of different lengths (so the attention has 1 to 5 words) and random motions of
// steps + 1 frames with different durations.
TrainingBatch<double> tiny_batch(Index steps) {
  TrainingBatch<double> batch;
  batch.sentences = {{1, 2, 3}, {4}, {5, 6, 1, 1, 2}};
  batch.steps = steps;
  batch.poses = random_matrix(5, (steps + 1) * 3, 77);
  batch.durations_s = {0.4, 0.9, 2.5};
  batch.fps = 10;
  return batch;
}

TEST(SequenceModel, NamesItsTensorsLikeTorchAndCountsWeights) {
  const SequenceModel model(tiny_config());
  for (const char* name : {"pe.embedding.weight", "pe.lstm.weight_ih_l1", "pe.duration.weight",
                           "qd.cell.weight_ih", "qd.query.weight", "qd.out.weight"}) {
    EXPECT_TRUE(model.layout()->find(name)) << name;
  }
  const Index H = 4, F = 5, E = 3;
  const Index lstm = 4 * H * (E + H) + 4 * H * (2 * H) + 4 * 4 * H;
  const Index cell = 3 * H * (F + H + kTimeFeatures + H) + 2 * 3 * H;
  const Index expected = 7 * E + lstm + (H + 1) + cell + (H * H + H) + (F * 2 * H + F);
  EXPECT_EQ(model.trainable_parameter_count(), expected);
}

TEST(SequenceModel, GradientsMatchFiniteDifferencesWithBothLosses) {
  const SequenceModel model(tiny_config());
  ParameterBuffer<double> params = model.initial_parameters<double>(3);
  const TrainingBatch<double> batch = tiny_batch(4);
  for (nn::LossKind loss : {nn::LossKind::kSmoothL1, nn::LossKind::kL2}) {
    SCOPED_TRACE(static_cast<int>(loss));
    ModelWorkspace<double> workspace;
    ParameterBuffer<double> grads(model.layout());
    sequence_batch_loss(model, params, batch, loss, 3.0, workspace, &grads);
    const auto loss_fn = [&] {
      ModelWorkspace<double> w;
      return sequence_batch_loss<double>(model, params, batch, loss, 3.0, w, nullptr);
    };
    nn::testing::expect_parameter_gradients_match(params, grads, loss_fn);
  }
}

TEST(SequenceModel, GradientReachesTheFirstFrame) {
  const SequenceModel model(tiny_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(5);
  const std::vector<Sentence> sentences = {{1, 2}, {3, 4, 5}};
  const std::vector<double> durations = {1.0, 0.5};
  Matrix<double> first = random_matrix(5, 2, 2);
  const Matrix<double> weights = random_matrix(5, 3 * 2, 3);
  const auto loss = [&] {
    SequenceModelCache<double> cache;
    model.encode(params, sentences, cache);
    return model.decode<double>(params, first, durations, 10.0, 3, cache)
        .cwiseProduct(weights)
        .sum();
  };
  SequenceModelCache<double> cache;
  model.encode(params, sentences, cache);
  model.decode<double>(params, first, durations, 10.0, 3, cache);
  ParameterBuffer<double> grads(model.layout());
  Matrix<double> d_first;
  model.backward<double>(params, cache, {weights, {}}, grads, &d_first);
  EXPECT_LT(nn::testing::relative_error(d_first, nn::testing::numerical_gradient(first, loss)),
            nn::testing::kMaxRelativeError);
}

TEST(SequenceModel, DecodingIsCausalAndEachSampleIsIndependentOfTheOthers) {
  const SequenceModel model(tiny_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(8);
  const Matrix<double> first = random_matrix(5, 2, 4);
  const std::vector<Sentence> both = {{1, 2, 3}, {6}};
  const std::vector<double> durations = {1.2, 0.7};
  SequenceModelCache<double> cache;
  model.encode(params, both, cache);
  const Matrix<double> long_run = model.decode<double>(params, first, durations, 10, 6, cache);
  model.encode(params, both, cache);
  const Matrix<double> short_run = model.decode<double>(params, first, durations, 10, 3, cache);
  EXPECT_LT((long_run.leftCols(3 * 2) - short_run).norm(), 1e-12);
  // The second sentence alone decodes as it did in the batch.
  const std::vector<Sentence> alone = {{6}};
  const std::vector<double> alone_duration = {0.7};
  model.encode(params, alone, cache);
  const Matrix<double> single =
      model.decode<double>(params, first.col(1), alone_duration, 10, 6, cache);
  for (Index t = 0; t < 6; ++t) EXPECT_LT((single.col(t) - long_run.col(t * 2 + 1)).norm(), 1e-12);
}

// The inference path folds the words into the weights; it must make decode()'s frames.
TEST(SequenceModel, GenerateMakesTheFramesOfDecode) {
  const SequenceModel model(tiny_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(12);
  const Matrix<double> first = random_matrix(5, 3, 6);
  const std::vector<Sentence> sentences = {{1, 2, 3}, {6}, {4, 4, 5, 1, 2}};
  const std::vector<double> durations = {1.2, 0.7, 3.0};
  SequenceModelCache<double> cache;
  model.encode(params, sentences, cache);
  const Matrix<double> decoded = model.decode<double>(params, first, durations, 10, 9, cache);
  SequenceGenerationWorkspace<double> workspace;
  Matrix<double> generated;
  model.generate<double>(params, cache, first, durations, 10, 9, workspace, generated);
  ASSERT_EQ(generated.rows(), decoded.rows());
  ASSERT_EQ(generated.cols(), decoded.cols());
  EXPECT_LT((generated - decoded).norm(), 1e-12 * decoded.norm());
  const std::vector<double> bad = {1.0, 0.0, 1.0};
  EXPECT_THROW(model.generate<double>(params, cache, first, bad, 10, 9, workspace, generated),
               InputError);
}

TEST(SequenceModel, TheDurationChangesTheMotion) {
  const SequenceModel model(tiny_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(8);
  const Matrix<double> first = random_matrix(5, 1, 4);
  const std::vector<Sentence> sentence = {{1, 2, 3}};
  SequenceModelCache<double> cache;
  model.encode(params, sentence, cache);
  const std::vector<double> short_plan = {1.0}, long_plan = {3.0};
  const Matrix<double> a = model.decode<double>(params, first, short_plan, 10, 5, cache);
  const Matrix<double> b = model.decode<double>(params, first, long_plan, 10, 5, cache);
  EXPECT_GT((a - b).norm(), 1e-6);
}

TEST(SequenceModel, TimeFeaturesFollowProgressDurationAndTheEnd) {
  Vector<double> tau(kTimeFeatures);
  time_features<double>(5, 10.0, 2.0, tau);  // 0.5 s of 2 s
  EXPECT_DOUBLE_EQ(tau(0), 0.25);
  EXPECT_NEAR(tau(1), std::log(2.0 / kDurationReference), 1e-12);
  EXPECT_EQ(tau(2), 0.0);
  EXPECT_NEAR(tau(3), std::sin(std::numbers::pi * 0.25), 1e-12);
  // Past the end the progress harmonics hold still and the end flag is set.
  Vector<double> late(kTimeFeatures), later(kTimeFeatures);
  time_features<double>(25, 10.0, 2.0, late);
  time_features<double>(30, 10.0, 2.0, later);
  EXPECT_EQ(late(2), 1.0);
  EXPECT_LT((late.segment(3, 8) - later.segment(3, 8)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(later(0), 1.5);
}

TEST(SequenceModel, BadShapesAndDurationsAreClearErrors) {
  const SequenceModel model(tiny_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(8);
  const std::vector<Sentence> sentence = {{1}};
  SequenceModelCache<double> cache;
  model.encode(params, sentence, cache);
  const Matrix<double> first = random_matrix(5, 1, 4);
  const std::vector<double> bad = {0.0}, good = {1.0};
  EXPECT_THROW(model.decode<double>(params, first, bad, 10, 3, cache), InputError);
  EXPECT_THROW(model.decode<double>(params, random_matrix(4, 1, 1), good, 10, 3, cache),
               InputError);
  EXPECT_THROW(model.decode<double>(params, first, good, 10, 0, cache), InputError);
  TrainingBatch<double> batch = tiny_batch(3);
  batch.durations_s.pop_back();
  ModelWorkspace<double> workspace;
  EXPECT_THROW(
      sequence_batch_loss<double>(model, params, batch, nn::LossKind::kL2, 1.0, workspace, nullptr),
      InputError);
}

TEST(SequenceModel, ParallelGradientsMatchOneThread) {
  const SequenceModel model(tiny_config());
  const ParameterBuffer<float> params = model.initial_parameters<float>(9);
  TrainingBatch<float> batch;
  const TrainingBatch<double> tiny = tiny_batch(4);
  batch.sentences = tiny.sentences;
  batch.steps = tiny.steps;
  batch.poses = tiny.poses.cast<float>();
  batch.durations_s = tiny.durations_s;
  batch.fps = tiny.fps;
  ParallelGradients<float> one(model, 2.0, 1), two(model, 2.0, 2);
  ParameterBuffer<float> g1(model.layout()), g2(model.layout());
  const float l1 = one.compute(params, batch, EncoderPath::kSentence, nn::LossKind::kSmoothL1, g1);
  const float l2 = two.compute(params, batch, EncoderPath::kSentence, nn::LossKind::kSmoothL1, g2);
  EXPECT_NEAR(l1, l2, 1e-4 * std::abs(l1));
  EXPECT_LT((g1.flat() - g2.flat()).norm(), 1e-4 * g1.flat().norm());
}

// A few hundred Adam steps on one batch drive the loss far down: pose and duration are learnt.
TEST(SequenceModel, OverfitsAFixedBatch) {
  const SequenceModel model(tiny_config());
  ParameterBuffer<double> params = model.initial_parameters<double>(4);
  const TrainingBatch<double> batch = tiny_batch(3);
  nn::AdamConfig config;
  config.learning_rate = 0.02;
  nn::Adam<double> adam(model.layout(), config);
  ModelWorkspace<double> workspace;
  ParameterBuffer<double> grads(model.layout());
  const double first =
      sequence_batch_loss<double>(model, params, batch, nn::LossKind::kL2, 1.0, workspace, nullptr);
  for (int step = 0; step < 400; ++step) {
    sequence_batch_loss(model, params, batch, nn::LossKind::kL2, 1.0, workspace, &grads);
    adam.step(params, grads, "");
  }
  const double last =
      sequence_batch_loss<double>(model, params, batch, nn::LossKind::kL2, 1.0, workspace, nullptr);
  EXPECT_LT(last, 0.05 * first) << first << " -> " << last;
  for (Index b = 0; b < 3; ++b) {
    EXPECT_NEAR(workspace.sequence.duration(0, b),
                std::log(batch.durations_s[static_cast<std::size_t>(b)] / kDurationReference),
                0.05);
  }
}

}  // namespace
}  // namespace jl2p::model
