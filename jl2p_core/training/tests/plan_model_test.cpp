// The plan model end to end on a small commands corpus: training (decoder, then parser, tables
// and refusal), the model file, what it understands and refuses, and motions as long as their
// plans.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "jl2p/corpus/corpus.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/training/trainer.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

using ::testing::HasSubstr;

// The test corpus: 1500 commands of seed 5, in `phrasing` (the same motions in every one).
void write_commands_corpus(const std::filesystem::path& dir, Phrasing phrasing,
                           std::uint64_t seed = 5, std::size_t count = 1500) {
  CorpusOptions options;
  options.synth.meanings = MeaningSet::kCommands;
  options.synth.phrasing = phrasing;
  options.synth.variation = Variation::kCanonical;
  write_synthetic_corpus(dir, count, seed, options, 2, Overwrite::kRefuse);
}

TrainerConfig tiny_plan_config() {
  TrainerConfig c;
  c.model = ModelKind::kPlan;
  c.hidden_size = 24;
  c.batch_size = 32;
  c.window = 32;
  c.stages = {8, 32};
  c.max_stage_epochs = 1;
  c.max_epochs = 3;
  c.parser_epochs = 40;
  c.parser_lr_decay = 1;  // a small corpus's epochs are short
  c.parser_hidden_size = 48;
  c.parser_embedding_dim = 16;
  c.parser_slot_size = 48;
  return c;
}

class PlanModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    write_commands_corpus(*dir_ / "corpus", Phrasing::kCommand);
    Trainer trainer(tiny_plan_config(), *dir_ / "corpus");
    model_ = new TrainedModel(*trainer.run({}, {}, nullptr));
    model_->save(*dir_ / "plan.jl2pmodel", Overwrite::kRefuse);
  }
  static void TearDownTestSuite() {
    delete model_;
    delete dir_;
  }
  static testing::TempDir* dir_;
  static TrainedModel* model_;
};
testing::TempDir* PlanModelTest::dir_ = nullptr;
TrainedModel* PlanModelTest::model_ = nullptr;

TEST_F(PlanModelTest, TheFileReadsBackTheSameModel) {
  const TrainedModel back = TrainedModel::load(*dir_ / "plan.jl2pmodel");
  EXPECT_EQ(back.kind, ModelKind::kPlan);
  EXPECT_EQ(back.vocabulary.words(), model_->vocabulary.words());
  EXPECT_EQ(back.action_keys, model_->action_keys);
  EXPECT_FALSE(back.action_keys.empty());
  EXPECT_EQ(back.refusal_confidence, model_->refusal_confidence);
  EXPECT_TRUE(back.weights.flat() == model_->weights.flat());
  EXPECT_TRUE(back.parser_weights.flat() == model_->parser_weights.flat());
  const std::vector<std::string> sentence = {"walk forward for 3 seconds"};
  EXPECT_EQ(describe_plan(understand_commands(back, sentence).front().plan),
            describe_plan(understand_commands(*model_, sentence).front().plan));
}

// The motions that begin low (their first clause stands up from a seat, the knees or the floor)
// give a start pose each, their root (feature 0, z-normalised) under the standing one's and
// lowest lying, then kneeling.
TEST_F(PlanModelTest, ItRecordsAStartPoseForEachLowPosture) {
  ASSERT_EQ(model_->low_start_poses.size(), 3u);
  const float standing = model_->start_pose(0);
  const float seated = model_->low_start_poses.at(Posture::kSeated)(0);
  const float kneeling = model_->low_start_poses.at(Posture::kKneeling)(0);
  const float lying = model_->low_start_poses.at(Posture::kLying)(0);
  EXPECT_LT(seated, standing);
  EXPECT_LT(kneeling, standing);
  EXPECT_LT(lying, kneeling);
  EXPECT_LT(lying, seated);
  const TrainedModel back = TrainedModel::load(*dir_ / "plan.jl2pmodel");
  EXPECT_EQ(back.low_start_poses.size(), 3u);
  EXPECT_EQ(&back.start_pose_for(parse_description("stand_up from=floor", "test")),
            &back.low_start_poses.at(Posture::kLying));
}

// A parser seed of its own trains another parser of the same words onto the same decoder; the
// training record names it. Unset, the parser takes the config's seed: the same parser again.
TEST_F(PlanModelTest, AParserSeedOfItsOwnTrainsAnotherParserOntoTheKeptDecoder) {
  const auto parser_of = [](std::optional<std::uint64_t> parser_seed) {
    TrainerConfig c = tiny_plan_config();
    c.parser_seed = parser_seed;
    Trainer trainer(c, *dir_ / "corpus");
    trainer.keep_decoder(*model_, "plan.jl2pmodel");
    return *trainer.run({}, {}, nullptr);
  };
  const TrainedModel same = parser_of(std::nullopt);
  EXPECT_TRUE(same.parser_weights.flat() == model_->parser_weights.flat());
  const TrainedModel other = parser_of(tiny_plan_config().seed + 1);
  EXPECT_TRUE(other.weights.flat() == model_->weights.flat());
  EXPECT_EQ(other.vocabulary.words(), model_->vocabulary.words());
  EXPECT_FALSE(other.parser_weights.flat() == model_->parser_weights.flat());
  EXPECT_EQ(nlohmann::json::parse(other.training_json).at("parser_seed").get<std::uint64_t>(),
            tiny_plan_config().seed + 1);
  EXPECT_FALSE(nlohmann::json::parse(same.training_json).contains("parser_seed"));
  // The record keeps the share of the validation sentences the parser read exactly (a tiny
  // parser of a tiny corpus: some).
  const double exact =
      nlohmann::json::parse(other.training_json).at("parser_validation_exact").get<double>();
  EXPECT_GT(exact, 0.0);
  EXPECT_LE(exact, 1.0);
}

// The decoder reads no word: a corpus of the same motions in other words (KIT-ML style here)
// trains a new parser onto the kept decoder, whose weights stay bit for bit, and the training
// record says where the decoder came from and keeps its own record.
TEST_F(PlanModelTest, AKeptDecoderStaysBitForBitAndOnlyTheParserTrains) {
  write_commands_corpus(*dir_ / "corpus-kit", Phrasing::kKit);
  Trainer trainer(tiny_plan_config(), *dir_ / "corpus-kit");
  trainer.keep_decoder(*model_, "plan.jl2pmodel");
  const std::optional<TrainedModel> kept = trainer.run({}, {}, nullptr);
  ASSERT_TRUE(kept.has_value());
  EXPECT_TRUE(trainer.history().empty());  // no decoder epoch
  EXPECT_TRUE(kept->weights.flat() == model_->weights.flat());
  // A new parser: the KIT-ML words make another vocabulary, so other embedding rows too.
  EXPECT_NE(kept->vocabulary.words(), model_->vocabulary.words());
  EXPECT_NE(kept->parser_weights.flat().size(), model_->parser_weights.flat().size());
  const nlohmann::json info = nlohmann::json::parse(kept->training_json);
  EXPECT_EQ(info.at("decoder_from").get<std::string>(), "plan.jl2pmodel");
  EXPECT_EQ(info.at("decoder"), nlohmann::json::parse(model_->training_json));
  const std::vector<std::string> kit = {"A person waves with the right hand three times."};
  const CommandUnderstanding u = understand_commands(*kept, kit).front();
  EXPECT_FALSE(u.refused()) << u.refusal;
  EXPECT_EQ(describe_plan(u.plan).rfind("wave right hand, 3 times", 0), 0u)
      << describe_plan(u.plan);
}

// A decoder is kept only for a plan run of its sizes on the motions it was trained on.
TEST_F(PlanModelTest, ADecoderOfOtherMotionsOrOtherSizesIsNotKept) {
  write_commands_corpus(*dir_ / "corpus-seed-6", Phrasing::kCommand, 6, 300);
  Trainer other_motions(tiny_plan_config(), *dir_ / "corpus-seed-6");
  EXPECT_THAT(
      testing::input_error_of([&] { other_motions.keep_decoder(*model_, "plan.jl2pmodel"); }),
      HasSubstr("plan.jl2pmodel: its decoder was trained on other motions"));
  TrainerConfig wider = tiny_plan_config();
  wider.hidden_size = 32;
  Trainer other_size(wider, *dir_ / "corpus");
  EXPECT_THAT(testing::input_error_of([&] { other_size.keep_decoder(*model_, "plan.jl2pmodel"); }),
              HasSubstr("its decoder has hidden size 24, the config 32"));
  TrainerConfig sequence = tiny_plan_config();
  sequence.model = ModelKind::kSequence;
  Trainer not_plan(sequence, *dir_ / "corpus");
  EXPECT_THAT(testing::input_error_of([&] { not_plan.keep_decoder(*model_, "plan.jl2pmodel"); }),
              HasSubstr("only a plan run keeps a decoder"));
}

// "stand" is as often standing still and "up" raising the arms, but "stand up" is standing up:
// the pair names the action, the words alone do not.
TEST_F(PlanModelTest, APairOfWordsNamesAnActionWhereNeitherAloneDoes) {
  const std::vector<std::string>& keys = model_->action_keys;
  const auto named = [&keys](const std::string& key) {
    return std::binary_search(keys.begin(), keys.end(), key);
  };
  ASSERT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  EXPECT_TRUE(named("stand up"));
  EXPECT_FALSE(named("stand"));
  EXPECT_FALSE(named("up"));
  EXPECT_TRUE(named("wave"));
}

TEST_F(PlanModelTest, NonsenseIsRefusedAndNamesTheUnknownWords) {
  const std::vector<std::string> sentences = {"zzz qqq xyzzy", "then then then", "please"};
  for (const CommandUnderstanding& u : understand_commands(*model_, sentences)) {
    EXPECT_TRUE(u.refused()) << describe_plan(u.plan);
    EXPECT_NE(u.refusal.find("jl2p can: stand, walk"), std::string::npos) << u.refusal;
  }
  const CommandUnderstanding u = understand_commands(*model_, sentences).front();
  EXPECT_NE(u.refusal.find("words not understood: zzz, qqq, xyzzy"), std::string::npos)
      << u.refusal;
  // Bad sentences are errors, not refusals.
  const std::vector<std::string> empty = {"  ,. "};
  EXPECT_THROW(understand_commands(*model_, empty), InputError);
}

TEST_F(PlanModelTest, MotionsLastAsLongAsTheirPlansAndAStatedDurationSetsTheClause) {
  TextToMotion generator(*model_);
  const std::vector<std::string> sentences = {"walk forward for 6 seconds"};
  const std::vector<Motion> motions = motions_of(generator.generate(sentences, std::nullopt));
  ASSERT_EQ(generator.understandings().size(), 1u);
  const MotionPlan& plan = generator.understandings()[0].plan;
  ASSERT_EQ(plan.clauses.size(), 1u);
  EXPECT_EQ(plan.clauses[0].clause.action, Action::kWalk);
  EXPECT_GT(plan.clauses[0].end_s - plan.clauses[0].start_s, 6.0);
  EXPECT_NEAR(motions[0].frame_count() / motions[0].fps(), plan.duration_s, 1 / motions[0].fps());
  // --seconds scales the whole plan.
  const std::vector<Motion> scaled = motions_of(generator.generate(sentences, 12.0));
  EXPECT_NEAR(scaled[0].frame_count() / scaled[0].fps(), 12.0, 1 / scaled[0].fps());
  const std::string json = plans_json(generator.understandings(), sentences);
  EXPECT_NE(json.find("\"format\": \"jl2p-plan\""), std::string::npos);
  EXPECT_NE(json.find("\"action\": \"walk\""), std::string::npos);
}

// Mirroring: every training motion gets a mirror image, except in a corpus that holds
// combinations out, where none shows one (hop right, kick left are mirrors of trained ones).
TEST(PlanMirroring, MirrorsEveryMotionAndNoHeldOutCombination) {
  testing::TempDir dir;
  CorpusOptions options;
  options.synth.meanings = MeaningSet::kCommands;
  options.synth.phrasing = Phrasing::kCommand;
  write_synthetic_corpus(dir / "held", 800, 6, options, 2, Overwrite::kRefuse);
  options.synth.all_combinations = true;
  write_synthetic_corpus(dir / "all", 800, 6, options, 2, Overwrite::kRefuse);
  TrainerConfig c;
  c.model = ModelKind::kPlan;
  c.mirror = true;
  c.hidden_size = 8;
  c.batch_size = 64;
  c.window = 16;
  c.stages = {16};
  c.max_epochs = 1;
  c.parser_epochs = 1;
  c.parser_hidden_size = 8;
  c.parser_embedding_dim = 8;
  c.parser_slot_size = 8;
  const auto images = [&](const char* corpus) {
    Trainer trainer(c, dir / corpus);
    const std::optional<TrainedModel> model = trainer.run({}, {}, nullptr);
    const nlohmann::json info = nlohmann::json::parse(model->training_json);
    return std::pair<int, int>(info.at("mirror_images").get<int>(),
                               info.at("train_samples").get<int>());
  };
  const auto [all_images, all_motions] = images("all");
  EXPECT_EQ(all_images, all_motions);
  const auto [held_images, held_motions] = images("held");
  EXPECT_LT(held_images, held_motions);
  EXPECT_GT(held_images, 0.8 * held_motions);
  c.model = ModelKind::kJl2p;
  EXPECT_THROW(c.validate("test"), InputError);
}

}  // namespace
}  // namespace jl2p::model
