#include "jl2p/data/dataset.hpp"

#include <cmath>
#include <limits>

#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p {
namespace {

constexpr const char* kMagic = "JL2PDSET";
// Version 2 added clause durations and performances, version 3 the clause's manner.
constexpr std::uint32_t kVersion = 3;

template <typename Enum>
Enum enum_from_byte(BinaryReader& reader, std::uint8_t value, int count, const char* what) {
  if (value >= count)
    reader.fail(std::string(what) + " value " + std::to_string(value) + " is out of range");
  return static_cast<Enum>(value);
}

void write_meaning(BinaryWriter& writer, const Meaning& meaning) {
  writer.put<std::uint64_t>(meaning.clauses.size());
  for (const Clause& c : meaning.clauses) {
    writer.put<std::uint8_t>(static_cast<std::uint8_t>(c.action));
    writer.put<std::uint8_t>(static_cast<std::uint8_t>(c.direction));
    writer.put<std::uint8_t>(static_cast<std::uint8_t>(c.speed));
    writer.put<std::uint8_t>(static_cast<std::uint8_t>(c.side));
    writer.put<std::uint8_t>(static_cast<std::uint8_t>(c.rotation));
    writer.put<std::int32_t>(c.count);
    writer.put<double>(c.angle_deg);
    writer.put<double>(c.duration_s);
    writer.put<std::uint8_t>(static_cast<std::uint8_t>(c.manner));
  }
}

Meaning read_meaning(BinaryReader& reader, const std::string& motion_id) {
  const auto clauses = reader.get<std::uint64_t>("clause count");
  if (clauses == 0 || clauses > 16)
    reader.fail("motion '" + motion_id + "': " + std::to_string(clauses) + " clauses");
  Meaning meaning;
  for (std::uint64_t c = 0; c < clauses; ++c) {
    Clause clause;
    clause.action = enum_from_byte<Action>(reader, reader.get<std::uint8_t>("clause action"),
                                           kActionCount, "action");
    clause.direction = enum_from_byte<Direction>(
        reader, reader.get<std::uint8_t>("clause direction"), kDirectionCount, "direction");
    clause.speed =
        enum_from_byte<Speed>(reader, reader.get<std::uint8_t>("clause speed"), 4, "speed");
    clause.side = enum_from_byte<Side>(reader, reader.get<std::uint8_t>("clause side"), 4, "side");
    clause.rotation = enum_from_byte<Rotation>(reader, reader.get<std::uint8_t>("clause rotation"),
                                               3, "rotation");
    clause.count = reader.get<std::int32_t>("clause count");
    clause.angle_deg = reader.get<double>("clause angle");
    if (reader.version() >= 2) clause.duration_s = reader.get<double>("clause duration");
    if (reader.version() >= 3) {
      clause.manner = enum_from_byte<Manner>(reader, reader.get<std::uint8_t>("clause manner"),
                                             kMannerCount, "manner");
    }
    if (clause.count < 0 || !std::isfinite(clause.angle_deg) ||
        !(clause.duration_s >= 0 && clause.duration_s <= kMaxClauseSeconds))
      reader.fail("motion '" + motion_id + "': bad clause count, angle or duration");
    meaning.clauses.push_back(clause);
  }
  return meaning;
}

// The clause frame spans of a performance, after its meaning: in order and within `motion`.
Performance read_performance(BinaryReader& reader, const DatasetMotion& motion) {
  Performance performance;
  performance.meaning = read_meaning(reader, motion.id);
  int previous_end = 0;
  for (std::size_t c = 0; c < performance.meaning.clauses.size(); ++c) {
    ClauseFrames span;
    span.begin = reader.get<std::int32_t>("clause first frame");
    span.end = reader.get<std::int32_t>("clause end frame");
    if (span.begin < previous_end || span.end <= span.begin ||
        static_cast<std::uint32_t>(span.end) > motion.frame_count)
      reader.fail("motion '" + motion.id + "': clause " + std::to_string(c) +
                  " frames out of order or past the motion");
    previous_end = span.end;
    performance.frames.push_back(span);
  }
  return performance;
}

// One motion record; `frames` counts the frames of the motions before it and is advanced past it.
DatasetMotion read_motion(BinaryReader& reader, std::uint64_t& frames) {
  DatasetMotion motion;
  motion.id = reader.get_string("motion id");
  motion.frame_count = reader.get<std::uint32_t>("motion frames");
  if (motion.frame_count == 0) reader.fail("motion '" + motion.id + "' has no frames");
  motion.first_frame = static_cast<std::uint32_t>(frames);
  frames += motion.frame_count;
  if (frames > std::numeric_limits<std::uint32_t>::max()) reader.fail("more than 2^32 frames");
  const auto has_meaning = reader.get<std::uint8_t>("motion has meaning");
  if (has_meaning > 1) reader.fail("motion '" + motion.id + "': bad meaning flag");
  if (has_meaning == 1) motion.meaning = read_meaning(reader, motion.id);
  const auto has_performance =
      reader.version() >= 2 ? reader.get<std::uint8_t>("motion has performance") : 0;
  if (has_performance > 1) reader.fail("motion '" + motion.id + "': bad performance flag");
  if (has_performance == 1) motion.performance = read_performance(reader, motion);
  return motion;
}

// Sentence `i`: its motion must be one of `split`'s and its tokens ids of its vocabulary.
DatasetSentence read_sentence(BinaryReader& reader, std::uint64_t i, const DatasetSplit& split) {
  DatasetSentence sentence;
  sentence.text = reader.get_string("sentence text");
  sentence.motion = reader.get<std::uint32_t>("sentence motion");
  if (sentence.motion >= split.motions.size())
    reader.fail("sentence " + std::to_string(i) + " refers to motion " +
                std::to_string(sentence.motion));
  sentence.start_s = reader.get<double>("sentence start");
  sentence.end_s = reader.get<double>("sentence end");
  if (!(sentence.start_s >= 0 && sentence.end_s >= sentence.start_s))
    reader.fail("sentence " + std::to_string(i) + ": bad time span");
  sentence.tokens = reader.get_array<std::int32_t>("sentence tokens");
  for (const auto token : sentence.tokens) {
    if (token < 0 || static_cast<std::size_t>(token) >= split.vocabulary.size())
      reader.fail("sentence " + std::to_string(i) + ": token id " + std::to_string(token) +
                  " outside the vocabulary");
  }
  return sentence;
}

}  // namespace

Eigen::Map<const DatasetSplit::FeatureRows> DatasetSplit::motion_features(
    std::size_t motion) const {
  const DatasetMotion& m = motions.at(motion);
  return Eigen::Map<const FeatureRows>(
      features.data() + static_cast<std::size_t>(m.first_frame) * kFeatureDim, m.frame_count,
      kFeatureDim);
}

std::uint32_t DatasetSplit::add_motion(std::string id, const FeatureMatrix& motion_features,
                                       std::optional<Meaning> meaning) {
  if (frame_count() + static_cast<std::size_t>(motion_features.rows()) >
      std::numeric_limits<std::uint32_t>::max()) {
    throw RuntimeError("dataset split " + name, "more than 2^32 frames");
  }
  DatasetMotion motion;
  motion.id = std::move(id);
  motion.first_frame = static_cast<std::uint32_t>(frame_count());
  motion.frame_count = static_cast<std::uint32_t>(motion_features.rows());
  motion.meaning = std::move(meaning);
  const Eigen::Matrix<float, Eigen::Dynamic, kFeatureDim, Eigen::RowMajor> rows =
      motion_features.cast<float>();
  features.insert(features.end(), rows.data(), rows.data() + rows.size());
  motions.push_back(std::move(motion));
  return static_cast<std::uint32_t>(motions.size() - 1);
}

void DatasetSplit::save(const std::filesystem::path& path, Overwrite overwrite) const {
  BinaryWriter writer;
  writer.put_string(name);
  writer.put<double>(fps);
  writer.put<double>(facing_sigma_frames);
  writer.put<std::uint32_t>(kFeatureDim);
  vocabulary.write(writer);
  writer.put<std::uint64_t>(motions.size());
  for (const DatasetMotion& motion : motions) {
    writer.put_string(motion.id);
    writer.put<std::uint32_t>(motion.frame_count);
    writer.put<std::uint8_t>(motion.meaning ? 1 : 0);
    if (motion.meaning) write_meaning(writer, *motion.meaning);
    writer.put<std::uint8_t>(motion.performance ? 1 : 0);
    if (motion.performance) {
      write_meaning(writer, motion.performance->meaning);
      for (const ClauseFrames& frames : motion.performance->frames) {
        writer.put<std::int32_t>(frames.begin);
        writer.put<std::int32_t>(frames.end);
      }
    }
  }
  writer.put_array<float>(features);
  writer.put<std::uint64_t>(sentences.size());
  for (const DatasetSentence& sentence : sentences) {
    writer.put_string(sentence.text);
    writer.put<std::uint32_t>(sentence.motion);
    writer.put<double>(sentence.start_s);
    writer.put<double>(sentence.end_s);
    writer.put_array<std::int32_t>(sentence.tokens);
  }
  writer.write_file(path, kMagic, kVersion, overwrite);
}

DatasetSplit DatasetSplit::load(const std::filesystem::path& path) {
  BinaryReader reader = BinaryReader::open(path, kMagic, kVersion);
  DatasetSplit split;
  split.name = reader.get_string("split name");
  split.fps = reader.get<double>("fps");
  if (!(split.fps >= 1.0 && split.fps <= 1000.0))
    reader.fail("frame rate " + format_brief(split.fps) + " is not 1 to 1000 frames per second");
  split.facing_sigma_frames = reader.get<double>("facing sigma");
  const auto dim = reader.get<std::uint32_t>("feature dimension");
  if (dim != kFeatureDim)
    reader.fail("features have " + std::to_string(dim) + " dimensions, this build uses 68");
  split.vocabulary = text::Vocabulary::read(reader);
  const auto motion_count = reader.get<std::uint64_t>("motion count");
  if (motion_count > reader.remaining()) reader.fail("motion count is larger than the file");
  std::uint64_t frames = 0;
  for (std::uint64_t i = 0; i < motion_count; ++i)
    split.motions.push_back(read_motion(reader, frames));
  split.features = reader.get_array<float>("features");
  if (split.features.size() != frames * kFeatureDim) {
    reader.fail("feature array has " + std::to_string(split.features.size()) +
                " values, the motions need " + std::to_string(frames * kFeatureDim));
  }
  for (std::size_t i = 0; i < split.features.size(); ++i) {
    if (!std::isfinite(split.features[i]))
      reader.fail("feature value " + std::to_string(i) + " is not a finite number");
  }
  const auto sentence_count = reader.get<std::uint64_t>("sentence count");
  if (sentence_count > reader.remaining()) reader.fail("sentence count is larger than the file");
  for (std::uint64_t i = 0; i < sentence_count; ++i)
    split.sentences.push_back(read_sentence(reader, i, split));
  reader.expect_end();
  return split;
}

}  // namespace jl2p
