// The dataset files the trainer reads: one versioned, checksummed binary file per split.
//
// A split holds motions as JL2P feature frames (float32, frames x 68, see features.hpp) at
// one frame rate, the sentences describing them as token ids of a vocabulary built on the
// training split (jl2p/text), and, for synthetic data, each motion's structured meaning.
//
// File: BinaryWriter container, magic "JL2PDSET", version 2; payload in this order:
//   string split name, f64 fps, f64 facing sigma (frames), u32 feature dim (68),
//   the vocabulary (text::Vocabulary::write: u64 count + strings; 0 <pad>, 1 <unk>),
//   u64 motion count; per motion: string id, u32 frames, u8 has meaning, [meaning],
//     u8 has performance, [meaning, per clause i32 first frame, i32 end frame]; a meaning is
//     u64 clauses, per clause u8 action, direction, speed, side, rotation, i32 count,
//     f64 angle_deg, f64 duration_s,
//   f32 array of every motion's frames in order (sum of frames x 68),
//   u64 sentence count; per sentence: string text, u32 motion index, f64 start_s, f64 end_s,
//     i32 array of token ids.
// Version 1 files (no performance, no durations) still load.
// Loading checks every count, index, enum and value; a damaged file is one InputError.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/data/meaning.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/text/vocabulary.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p {

struct DatasetMotion {
  std::string id;
  std::uint32_t first_frame = 0;  // row of its first frame in DatasetSplit::features
  std::uint32_t frame_count = 0;
  std::optional<Meaning> meaning;          // what its sentence states (synthetic motions)
  std::optional<Performance> performance;  // what it does (synthetic motions, version 2 files)
};

struct DatasetSentence {
  std::string text;
  std::uint32_t motion = 0;  // index into DatasetSplit::motions
  double start_s = 0, end_s = 0;
  std::vector<std::int32_t> tokens;  // ids in DatasetSplit::vocabulary (text::tokenize + lookup)
};

struct DatasetSplit {
  using FeatureRows = Eigen::Matrix<float, Eigen::Dynamic, kFeatureDim, Eigen::RowMajor>;

  std::string name;
  double fps = 12.5;
  double facing_sigma_frames = 0;
  text::Vocabulary vocabulary;  // built on the training split's sentences
  std::vector<DatasetMotion> motions;
  std::vector<float> features;  // every motion's frames, row-major frames x 68
  std::vector<DatasetSentence> sentences;

  std::size_t frame_count() const { return features.size() / kFeatureDim; }
  // Frames x 68 of one motion, a view into `features`.
  Eigen::Map<const FeatureRows> motion_features(std::size_t motion) const;
  // Appends a motion's features (converted to float32); returns its index.
  std::uint32_t add_motion(std::string id, const FeatureMatrix& features,
                           std::optional<Meaning> meaning);

  void save(const std::filesystem::path& path, Overwrite overwrite) const;
  static DatasetSplit load(const std::filesystem::path& path);
};

}  // namespace jl2p
