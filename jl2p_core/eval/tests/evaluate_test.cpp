// The evaluation pipeline on a small synthetic corpus and a tiny trained model.
#include "jl2p/eval/evaluate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>

#include "jl2p/corpus/corpus.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/training/trainer.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::eval {
namespace {

class EvaluatePipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir;
    write_synthetic_corpus(corpus(), 60, 9, CorpusOptions{}, 2, Overwrite::kRefuse);
    model::TrainerConfig config;
    config.hidden_size = 12;
    config.embedding_dim = 6;
    config.batch_size = 16;
    config.window = 8;
    config.max_epochs = 1;
    config.max_train_samples = 32;
    config.threads = 1;
    model::Trainer trainer(config, corpus());
    model_ = new model::TrainedModel(*trainer.run({}, {}, nullptr));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete dir_;
  }
  static std::filesystem::path corpus() { return *dir_ / "corpus"; }

  static testing::TempDir* dir_;
  static model::TrainedModel* model_;
};
testing::TempDir* EvaluatePipeline::dir_ = nullptr;
model::TrainedModel* EvaluatePipeline::model_ = nullptr;

TEST_F(EvaluatePipeline, EverySentenceIsComparedOverItsWholeMotion) {
  const EvaluationSet set = load_evaluation_set(corpus(), "test", 0);
  ASSERT_FALSE(set.samples.empty());
  EXPECT_EQ(set.split, "test");
  const ModelResult result = evaluate_model(*model_, "tiny", set, 2);
  ASSERT_EQ(result.errors.sample_count(), set.samples.size());
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    EXPECT_EQ(result.errors.samples()[i].frames, set.truths[set.samples[i].motion].frame_count());
  }
  const double mean = result.errors.ape_mm(table1_groups().front());
  EXPECT_TRUE(std::isfinite(mean) && mean > 0) << mean;
  EXPECT_EQ(result.following.overall().total,
            set.samples.size());  // every synthetic sample has a meaning
  // Ground truth in its own frame: frame 0 of every motion has the root above the origin.
  for (const Motion& truth : set.truths) {
    EXPECT_NEAR(truth.joint(0, kit::kRoot).x(), 0, 1e-6);
    EXPECT_NEAR(truth.joint(0, kit::kRoot).z(), 0, 1e-6);
  }
}

TEST_F(EvaluatePipeline, PerfectFeaturesComeBackAsTheGroundTruth) {
  // The generated path (model output, z-normalised float32 -> de-normalise -> integrate) and the
  // ground-truth path (features -> integrate) agree: ground-truth features passed through the
  // generated path give APE ~0 (float32 rounding of the normalised values only).
  const EvaluationSet set = load_evaluation_set(corpus(), "test", 0);
  PositionErrors errors;
  for (std::size_t m = 0; m < set.truths.size(); ++m) {
    const FeatureMatrix normalised = model_->normaliser.normalise(set.truth_features[m]);
    const model::Matrix<float> as_generated = normalised.transpose().cast<float>();
    errors.add(set.truths[m], model::motion_from_model_features(*model_, as_generated),
               "motion " + std::to_string(m));
  }
  for (const JointGroup& group : table1_groups())
    EXPECT_LT(errors.ape_mm(group), 0.5) << group.name;
  EXPECT_NEAR(errors.pck().front(), 1, 1e-12);  // a mean over the samples: 1 to rounding
}

TEST_F(EvaluatePipeline, TheFirstFrameHeldIsExactAtFrameZeroAndStandsStill) {
  const EvaluationSet set = load_evaluation_set(corpus(), "test", 0);
  const ModelResult held = evaluate_first_frame_held(set);
  EXPECT_EQ(held.name, "first frame held");
  ASSERT_EQ(held.errors.sample_count(), set.samples.size());
  EXPECT_EQ(held.errors.ape_over_time_mm(table1_groups().front()).front(), 0);
  EXPECT_GT(held.errors.ape_mm(table1_groups().front()), 0);
  // Standing still follows no command that moves.
  EXPECT_LT(held.following.kind(LabelKind::kAction).passed,
            held.following.kind(LabelKind::kAction).total);
}

TEST_F(EvaluatePipeline, ResultsDoNotDependOnThreadsAndLimitKeepsTheFirstSamples) {
  const EvaluationSet set = load_evaluation_set(corpus(), "test", 0);
  const EvaluationSet first = load_evaluation_set(corpus(), "test", 3);
  ASSERT_EQ(first.samples.size(), std::min<std::size_t>(3, set.samples.size()));
  const std::vector<double> one =
      evaluate_model(*model_, "tiny", set, 1).errors.sample_ape_mm(table1_groups().front());
  const std::vector<double> two =
      evaluate_model(*model_, "tiny", set, 2).errors.sample_ape_mm(table1_groups().front());
  EXPECT_EQ(one, two);
  const std::vector<double> limited =
      evaluate_model(*model_, "tiny", first, 2).errors.sample_ape_mm(table1_groups().front());
  // Other batch sizes round the float32 products differently: equal to float precision.
  for (std::size_t i = 0; i < limited.size(); ++i)
    EXPECT_NEAR(limited[i], one[i], 1e-4 * one[i]) << i;
}

// A sequence model's commands last its predicted duration, or with DurationSource::kTruth
// the ground truth's (seen through the robot hook, which gets every commanded motion).
TEST_F(EvaluatePipeline, ASequenceModelPlansItsOwnDurationOrTheTruthsOnRequest) {
  model::TrainerConfig config;
  config.model = model::ModelKind::kSequence;
  config.hidden_size = 12;
  config.embedding_dim = 6;
  config.batch_size = 16;
  config.window = 64;
  config.stages = {64};
  config.max_epochs = 1;
  config.max_train_samples = 32;
  config.threads = 1;
  model::Trainer trainer(config, corpus());
  const model::TrainedModel sequence = *trainer.run({}, {}, nullptr);
  const EvaluationSet set = load_evaluation_set(corpus(), "test", 0);
  std::mutex mutex;
  std::multiset<int> shown_frames;
  const RobotView recorder{"recorder",
                           [&](const Motion& generated, const model::MotionPlan* plan) {
                             const std::lock_guard lock(mutex);
                             EXPECT_EQ(plan, nullptr);  // a sequence model has no plan
                             shown_frames.insert(generated.frame_count());
                             return generated;
                           },
                           [](const Meaning&) { return true; }, ShownParts{}};
  std::multiset<int> truth_frames;
  for (const EvaluationSample& sample : set.samples)
    truth_frames.insert(set.truths[sample.motion].frame_count());

  evaluate_model(sequence, "tiny", set, 2, &recorder, DurationSource::kTruth);
  EXPECT_EQ(shown_frames, truth_frames);

  shown_frames.clear();
  evaluate_model(sequence, "tiny", set, 2, &recorder, DurationSource::kPredicted);
  ASSERT_EQ(shown_frames.size(), set.samples.size());
  EXPECT_NE(shown_frames, truth_frames);  // an untrained duration head is not the truth
  const auto [shortest, longest] = std::minmax_element(shown_frames.begin(), shown_frames.end());
  EXPECT_GE(*shortest, std::floor(sequence.min_duration_s * sequence.fps));
  EXPECT_LE(*longest, std::ceil(sequence.max_duration_s * sequence.fps));
}

TEST_F(EvaluatePipeline, BadSplitsAndRatesAreInputErrors) {
  EXPECT_THROW(load_evaluation_set(corpus(), "nonexistent", 0), InputError);
  EXPECT_EQ(split_file(corpus(), "compositional"), corpus() / "test_compositional.jl2pds");
  const EvaluationSet set = load_evaluation_set(corpus(), "test", 2);
  model::TrainedModel other_rate = *model_;
  other_rate.fps = 25;
  try {
    evaluate_model(other_rate, "fast", set, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jl2p::eval
