// The trainer (Algorithm 1 + curriculum + ablations), the model file and text-to-motion, on a
// small procedural corpus written once for the whole test suite.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "jl2p/corpus/corpus.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/nn/kernels.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/training/trainer.hpp"
#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

using ::testing::HasSubstr;

class TrainerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    write_synthetic_corpus(corpus(), 160, 5, CorpusOptions{}, 2, Overwrite::kRefuse);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path corpus() { return *dir_ / "corpus"; }
  static const testing::TempDir& dir() { return *dir_; }

  // A model small enough that a few epochs take well under a second.
  static TrainerConfig tiny_config() {
    TrainerConfig c;
    c.hidden_size = 24;
    c.embedding_dim = 16;
    c.batch_size = 16;
    c.window = 8;
    c.max_epochs = 6;
    c.max_train_samples = 120;
    c.learning_rate = 3e-3;
    c.seed = 3;
    c.threads = 2;
    return c;
  }

  // A run of `c` stopped in its second epoch (at its 13th batch, of 8 an epoch), its checkpoint
  // written to `checkpoint`.
  static void stop_mid_epoch(const TrainerConfig& c, const std::filesystem::path& checkpoint) {
    std::atomic<bool> stop{false};
    int batches = 0;
    TrainerCallbacks callbacks;
    callbacks.on_batch = [&](const BatchProgress&) {
      if (++batches == 13) stop = true;
    };
    Trainer interrupted(c, corpus());
    EXPECT_FALSE(interrupted.run(callbacks, checkpoint, &stop).has_value());
    ASSERT_TRUE(std::filesystem::exists(checkpoint));
  }

 private:
  static testing::TempDir* dir_;
};
testing::TempDir* TrainerTest::dir_ = nullptr;

using testing::input_error_of;

TEST_F(TrainerTest, CurriculumRunsItsStagesInOrderAndEndsAtTheWindow) {
  TrainerConfig c = tiny_config();
  c.max_stage_epochs = 1;  // stages 2 and 4 take one epoch each; the last one the rest
  Trainer trainer(c, corpus());
  const std::optional<TrainedModel> model = trainer.run({}, {}, nullptr);
  ASSERT_TRUE(model.has_value());
  const auto& history = trainer.history();
  ASSERT_EQ(history.size(), 6u);
  EXPECT_EQ(history[0].stage_frames, 2);
  EXPECT_TRUE(history[0].stage_ended);
  EXPECT_EQ(history[1].stage_frames, 4);
  EXPECT_TRUE(history[1].stage_ended);
  for (std::size_t k = 2; k < history.size(); ++k) EXPECT_EQ(history[k].stage_frames, 8);
  EXPECT_EQ(history.back().phase, "joint");
  // The learning rate decays by lr_decay every epoch, never reset.
  EXPECT_NEAR(history[3].learning_rate, c.learning_rate * std::pow(c.lr_decay, 3), 1e-12);
}

TEST_F(TrainerTest, TrainingLowersTheValidationLoss) {
  TrainerConfig c = tiny_config();
  c.curriculum = false;
  c.max_epochs = 8;
  Trainer trainer(c, corpus());
  ASSERT_TRUE(trainer.run({}, {}, nullptr).has_value());
  const auto& history = trainer.history();
  EXPECT_LT(history.back().validation_loss, 0.8 * history.front().validation_loss);
  EXPECT_LT(history.back().train_loss, history.front().train_loss);
}

TEST_F(TrainerTest, TheReturnedModelHoldsTheBestWeightsOfTheLastStage) {
  TrainerConfig c = tiny_config();
  c.curriculum = false;
  Trainer trainer(c, corpus());
  const std::optional<TrainedModel> model = trainer.run({}, {}, nullptr);
  ASSERT_TRUE(model.has_value());
  double best = INFINITY;
  for (const EpochReport& r : trainer.history()) best = std::min(best, r.validation_loss);
  const auto info = nlohmann::json::parse(model->training_json);
  EXPECT_DOUBLE_EQ(info.at("validation_loss").get<double>(), best);
  EXPECT_EQ(info.at("epochs").get<int>(), 6);
  // What a rerun needs to give the same weights: the kernel set and its products' blocking.
  EXPECT_EQ(info.at("kernels").get<std::string>(), nn::kernels::active().name);
  EXPECT_EQ(info.at("blocking_l1_bytes").get<int>(), 32 * 1024);
}

TEST_F(TrainerTest, SameSeedAndThreadsGiveTheSameWeights) {
  const TrainerConfig c = tiny_config();
  Trainer first(c, corpus());
  Trainer second(c, corpus());
  const auto a = first.run({}, {}, nullptr);
  const auto b = second.run({}, {}, nullptr);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->weights.flat(), b->weights.flat());
  TrainerConfig other = c;
  other.seed = 4;
  Trainer third(other, corpus());
  const auto d = third.run({}, {}, nullptr);
  EXPECT_NE(a->weights.flat(), d->weights.flat());
}

TEST_F(TrainerTest, AnInterruptedRunResumesBitForBit) {
  const TrainerConfig c = tiny_config();
  Trainer uninterrupted(c, corpus());
  const auto expected = uninterrupted.run({}, {}, nullptr);
  ASSERT_TRUE(expected);

  const std::filesystem::path checkpoint = dir() / "resume.ckpt";
  stop_mid_epoch(c, checkpoint);

  Trainer resumed(c, corpus());
  resumed.resume(checkpoint);
  EXPECT_EQ(resumed.history().size(), 1u);
  const auto result = resumed.run({}, checkpoint, nullptr);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->weights.flat(), expected->weights.flat());
  ASSERT_EQ(resumed.history().size(), uninterrupted.history().size());
  EXPECT_EQ(resumed.history().back().validation_loss,
            uninterrupted.history().back().validation_loss);
  // The gradient norms of the epoch cut in two are those of the whole epoch.
  for (std::size_t e = 0; e < resumed.history().size(); ++e) {
    const EpochReport& r = resumed.history()[e];
    const EpochReport& u = uninterrupted.history()[e];
    EXPECT_EQ(r.gradient_norm_mean, u.gradient_norm_mean) << "epoch " << e + 1;
    EXPECT_EQ(r.gradient_norm_max, u.gradient_norm_max) << "epoch " << e + 1;
    EXPECT_GT(u.gradient_norm_mean, 0);
    EXPECT_GE(u.gradient_norm_max, u.gradient_norm_mean);
  }
}

// A crash (a kill, a power cut) leaves the checkpoint of the last finished epoch: it resumes too.
TEST_F(TrainerTest, TheCheckpointBetweenEpochsResumesBitForBit) {
  const TrainerConfig c = tiny_config();
  const std::filesystem::path checkpoint = dir() / "between.ckpt";
  const std::filesystem::path after_first = dir() / "after_first_epoch.ckpt";
  TrainerCallbacks callbacks;
  callbacks.on_epoch = [&](const EpochReport& report) {
    if (report.epoch == 1) std::filesystem::copy_file(checkpoint, after_first);
  };
  Trainer uninterrupted(c, corpus());
  const auto expected = uninterrupted.run(callbacks, checkpoint, nullptr);
  ASSERT_TRUE(expected);
  ASSERT_TRUE(std::filesystem::exists(after_first));
  Trainer resumed(c, corpus());
  resumed.resume(after_first);
  EXPECT_EQ(resumed.history().size(), 1u);
  const auto result = resumed.run({}, {}, nullptr);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->weights.flat(), expected->weights.flat());
}

// With weight_average, validation sees the moving average and the weights kept are taken from
// it: averaged over about ten million batches, the weights stay where they started, so the
// validation loss stays where it started while plain training lowers it.
TEST_F(TrainerTest, WeightAveragingValidatesAndKeepsTheAverage) {
  TrainerConfig c = tiny_config();
  c.curriculum = false;
  Trainer plain(c, corpus());
  const auto trained = plain.run({}, {}, nullptr);
  c.weight_average = 0.9999999;
  Trainer averaged(c, corpus());
  const auto kept = averaged.run({}, {}, nullptr);
  ASSERT_TRUE(trained && kept);
  const auto& p = plain.history();
  const auto& a = averaged.history();
  ASSERT_EQ(a.size(), p.size());
  EXPECT_LT(p.back().validation_loss, 0.9 * p.front().validation_loss);
  for (const EpochReport& r : a)
    EXPECT_NEAR(r.validation_loss, a.front().validation_loss, 1e-3 * a.front().validation_loss);
  // The training itself is the same: the same losses on the same batches up to the first epoch's
  // end (the weights trained do not depend on the average).
  EXPECT_EQ(a.front().train_loss, p.front().train_loss);
  EXPECT_NE(kept->weights.flat(), trained->weights.flat());
  // The model file's training record says so.
  EXPECT_EQ(nlohmann::json::parse(kept->training_json).at("weight_average").get<double>(),
            c.weight_average);
  EXPECT_FALSE(nlohmann::json::parse(trained->training_json).contains("weight_average"));
}

// The average is in the checkpoint: a run with it resumes bit for bit.
TEST_F(TrainerTest, AnInterruptedRunWithWeightAveragingResumesBitForBit) {
  TrainerConfig c = tiny_config();
  c.weight_average = 0.9;
  Trainer uninterrupted(c, corpus());
  const auto expected = uninterrupted.run({}, {}, nullptr);
  ASSERT_TRUE(expected);
  const std::filesystem::path checkpoint = dir() / "averaged.ckpt";
  stop_mid_epoch(c, checkpoint);
  Trainer resumed(c, corpus());
  resumed.resume(checkpoint);
  const auto result = resumed.run({}, {}, nullptr);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->weights.flat(), expected->weights.flat());
  // A checkpoint of the run without the average is refused by the run with it.
  TrainerConfig without = c;
  without.weight_average = 0;
  Trainer other(without, corpus());
  EXPECT_THAT(input_error_of([&] { other.resume(checkpoint); }),
              HasSubstr("another training config"));
}

TEST_F(TrainerTest, ReportsTheGradientNormBeforeClipping) {
  TrainerConfig c = tiny_config();
  c.max_epochs = 1;
  Trainer unclipped(c, corpus());
  ASSERT_TRUE(unclipped.run({}, {}, nullptr));
  c.clip_norm = 1e-3;
  Trainer clipped(c, corpus());
  ASSERT_TRUE(clipped.run({}, {}, nullptr));
  // The first batch is the same in both; every batch's norm is far above the clip.
  EXPECT_GT(clipped.history().front().gradient_norm_mean, 100 * c.clip_norm);
  EXPECT_GT(unclipped.history().front().gradient_norm_max, 100 * c.clip_norm);
}

TEST_F(TrainerTest, ACheckpointOfAnotherConfigOrADamagedOneIsRefused) {
  const TrainerConfig c = tiny_config();
  const std::filesystem::path checkpoint = dir() / "other.ckpt";
  TrainerConfig short_run = c;
  short_run.max_epochs = 1;
  Trainer(short_run, corpus()).run({}, checkpoint, nullptr);
  TrainerConfig other = c;
  other.hidden_size = 32;
  Trainer different(other, corpus());
  EXPECT_THAT(input_error_of([&] { different.resume(checkpoint); }),
              HasSubstr("another training config"));

  std::string bytes;
  {
    std::ifstream in(checkpoint, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // A checkpoint of format version 1 (before the gradient norms): refused with the reason.
  std::string old_version = bytes;
  ASSERT_EQ(old_version.substr(0, 8), "JL2PCKPT");
  ASSERT_EQ(old_version[8], 2);  // the version, little-endian uint32 after the magic
  old_version[8] = 1;
  std::ofstream(checkpoint, std::ios::binary) << old_version;
  Trainer older(c, corpus());
  EXPECT_THAT(input_error_of([&] { older.resume(checkpoint); }),
              HasSubstr("checkpoint format version 1 was written by an older jl2p"));

  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x40);
  std::ofstream(checkpoint, std::ios::binary) << bytes;
  Trainer same(c, corpus());
  EXPECT_THAT(input_error_of([&] { same.resume(checkpoint); }), HasSubstr("checksum"));
}

TEST_F(TrainerTest, AblationsAndTheBaselineRunTheirPhases) {
  TrainerConfig separate = tiny_config();
  separate.schedule = TrainingSchedule::kSeparate;
  separate.curriculum = false;
  separate.max_stage_epochs = 2;
  Trainer no_joint(separate, corpus());
  ASSERT_TRUE(no_joint.run({}, {}, nullptr));
  EXPECT_EQ(no_joint.history().front().phase, "pose");
  EXPECT_EQ(no_joint.history()[1].phase, "pose");
  EXPECT_EQ(no_joint.history()[2].phase, "sentence");

  // A time budget is shared by the phases: used up, it ends the phase, not the run.
  TrainerConfig budgeted = separate;
  budgeted.time_budget_s = 1e-9;
  Trainer quick(budgeted, corpus());
  ASSERT_TRUE(quick.run({}, {}, nullptr));
  ASSERT_EQ(quick.history().size(), 2u);
  EXPECT_EQ(quick.history()[0].phase, "pose");
  EXPECT_EQ(quick.history()[1].phase, "sentence");

  TrainerConfig lin = tiny_config();
  lin.schedule = TrainingSchedule::kLinBaseline;
  lin.max_stage_epochs = 2;
  Trainer baseline(lin, corpus());
  const auto model = baseline.run({}, {}, nullptr);
  ASSERT_TRUE(model);
  const auto& history = baseline.history();
  EXPECT_EQ(history[0].phase, "lin-pose");
  EXPECT_EQ(history[0].stage_frames, 8);  // no curriculum for Lin et al.
  EXPECT_EQ(history[2].phase, "lin-sentence");
  EXPECT_EQ(nlohmann::json::parse(model->training_json).at("schedule"), "lin");
}

TEST_F(TrainerTest, ConfigYamlIsCheckedKeyByKey) {
  const std::filesystem::path good = dir() / "good.yaml";
  std::ofstream(good) << "hidden_size: 64\nwindow: 16\nloss: l2\nschedule: lin\nstages: [4, 16]\n";
  const TrainerConfig c = TrainerConfig::load_yaml(good);
  EXPECT_EQ(c.hidden_size, 64);
  EXPECT_EQ(c.loss, nn::LossKind::kL2);
  EXPECT_EQ(c.schedule, TrainingSchedule::kLinBaseline);
  EXPECT_EQ(c.stage_lengths(), (std::vector<Index>{4, 16}));

  const std::filesystem::path typo = dir() / "typo.yaml";
  std::ofstream(typo) << "hidden_size: 64\nlearning_rat: 0.1\n";
  EXPECT_THAT(input_error_of([&] { TrainerConfig::load_yaml(typo); }),
              ::testing::AllOf(HasSubstr("typo.yaml:2:1"), HasSubstr("learning_rat")));
  const std::filesystem::path stages = dir() / "stages.yaml";
  std::ofstream(stages) << "window: 16\nstages: [2, 8]\n";
  EXPECT_THAT(input_error_of([&] { TrainerConfig::load_yaml(stages); }),
              HasSubstr("last curriculum stage"));
  const std::filesystem::path loss = dir() / "loss.yaml";
  std::ofstream(loss) << "loss: huber\n";
  EXPECT_THAT(input_error_of([&] { TrainerConfig::load_yaml(loss); }),
              HasSubstr("smooth_l1 or l2"));
  const std::filesystem::path average = dir() / "average.yaml";
  std::ofstream(average) << "weight_average: 1\n";
  EXPECT_THAT(
      input_error_of([&] { TrainerConfig::load_yaml(average); }),
      ::testing::AllOf(HasSubstr("average.yaml"), HasSubstr("weight_average must be in [0, 1)")));
  // The parser's own seed; unset, it is the config's seed. A seed of -1 is refused.
  const std::filesystem::path parser = dir() / "parser.yaml";
  std::ofstream(parser) << "model: plan\nseed: 5\nparser_seed: 3\n";
  const TrainerConfig p = TrainerConfig::load_yaml(parser);
  EXPECT_EQ(p.seed, 5u);
  EXPECT_EQ(p.parser_seed, std::optional<std::uint64_t>(3));
  EXPECT_FALSE(TrainerConfig::load_yaml(good).parser_seed);
  const std::filesystem::path negative = dir() / "negative.yaml";
  std::ofstream(negative) << "model: plan\nparser_seed: -1\n";
  EXPECT_THAT(input_error_of([&] { TrainerConfig::load_yaml(negative); }),
              ::testing::AllOf(HasSubstr("negative.yaml:2"), HasSubstr("parser_seed")));
  // The head's loss weight: the plan model's, in [1, 100].
  const std::filesystem::path head = dir() / "head.yaml";
  std::ofstream(head) << "model: plan\nhead_loss_weight: 4\n";
  EXPECT_EQ(TrainerConfig::load_yaml(head).head_loss_weight, 4);
  std::ofstream(head) << "model: plan\nhead_loss_weight: 0.5\n";
  EXPECT_THAT(
      input_error_of([&] { TrainerConfig::load_yaml(head); }),
      ::testing::AllOf(HasSubstr("head.yaml"), HasSubstr("head_loss_weight must be in [1, 100]")));
  std::ofstream(head) << "model: plan\nhead_loss_weight: .nan\n";
  EXPECT_THAT(input_error_of([&] { TrainerConfig::load_yaml(head); }),
              ::testing::AllOf(HasSubstr("head.yaml:2"), HasSubstr("finite number")));
  std::ofstream(head) << "model: sequence\nhead_loss_weight: 4\n";
  EXPECT_THAT(input_error_of([&] { TrainerConfig::load_yaml(head); }),
              HasSubstr("head_loss_weight is a setting of the plan model"));
}

TEST_F(TrainerTest, ACorpusWithoutWindowsIsAClearError) {
  TrainerConfig c = tiny_config();
  c.window = 4000;
  EXPECT_THAT(input_error_of([&] { Trainer(c, corpus()); }), HasSubstr("no training sample"));
  EXPECT_THAT(input_error_of([&] { Trainer(tiny_config(), dir() / "nothing"); }),
              HasSubstr("not a corpus folder"));
}

TEST_F(TrainerTest, PaddingTheLastWindowGivesEveryMotionItsWindows) {
  // A window longer than any motion: none without padding, exactly one per sentence with it.
  TrainerConfig c = tiny_config();
  c.window = 400;
  c.curriculum = false;
  c.max_epochs = 1;
  c.max_train_samples = 0;
  c.pad_last_window = true;
  Trainer trainer(c, corpus());
  const std::optional<TrainedModel> model = trainer.run({}, {}, nullptr);
  ASSERT_TRUE(model.has_value());
  const DatasetSplit train = DatasetSplit::load(corpus() / "train.jl2pds");
  EXPECT_EQ(nlohmann::json::parse(model->training_json).at("train_samples"),
            train.sentences.size());
  EXPECT_EQ(nlohmann::json::parse(model->training_json).at("pad_last_window"), true);
}

TEST(HoldLastPose, CompletesTheLastWindowStandingStill) {
  FeatureMatrix features = FeatureMatrix::Random(10, kFeatureDim);
  const FeatureMatrix padded = hold_last_pose_to_whole_windows(features, 4);
  ASSERT_EQ(padded.rows(), 12);
  EXPECT_EQ(padded.topRows(10), features);
  for (Eigen::Index f = 10; f < 12; ++f) {
    for (int c = 0; c < kFeatureDim; ++c) {
      const bool velocity =
          c == kFeatureVelocityX || c == kFeatureVelocityZ || c == kFeatureYawVelocity;
      EXPECT_EQ(padded(f, c), velocity ? 0.0 : features(9, c)) << "frame " << f << " column " << c;
    }
  }
  EXPECT_EQ(hold_last_pose_to_whole_windows(features, 5), features);  // already whole
  EXPECT_EQ(hold_last_pose_to_whole_windows(features, 32).rows(), 32);
  EXPECT_THAT(input_error_of([&] { hold_last_pose_to_whole_windows(features, 0); }),
              HasSubstr("at least 1"));
}

TEST_F(TrainerTest, TheModelFileRoundTripsAndRejectsDamage) {
  Trainer trainer(tiny_config(), corpus());
  const auto model = trainer.run({}, {}, nullptr);
  ASSERT_TRUE(model);
  const std::filesystem::path path = dir() / "tiny.jl2pmodel";
  model->save(path, Overwrite::kRefuse);
  EXPECT_THROW(model->save(path, Overwrite::kRefuse), InputError);
  const TrainedModel loaded = TrainedModel::load(path);
  EXPECT_EQ(loaded.weights.flat(), model->weights.flat());
  EXPECT_EQ(loaded.vocabulary.words(), model->vocabulary.words());
  EXPECT_EQ(loaded.normaliser.mean(), model->normaliser.mean());
  EXPECT_EQ(loaded.start_pose, model->start_pose);
  EXPECT_EQ(loaded.window, 8);
  EXPECT_EQ(loaded.fps, model->fps);
  EXPECT_EQ(loaded.config().hidden_size, 24);
  EXPECT_EQ(loaded.training_json, model->training_json);

  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::filesystem::path truncated = dir() / "truncated.jl2pmodel";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  EXPECT_THAT(input_error_of([&] { TrainedModel::load(truncated); }),
              HasSubstr("truncated.jl2pmodel"));
  const std::filesystem::path flipped = dir() / "flipped.jl2pmodel";
  bytes[200] = static_cast<char>(bytes[200] ^ 1);
  std::ofstream(flipped, std::ios::binary) << bytes;
  EXPECT_THAT(input_error_of([&] { TrainedModel::load(flipped); }), HasSubstr("checksum"));
}

TEST_F(TrainerTest, TextToMotionMakesMotionsOfTheAskedLength) {
  Trainer trainer(tiny_config(), corpus());
  const auto model = trainer.run({}, {}, nullptr);
  ASSERT_TRUE(model);
  TextToMotion generator(*model);
  const std::vector<std::string> sentences = {"a person walks forward",
                                              "someone waves with the left hand"};
  const std::vector<Motion> motions = motions_of(generator.generate(sentences, 4.0));
  ASSERT_EQ(motions.size(), 2u);
  for (const Motion& m : motions) {
    EXPECT_EQ(m.frame_count(), 50);  // 4 s at 12.5 Hz, windows of 8 chained
    EXPECT_EQ(m.fps(), 12.5);
    EXPECT_TRUE(m.positions().allFinite());
  }
  // Unknown words fall back to <unk> and are reported; no word at all is an error.
  const SentenceTokens tokens = encode_sentence(*model, "a person zorbs forward", "sentence 1");
  EXPECT_EQ(tokens.unknown_words, std::vector<std::string>{"zorbs"});
  EXPECT_THAT(input_error_of([&] { generator.generate(std::vector<std::string>{"  ...  "}, 4.0); }),
              HasSubstr("sentence 1"));
  EXPECT_THAT(input_error_of([&] { generator.generate(sentences, 0.0); }), HasSubstr("(0, 600]"));
  EXPECT_THAT(input_error_of([&] { generator.generate(sentences, std::nan("")); }),
              HasSubstr("seconds"));
  EXPECT_THAT(input_error_of([&] { generator.generate(sentences, 601.0); }), HasSubstr("601"));
  // Without a length a JL2P model makes its default 4 s and no duration plan.
  const std::vector<GeneratedMotion> own_length = generator.generate(sentences, std::nullopt);
  EXPECT_EQ(own_length.front().motion.frame_count(), 50);
  EXPECT_FALSE(own_length.front().duration);
  std::string huge;
  for (int k = 0; k < 300; ++k) huge += "walk ";
  EXPECT_THAT(input_error_of([&] {
                generator.generate(std::vector<std::string>{"walk", huge}, 1);
              }),
              HasSubstr("sentence 2"));
}

TrainerConfig tiny_sequence_config(TrainerConfig c) {
  c.model = ModelKind::kSequence;
  c.window = 96;
  c.stages = {4, 96};
  c.max_stage_epochs = 2;
  c.max_epochs = 6;
  c.duration_weight = 10;
  return c;
}

// The kernel sets (jl2p/nn/kernels.hpp) sum in their own orders: training and generation agree
// within the tolerances docs/model.md states, for both model kinds, and each set is
// reproducible on its own (SameSeedAndThreadsGiveTheSameWeights runs the active one).
TEST_F(TrainerTest, EveryKernelSetTrainsAndGeneratesTheSameWithinRounding) {
  const std::vector<const nn::kernels::KernelSet*> sets = nn::kernels::runnable_sets();
  if (sets.size() < 2) GTEST_SKIP() << "this CPU runs only the generic kernel set";
  const std::vector<std::string> sentences = {"a person walks forward",
                                              "someone waves with the left hand"};
  for (const bool sequence : {false, true}) {
    TrainerConfig c = sequence ? tiny_sequence_config(tiny_config()) : tiny_config();
    // Past its first stage (2 epochs) the tiny sequence model trains chaotically: there another
    // thread count moves its weights by 0.04, as another kernel set does (docs/model.md).
    if (sequence) c.max_epochs = 2;
    std::optional<TrainedModel> reference;
    std::vector<Motion> reference_motions;
    for (const nn::kernels::KernelSet* set : sets) {
      const nn::kernels::ScopedSelection selection(set->name);
      Trainer trainer(c, corpus());
      std::optional<TrainedModel> model = trainer.run({}, {}, nullptr);
      ASSERT_TRUE(model);
      ASSERT_TRUE(model->weights.flat().allFinite()) << set->name;
      if (!reference) {  // the generic set, first
        reference = std::move(model);
        reference_motions = motions_of(TextToMotion(*reference).generate(sentences, 4.0));
        continue;
      }
      const double weights_apart =
          (model->weights.flat() - reference->weights.flat()).cwiseAbs().maxCoeff();
      // Within rounding grown over the epochs (6 JL2P epochs, the sequence model's first
      // stage): 1e-3. How far it grows depends on the corpus: on the test corpora of seeds 5 to
      // 12, 1e-7 to 1.4e-4 (docs/model.md). The motions below are held closer.
      EXPECT_LE(weights_apart, 1e-3) << set->name << (sequence ? " sequence" : " JL2P");
      // The reference model's motions, generated by this set: within 0.05 mm (of ~1000 mm).
      const std::vector<Motion> motions =
          motions_of(TextToMotion(*reference).generate(sentences, 4.0));
      ASSERT_EQ(motions.size(), reference_motions.size());
      for (std::size_t i = 0; i < motions.size(); ++i) {
        ASSERT_EQ(motions[i].frame_count(), reference_motions[i].frame_count());
        ASSERT_TRUE(motions[i].positions().allFinite()) << set->name;
        const double apart =
            (motions[i].positions() - reference_motions[i].positions()).cwiseAbs().maxCoeff();
        EXPECT_LE(apart, 0.05) << set->name << " sentence " << i;
      }
    }
  }
}

TEST_F(TrainerTest, TheSequenceModelTrainsOnWholeMotionsAndLearnsDurations) {
  Trainer trainer(tiny_sequence_config(tiny_config()), corpus());
  const auto model = trainer.run({}, {}, nullptr);
  ASSERT_TRUE(model);
  const std::vector<EpochReport>& history = trainer.history();
  ASSERT_GE(history.size(), 3u);
  EXPECT_EQ(history.front().phase, "sequence");
  EXPECT_EQ(history.front().stage_frames, 4);
  EXPECT_EQ(history.back().stage_frames, 96);
  // At the last stage the validation loss falls.
  std::vector<double> last_stage;
  for (const EpochReport& r : history)
    if (r.stage_frames == 96) last_stage.push_back(r.validation_loss);
  ASSERT_GE(last_stage.size(), 2u);
  EXPECT_LT(*std::min_element(last_stage.begin() + 1, last_stage.end()), last_stage.front());
  EXPECT_EQ(model->kind, ModelKind::kSequence);
  EXPECT_GT(model->min_duration_s, 0.5);
  EXPECT_GE(model->max_duration_s, model->min_duration_s);
  EXPECT_LT(model->max_duration_s, 60.0);

  // The file keeps the kind and the trained durations.
  const std::filesystem::path path = dir() / "sequence.jl2pmodel";
  model->save(path, Overwrite::kReplace);
  const TrainedModel loaded = TrainedModel::load(path);
  EXPECT_EQ(loaded.kind, ModelKind::kSequence);
  EXPECT_EQ(loaded.weights.flat(), model->weights.flat());
  EXPECT_EQ(loaded.min_duration_s, model->min_duration_s);
  EXPECT_EQ(loaded.max_duration_s, model->max_duration_s);
  EXPECT_TRUE(loaded.layout()->find("qd.query.weight"));

  // Without --seconds each motion lasts its own predicted command; with it, the asked length,
  // the pose held still past a command planned shorter (here clamped to the longest trained).
  TextToMotion generator(loaded);
  const std::vector<std::string> sentences = {"a person walks forward", "someone waves"};
  const std::vector<GeneratedMotion> own = generator.generate(sentences, std::nullopt);
  ASSERT_EQ(own.size(), 2u);
  for (std::size_t i = 0; i < own.size(); ++i) {
    ASSERT_TRUE(own[i].duration);
    const DurationPlan& plan = *own[i].duration;
    EXPECT_GE(plan.planned_s, loaded.min_duration_s);
    EXPECT_LE(plan.planned_s, loaded.max_duration_s);
    EXPECT_EQ(own[i].motion.frame_count(),
              static_cast<int>(std::ceil(plan.planned_s * 12.5 - 1e-9)));
    EXPECT_TRUE(own[i].motion.positions().allFinite());
  }
  const double longer = loaded.max_duration_s + 3.0;
  const GeneratedMotion held_plan =
      generator.generate(std::vector<std::string>{"a person walks"}, longer).front();
  ASSERT_TRUE(held_plan.duration);
  EXPECT_TRUE(held_plan.duration->clamped);
  const Motion& held = held_plan.motion;
  const int planned = static_cast<int>(std::ceil(loaded.max_duration_s * 12.5 - 1e-9));
  ASSERT_GT(held.frame_count(), planned + 10);
  for (int f = planned + 1; f < held.frame_count(); ++f) {
    EXPECT_LT((held.positions().row(f) - held.positions().row(planned)).norm(), 1e-3)
        << "frame " << f;
  }
}

TEST_F(TrainerTest, TheSequenceModelRefusesJl2pOnlySettings) {
  TrainerConfig c = tiny_sequence_config(tiny_config());
  c.schedule = TrainingSchedule::kLinBaseline;
  EXPECT_THAT(input_error_of([&] { c.validate("config"); }), HasSubstr("schedule"));
  c = tiny_sequence_config(tiny_config());
  c.pad_last_window = true;
  EXPECT_THAT(input_error_of([&] { c.validate("config"); }), HasSubstr("pad_last_window"));
  const std::filesystem::path yaml = dir() / "bad_kind.yaml";
  std::ofstream(yaml) << "model: transformer\n";
  EXPECT_THAT(input_error_of([&] { TrainerConfig::load_yaml(yaml); }),
              HasSubstr("expected jl2p, sequence or plan"));
}

TEST_F(TrainerTest, AModelFileOfAnUnknownKindIsOneErrorNamingTheFile) {
  BinaryWriter writer;
  writer.put_string("transformer");
  const std::filesystem::path path = dir() / "unknown_kind.jl2pmodel";
  writer.write_file(path, kModelFileMagic, kModelFileVersion, Overwrite::kReplace);
  const std::string error = input_error_of([&] { TrainedModel::load(path); });
  EXPECT_THAT(error, HasSubstr("unknown_kind.jl2pmodel"));
  EXPECT_THAT(error, HasSubstr("model kind 'transformer' is unknown"));
  BinaryWriter newer;
  newer.put_string("jl2p");
  const std::filesystem::path future = dir() / "future.jl2pmodel";
  newer.write_file(future, kModelFileMagic, kModelFileVersion + 1, Overwrite::kReplace);
  EXPECT_THAT(input_error_of([&] { TrainedModel::load(future); }), HasSubstr("future.jl2pmodel"));
}

// Files written before the kind field (version 1, as the shipped JL2P model) load as JL2P.
TEST(ModelFile, AVersionOneFileIsAJl2pModel) {
  const TrainedModel shipped = TrainedModel::load(std::filesystem::path(JL2P_SOURCE_DIR) /
                                                  "models/jl2p_procedural.jl2pmodel");
  EXPECT_EQ(shipped.kind, ModelKind::kJl2p);
  EXPECT_TRUE(shipped.network);
  EXPECT_EQ(shipped.config().hidden_size, 192);
}

}  // namespace
}  // namespace jl2p::model
