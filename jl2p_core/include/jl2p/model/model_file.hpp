// A trained JL2P model as one file: what `jl2p train` writes and `jl2p generate`, `jl2p eval`,
// `jl2p run` and the ROS node read.
//
// File: BinaryWriter container (util/binary_file.hpp), magic "JL2PMODL", version 1; payload,
// little-endian, in this order:
//   config     u64 vocabulary_size, u64 embedding_dim, u64 hidden_size, u32 sentence_layers,
//              u64 feature_dim (68), u8 train_embedding
//   motion     f64 fps (frames per second of the features), u64 window (frames per decoded
//              window, the T of training), f64 facing_sigma_frames
//   start pose f32 array (feature_dim): the z-normalised first frame generation starts from
//              (the mean first frame of the training windows)
//   vocabulary text::Vocabulary::write (u64 count + strings; 0 "<pad>", 1 "<unk>")
//   normaliser FeatureNormaliser::write (u32 dim, f64 means, f64 variances)
//   training   string: JSON describing how it was made (data, config, command, epochs, losses)
//   weights    nn::write_parameters (u64 tensor count; per tensor: name, u64 rows, u64 cols,
//              f32 array column-major; see parameter_io.hpp)
// A truncated or corrupted file, a newer version, or weights that do not fit the config is one
// InputError naming the file.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>

#include "jl2p/model/jl2p_model.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/motion/normaliser.hpp"
#include "jl2p/text/vocabulary.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p::model {

inline constexpr std::string_view kModelFileMagic = "JL2PMODL";
inline constexpr std::uint32_t kModelFileVersion = 1;

struct TrainedModel {
  std::shared_ptr<const Jl2pModel> network;  // structure from the config
  ParameterBuffer<float> weights;            // of network->layout()
  text::Vocabulary vocabulary;
  FeatureNormaliser normaliser;
  double fps = 12.5;                 // frame rate of generated features
  Index window = 16;                 // frames per decoded window
  double facing_sigma_frames = 0;    // the features' facing smoothing (provenance)
  Eigen::VectorXf start_pose;        // feature_dim, z-normalised
  std::string training_json = "{}";  // provenance

  const Jl2pConfig& config() const { return network->config(); }

  void save(const std::filesystem::path& path, Overwrite overwrite) const;
  static TrainedModel load(const std::filesystem::path& path);
};

}  // namespace jl2p::model
