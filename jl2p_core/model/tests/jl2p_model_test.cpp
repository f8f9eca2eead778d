#include "jl2p/model/jl2p_model.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "jl2p/model/generate.hpp"
#include "jl2p/nn/optimizer.hpp"
#include "jl2p/testing/gradient_check.hpp"
#include "jl2p/testing/tiny_config.hpp"
#include "jl2p/training/training_step.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

using nn::testing::random_matrix;
using testing::tiny_config;

// Sentences of different lengths (a repeated word included) and random pose windows.
TrainingBatch<double> tiny_batch(Index steps) {
  TrainingBatch<double> batch;
  batch.sentences = {{1, 2, 3}, {4}, {5, 6, 1, 1, 2}, {0, 3}};
  batch.steps = steps;
  batch.poses = random_matrix(5, steps * 4, 77);
  return batch;
}

TEST(Jl2pModel, AuthorsSizeHasAbout20Point6MillionTrainableWeights) {
  Jl2pConfig config;
  config.vocabulary_size = 1000;
  config.train_embedding = false;  // word2vec vectors, frozen
  const Jl2pModel model(config);
  // LSTM 300->1024 and 1024->1024, GRU 68->1024, GRU cell 68->1024, Linear 1024->68.
  const Index lstm = 4 * 1024 * (300 + 1024) + 4 * 1024 * 2048 + 4 * 4 * 1024;
  const Index gru = 2 * (3 * 1024 * (68 + 1024) + 2 * 3 * 1024);
  const Index out = 68 * 1024 + 68;
  EXPECT_EQ(model.trainable_parameter_count(), lstm + gru + out);
  EXPECT_NEAR(static_cast<double>(model.trainable_parameter_count()), 20.6e6, 0.1e6);
  EXPECT_EQ(model.layout()->total_size(), lstm + gru + out + 300 * 1000);
  for (const char* name :
       {"pe.embedding.weight", "pe.lstm.weight_ih_l0", "pe.lstm.bias_hh_l1", "qe.gru.weight_hh_l0",
        "qd.cell.weight_ih", "qd.out.weight", "qd.out.bias"}) {
    EXPECT_TRUE(model.layout()->find(name)) << name;
  }
}

TEST(Jl2pModel, RejectsNonPositiveSizes) {
  Jl2pConfig config = tiny_config();
  config.hidden_size = 0;
  try {
    Jl2pModel model(config);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hidden_size"), std::string::npos) << e.what();
  }
}

// The whole model, both paths of Algorithm 1 and both losses, variable sentence lengths.
TEST(Jl2pModel, GradientsMatchFiniteDifferencesOnBothPathsAndLosses) {
  for (bool train_embedding : {true, false}) {
    Jl2pConfig config = tiny_config();
    config.train_embedding = train_embedding;
    const Jl2pModel model(config);
    ParameterBuffer<double> params = model.initial_parameters<double>(3);
    const TrainingBatch<double> batch = tiny_batch(3);
    for (EncoderPath path : {EncoderPath::kSentence, EncoderPath::kPose}) {
      for (nn::LossKind loss : {nn::LossKind::kSmoothL1, nn::LossKind::kL2}) {
        SCOPED_TRACE(::testing::Message()
                     << "path " << static_cast<int>(path) << " loss " << static_cast<int>(loss)
                     << " train_embedding " << train_embedding);
        ModelWorkspace<double> workspace;
        ParameterBuffer<double> grads(model.layout());
        batch_loss(model, params, batch, path, loss, workspace, &grads);
        // Tensors of the encoder not on this path get exactly zero: check them apart.
        ParameterBuffer<double> on_path_params = params;
        const auto loss_fn = [&] {
          ModelWorkspace<double> w;
          return batch_loss<double>(model, on_path_params, batch, path, loss, w, nullptr);
        };
        for (const nn::ParameterEntry& e : model.layout()->entries()) {
          const nn::ParamId id = *model.layout()->find(e.name);
          const bool unused = (path == EncoderPath::kSentence && e.name.starts_with("qe.")) ||
                              (path == EncoderPath::kPose && e.name.starts_with("pe."));
          const Matrix<double> analytic = grads[id];
          if (unused || !e.trainable) {
            EXPECT_EQ(analytic.norm(), 0.0) << e.name;
            continue;
          }
          const Matrix<double> numerical =
              nn::testing::numerical_gradient(on_path_params[id], loss_fn);
          EXPECT_GT(analytic.norm(), 0.0) << e.name;
          EXPECT_LT(nn::testing::relative_error(analytic, numerical),
                    nn::testing::kMaxRelativeError)
              << e.name;
        }
      }
    }
  }
}

TEST(Jl2pModel, DecoderGradientReachesZAndTheFirstFrame) {
  const Jl2pModel model(tiny_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(5);
  Matrix<double> z = random_matrix(4, 2, 1);
  Matrix<double> first = random_matrix(5, 2, 2);
  const Matrix<double> weights = random_matrix(5, 4 * 2, 3);
  const auto loss = [&] {
    PoseDecoderCache<double> cache;
    return model.pose_decoder()
        .forward<double>(params, z, first, 4, cache)
        .cwiseProduct(weights)
        .sum();
  };
  PoseDecoderCache<double> cache;
  model.pose_decoder().forward<double>(params, z, first, 4, cache);
  ParameterBuffer<double> grads(model.layout());
  Matrix<double> dz, d_first;
  model.pose_decoder().backward<double>(params, cache, weights, grads, dz, &d_first);
  EXPECT_LT(nn::testing::relative_error(dz, nn::testing::numerical_gradient(z, loss)),
            nn::testing::kMaxRelativeError);
  EXPECT_LT(nn::testing::relative_error(d_first, nn::testing::numerical_gradient(first, loss)),
            nn::testing::kMaxRelativeError);
}

TEST(Jl2pModel, DecoderIsResidualAndFeedsItsOutputBack) {
  const Jl2pModel model(tiny_config());
  ParameterBuffer<double> params = model.initial_parameters<double>(6);
  params[model.pose_decoder().output().weight()].setZero();
  params[model.pose_decoder().output().bias()].setConstant(0.5);
  PoseDecoderCache<double> cache;
  const Matrix<double> first = random_matrix(5, 3, 4);
  const Matrix<double>& y =
      model.pose_decoder().forward<double>(params, random_matrix(4, 3, 5), first, 4, cache);
  // With Linear(h) = 0.5, frame t is x_0 + 0.5 (t + 1): every output adds to the last one.
  for (Index t = 0; t < 4; ++t) {
    EXPECT_LT((y.middleCols(t * 3, 3) - (first.array() + 0.5 * (t + 1)).matrix()).norm(), 1e-12);
  }
}

Jl2pConfig parallel_test_config() {
  Jl2pConfig config = tiny_config();
  config.hidden_size = 6;
  return config;
}

// A slice that throws (here: a token id outside the vocabulary) is the batch's error, whatever
// thread ran it, and the other threads do not wait for it forever.
TEST(ParallelGradients, AFailingSliceIsAnErrorNotAHang) {
  const Jl2pModel model(parallel_test_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(8);
  TrainingBatch<double> batch = tiny_batch(4);
  batch.sentences.back() = {1, static_cast<int>(model.config().vocabulary_size) + 5};
  ParameterBuffer<double> grads(model.layout());
  for (int threads : {1, 2, 4}) {
    ParallelGradients<double> parallel(model, threads);
    EXPECT_ANY_THROW(
        parallel.compute(params, batch, EncoderPath::kSentence, nn::LossKind::kSmoothL1, grads))
        << threads;
  }
}

TEST(ParallelGradients, MatchesOneThreadAndIsDeterministic) {
  const Jl2pModel model(parallel_test_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(8);
  TrainingBatch<double> batch = tiny_batch(4);
  batch.sentences.push_back({2, 2, 2, 2, 2, 2});
  batch.poses = random_matrix(5, 4 * 5, 9);
  for (EncoderPath path : {EncoderPath::kSentence, EncoderPath::kPose}) {
    ParameterBuffer<double> one(model.layout()), many(model.layout());
    ParallelGradients<double> single(model, 1);
    const double loss_one = single.compute(params, batch, path, nn::LossKind::kSmoothL1, one);
    for (int threads : {2, 3, 8}) {
      ParallelGradients<double> parallel(model, threads);
      many.flat().setConstant(
          std::numeric_limits<double>::quiet_NaN());  // every element must be written
      const double loss_many = parallel.compute(params, batch, path, nn::LossKind::kSmoothL1, many);
      EXPECT_NEAR(loss_many, loss_one, 1e-12 * loss_one) << threads;
      EXPECT_NEAR(parallel.evaluate(params, batch, path, nn::LossKind::kSmoothL1), loss_one,
                  1e-12 * loss_one)
          << threads;
      EXPECT_LT((many.flat() - one.flat()).norm(), 1e-12 * one.flat().norm()) << threads;
    }
  }
  // Float, 2 threads: bitwise the same on every run.
  const ParameterBuffer<float> params_f = params.cast<float>();
  TrainingBatch<float> batch_f;
  batch_f.sentences = batch.sentences;
  batch_f.poses = batch.poses.cast<float>();
  batch_f.steps = batch.steps;
  ParallelGradients<float> parallel(model, 2);
  ParameterBuffer<float> first(model.layout()), second(model.layout());
  const float a =
      parallel.compute(params_f, batch_f, EncoderPath::kSentence, nn::LossKind::kSmoothL1, first);
  const float b =
      parallel.compute(params_f, batch_f, EncoderPath::kSentence, nn::LossKind::kSmoothL1, second);
  EXPECT_EQ(a, b);
  EXPECT_EQ(first.flat(), second.flat());
}

TEST(TrainingBatch, BadShapesAndSentencesAreClearErrors) {
  const Jl2pModel model(tiny_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(1);
  ModelWorkspace<double> workspace;
  TrainingBatch<double> batch = tiny_batch(3);
  batch.poses = random_matrix(6, 12, 1);  // 6 features, the model has 5
  EXPECT_THROW(batch_loss<double>(model, params, batch, EncoderPath::kPose, nn::LossKind::kL2,
                                  workspace, nullptr),
               InputError);
  batch = tiny_batch(3);
  batch.sentences[2].clear();
  EXPECT_THROW(batch_loss<double>(model, params, batch, EncoderPath::kSentence, nn::LossKind::kL2,
                                  workspace, nullptr),
               InputError);
  batch = tiny_batch(3);
  batch.sentences[1] = {7};  // vocabulary is 0..6
  EXPECT_THROW(batch_loss<double>(model, params, batch, EncoderPath::kSentence, nn::LossKind::kL2,
                                  workspace, nullptr),
               InputError);
  EXPECT_THROW(time_major_poses<double>({Matrix<double>::Zero(5, 3), Matrix<double>::Zero(5, 2)}),
               InputError);
}

TEST(TimeMajorPoses, ColumnTTimesBatchPlusBIsFrameTOfSampleB) {
  const std::vector<Matrix<double>> windows = {random_matrix(5, 3, 1), random_matrix(5, 3, 2)};
  const Matrix<double> poses = time_major_poses(windows);
  ASSERT_EQ(poses.cols(), 6);
  EXPECT_EQ(poses.col(2 * 2 + 1), windows[1].col(2));
  EXPECT_EQ(poses.col(1 * 2 + 0), windows[0].col(1));
}

TEST(Generate, ChainsWindowsFromThePreviousLastFrameWithZReset) {
  const Jl2pModel model(tiny_config());
  const ParameterBuffer<double> params = model.initial_parameters<double>(12);
  const std::vector<Sentence> sentences = {{1, 2, 3}, {4, 5}};
  const Matrix<double> first = random_matrix(5, 2, 13);
  GenerationWorkspace<double> workspace;
  const Index window = 3;
  const std::vector<Matrix<double>> motions =
      generate<double>(model, params, sentences, first, 8, window, workspace);
  ASSERT_EQ(motions.size(), 2u);
  ASSERT_EQ(motions[0].cols(), 8);
  // Reference: the training decoder, window by window.
  SentenceEncoderCache<double> sentence_cache;
  const Matrix<double> z = model.sentence_encoder().forward(params, sentences, sentence_cache);
  Matrix<double> x = first;
  for (Index start = 0; start < 8; start += window) {
    PoseDecoderCache<double> cache;
    const Matrix<double> y = model.pose_decoder().forward<double>(params, z, x, window, cache);
    for (Index t = 0; t < window && start + t < 8; ++t) {
      for (Index b = 0; b < 2; ++b) {
        EXPECT_LT((motions[static_cast<std::size_t>(b)].col(start + t) - y.col(t * 2 + b)).norm(),
                  1e-13)
            << "frame " << start + t << " sample " << b;
      }
    }
    x = y.rightCols(2);
  }
  // Alone or in a batch, a sentence gives the same motion.
  const std::vector<Sentence> second = {sentences[1]};
  const std::vector<Matrix<double>> alone =
      generate<double>(model, params, second, first.col(1), 8, window, workspace);
  EXPECT_LT((alone[0] - motions[1]).norm(), 1e-13);
}

TEST(Generate, RejectsBadArguments) {
  const Jl2pModel model(tiny_config());
  const ParameterBuffer<float> params = model.initial_parameters<float>(1);
  GenerationWorkspace<float> ws;
  const std::vector<Sentence> one = {{1, 2}};
  const Matrix<float> first = Matrix<float>::Zero(5, 1);
  EXPECT_THROW(generate<float>(model, params, one, first, 0, 4, ws), InputError);
  EXPECT_THROW(generate<float>(model, params, one, first, 4, 0, ws), InputError);
  EXPECT_THROW(generate<float>(model, params, one, Matrix<float>::Zero(4, 1), 4, 4, ws),
               InputError);
  const std::vector<Sentence> empty = {{}};
  EXPECT_THROW(generate<float>(model, params, empty, first, 4, 4, ws), InputError);
}

// One training step of Algorithm 1, repeated on a fixed batch: the seeded coin flip, the
// gradients, clipping and Adam together must fit the batch.
TEST(TrainingStep, AlgorithmOneOverfitsAFixedBatch) {
  const Jl2pModel model(tiny_config());
  ParameterBuffer<float> params = model.initial_parameters<float>(2);
  TrainingBatch<float> batch;
  batch.sentences = tiny_batch(4).sentences;
  batch.steps = 4;
  // Smooth motions: each sample drifts from a start frame at its own speed.
  batch.poses.resize(5, 4 * 4);
  for (Index b = 0; b < 4; ++b) {
    for (Index t = 0; t < 4; ++t) {
      for (Index f = 0; f < 5; ++f) {
        batch.poses(f, t * 4 + b) = 0.3f * static_cast<float>(f - 2) + 0.2f * (b + 1) * t;
      }
    }
  }
  nn::Adam<float> adam(model.layout(), {.learning_rate = 1e-2});
  ParallelGradients<float> gradients(model, 2);
  ParameterBuffer<float> grads(model.layout());
  std::mt19937_64 coin(11212);
  ModelWorkspace<float> workspace;
  const auto language_loss = [&] {
    return batch_loss<float>(model, params, batch, EncoderPath::kSentence, nn::LossKind::kSmoothL1,
                             workspace, nullptr);
  };
  const float initial = language_loss();
  for (int step = 0; step < 300; ++step) {
    const EncoderPath path = coin() % 2 == 0 ? EncoderPath::kSentence : EncoderPath::kPose;
    gradients.compute(params, batch, path, nn::LossKind::kSmoothL1, grads);
    nn::clip_gradient_norm(grads, 5.0);
    adam.step(params, grads);
  }
  EXPECT_LT(language_loss(), 0.05f * initial) << "initial " << initial;
}

}  // namespace
}  // namespace jl2p::model
