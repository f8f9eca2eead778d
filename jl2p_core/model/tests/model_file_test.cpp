// The model file and the clause factors: a plan model records the factors' class counts and
// reads back; one made for other factors (a version 2 plan model of 14 actions, or a
// file whose counts differ) is one error naming the file and what differs; the JL2P and
// sequence models, which know no action, still load.
#include "jl2p/model/model_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p::model {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kShipped = std::filesystem::path(JL2P_SOURCE_DIR) / "models";

std::string load_error(const std::filesystem::path& path) {
  try {
    TrainedModel::load(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A plan model of fresh weights: a vocabulary of 5 keys, tiny networks.
TrainedModel tiny_plan_model() {
  TrainedModel model;
  model.kind = ModelKind::kPlan;
  model.plan_config.vocabulary_size = 5;
  model.plan_config.embedding_dim = 4;
  model.plan_config.hidden_size = 6;
  model.plan_config.sentence_layers = 1;
  model.plan = std::make_shared<const PlanDecoder>(
      PlanDecoderConfig{.hidden_size = 6, .feature_dim = kFeatureDim});
  model.weights = model.plan->initial_parameters<float>(1);
  model.parser = std::make_shared<const CommandParser>(CommandParserConfig{
      .vocabulary_size = 5, .embedding_dim = 4, .hidden_size = 3, .slot_size = 5});
  model.parser_weights = model.parser->initial_parameters<float>(2);
  model.refusal_confidence = 0.25;
  model.action_keys = {"clap", "nod"};
  model.vocabulary = text::Vocabulary::from_words({"<pad>", "<unk>", "clap", "nod", "3"}, "test");
  model.start_pose = Eigen::VectorXf::Zero(kFeatureDim);
  return model;
}

TEST(ModelFile, APlanModelRecordsItsClauseFactorsAndReadsBack) {
  testing::TempDir dir;
  const TrainedModel model = tiny_plan_model();
  model.save(dir / "plan.jl2pmodel", Overwrite::kRefuse);
  const TrainedModel back = TrainedModel::load(dir / "plan.jl2pmodel");
  EXPECT_EQ(back.kind, ModelKind::kPlan);
  EXPECT_EQ(back.action_keys, model.action_keys);
  EXPECT_EQ(back.refusal_confidence, 0.25);
  EXPECT_TRUE(back.weights.flat() == model.weights.flat());
  EXPECT_TRUE(back.parser_weights.flat() == model.parser_weights.flat());
  EXPECT_EQ(back.parser->layout()->total_size(), model.parser->layout()->total_size());
}

// `path`'s bytes with the header's format version replaced (the checksum made anew).
void rewrite_version(const std::filesystem::path& path, std::uint32_t version) {
  std::string bytes = read_file(path);
  std::memcpy(bytes.data() + 8, &version, sizeof version);  // after the 8-byte magic
  const std::uint32_t crc = crc32_of(std::string_view(bytes).substr(kBinaryHeaderSize));
  std::memcpy(bytes.data() + 20, &crc, sizeof crc);
  write_file_atomically(path, Overwrite::kReplace, [&](std::ostream& out) { out << bytes; });
}

// A plan model of the format before issue 30 (the shipped one of 2026-12-23: 14 actions).
TEST(ModelFile, AVersionTwoPlanModelIsOneErrorSayingWhatDiffersAndHowToRetrain) {
  testing::TempDir dir;
  tiny_plan_model().save(dir / "plan_procedural.jl2pmodel", Overwrite::kRefuse);
  rewrite_version(dir / "plan_procedural.jl2pmodel", 2);
  const std::string error = load_error(dir / "plan_procedural.jl2pmodel");
  EXPECT_THAT(error, HasSubstr("plan_procedural.jl2pmodel: a plan model of format version 2, "
                               "for 14 actions, 6 directions and no manner; this jl2p knows 28 "
                               "actions, 9 directions and 8 manners: retrain it"));
  EXPECT_THAT(error, HasSubstr("scripts/train-shipped-model.sh BUILD plan"));
}

// A plan model records the version of the decoder's conditions it was trained with
// (kPlanConditioning); one of another version is refused, so that a change to what a plan's
// conditions are never meets a decoder trained on the old ones. The shipped plan model, of
// format 3, which recorded none, was trained with version 2.
TEST(ModelFile, APlanModelOfOtherDecoderConditionsIsOneErrorSayingToRetrain) {
  testing::TempDir dir;
  TrainedModel model = tiny_plan_model();
  model.save(dir / "now.jl2pmodel", Overwrite::kRefuse);
  EXPECT_EQ(TrainedModel::load(dir / "now.jl2pmodel").plan_conditioning, kPlanConditioning);
  model.plan_conditioning = kPlanConditioning - 1;
  model.save(dir / "older.jl2pmodel", Overwrite::kRefuse);
  std::string error = load_error(dir / "older.jl2pmodel");
  EXPECT_THAT(error, HasSubstr("older.jl2pmodel: a plan model trained with decoder conditions of "
                               "version 1; this jl2p's are version 2 (a kneel followed by a stand "
                               "up, and that stand up, are conditioned as from the knees): "
                               "retrain it"));
  EXPECT_THAT(error, HasSubstr("scripts/train-shipped-model.sh BUILD plan"));
  model.plan_conditioning = kPlanConditioning + 1;
  model.save(dir / "newer.jl2pmodel", Overwrite::kRefuse);
  error = load_error(dir / "newer.jl2pmodel");
  EXPECT_THAT(error, HasSubstr("newer.jl2pmodel: a plan model trained with decoder conditions of "
                               "version 3, newer than this jl2p's 2"));
  const TrainedModel shipped = TrainedModel::load(kShipped / "plan_procedural.jl2pmodel");
  EXPECT_EQ(shipped.plan_conditioning, 2u);
}

// A plan that begins by standing up starts from the seated, kneeling or lying start pose the
// model recorded.
TEST(ModelFile, APlanModelKeepsItsSeatedAndKneelingStartPoses) {
  testing::TempDir dir;
  TrainedModel model = tiny_plan_model();
  model.low_start_poses[Posture::kSeated] = Eigen::VectorXf::Constant(kFeatureDim, -0.5f);
  model.low_start_poses[Posture::kKneeling] = Eigen::VectorXf::Constant(kFeatureDim, -0.9f);
  model.save(dir / "seated.jl2pmodel", Overwrite::kRefuse);
  const TrainedModel back = TrainedModel::load(dir / "seated.jl2pmodel");
  ASSERT_EQ(back.low_start_poses.size(), 2u);
  EXPECT_TRUE(back.low_start_poses.at(Posture::kSeated)
                  .isApprox(model.low_start_poses.at(Posture::kSeated)));
  EXPECT_TRUE(back.low_start_poses.at(Posture::kKneeling)
                  .isApprox(model.low_start_poses.at(Posture::kKneeling)));
  EXPECT_EQ(&back.start_pose_for(parse_description("stand_up; walk", "test")),
            &back.low_start_poses.at(Posture::kSeated));
  EXPECT_EQ(&back.start_pose_for(parse_description("stand_up from=knees; walk", "test")),
            &back.low_start_poses.at(Posture::kKneeling));
  EXPECT_EQ(&back.start_pose_for(parse_description("kneel; stand_up", "test")), &back.start_pose);
  // Lying too, and a value that is not finite is one error naming the pose.
  model.low_start_poses[Posture::kLying] = Eigen::VectorXf::Constant(kFeatureDim, -1.2f);
  model.save(dir / "lying.jl2pmodel", Overwrite::kRefuse);
  const TrainedModel lying = TrainedModel::load(dir / "lying.jl2pmodel");
  ASSERT_EQ(lying.low_start_poses.size(), 3u);
  EXPECT_EQ(&lying.start_pose_for(parse_description("stand_up from=floor", "test")),
            &lying.low_start_poses.at(Posture::kLying));
  EXPECT_TRUE(lying.low_start_poses.at(Posture::kLying)
                  .isApprox(model.low_start_poses.at(Posture::kLying)));
  model.low_start_poses[Posture::kLying](3) = std::numeric_limits<float>::quiet_NaN();
  model.save(dir / "nan.jl2pmodel", Overwrite::kRefuse);
  try {
    (void)TrainedModel::load(dir / "nan.jl2pmodel");
    ADD_FAILURE() << "a start pose that is not finite was read";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("lying start pose has a value that is not finite"));
  }
  EXPECT_EQ(&back.start_pose_for(parse_description("sit; stand_up", "test")), &back.start_pose);
  // None recorded (no motion of the corpus began seated): the standing one.
  const TrainedModel none = tiny_plan_model();
  EXPECT_EQ(&none.start_pose_for(parse_description("stand_up", "test")), &none.start_pose);
}

// The file of `model` with its recorded action count replaced by `actions` (the checksum
// made anew, so that only the count differs).
void write_with_action_count(const TrainedModel& model, const std::filesystem::path& path,
                             std::uint32_t actions) {
  model.save(path, Overwrite::kRefuse);
  std::string bytes = read_file(path);
  std::array<std::uint32_t, kClauseFactorCount + 1> layout{};
  layout[0] = kClauseFactorCount;
  for (std::size_t f = 0; f < kClauseFactorCount; ++f)
    layout[f + 1] = static_cast<std::uint32_t>(kFactorClasses[f]);
  const std::string recorded(reinterpret_cast<const char*>(layout.data()), sizeof layout);
  const std::size_t at = bytes.find(recorded, kBinaryHeaderSize);
  ASSERT_NE(at, std::string::npos) << "the factor counts are not in the file";
  std::memcpy(bytes.data() + at + sizeof(std::uint32_t), &actions, sizeof actions);
  const std::uint32_t crc = crc32_of(std::string_view(bytes).substr(kBinaryHeaderSize));
  std::memcpy(bytes.data() + 20, &crc, sizeof crc);
  write_file_atomically(path, Overwrite::kReplace, [&](std::ostream& out) { out << bytes; });
}

TEST(ModelFile, APlanModelOfAnotherActionCountIsOneErrorNamingTheCounts) {
  testing::TempDir dir;
  write_with_action_count(tiny_plan_model(), dir / "other.jl2pmodel", 27);
  EXPECT_THAT(load_error(dir / "other.jl2pmodel"),
              HasSubstr("other.jl2pmodel: a plan model for 27 actions; this jl2p knows 28 "
                        "actions: retrain it"));
}

// The JL2P (version 1) and sequence (version 2) models know no action: they load as before.
TEST(ModelFile, TheShippedJl2pAndSequenceModelsStillLoad) {
  const TrainedModel jl2p = TrainedModel::load(kShipped / "jl2p_procedural.jl2pmodel");
  EXPECT_EQ(jl2p.kind, ModelKind::kJl2p);
  const TrainedModel sequence = TrainedModel::load(kShipped / "sequence_procedural.jl2pmodel");
  EXPECT_EQ(sequence.kind, ModelKind::kSequence);
  EXPECT_GT(sequence.max_duration_s, sequence.min_duration_s);
}

}  // namespace
}  // namespace jl2p::model
