#include "run_test_model.hpp"

#include <random>

#include "jl2p/corpus/procedural.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/text/tokenizer.hpp"

namespace jl2p::run {

void write_untrained_model(const std::filesystem::path& path, long hidden_size,
                           std::uint64_t seed) {
  const std::vector<std::string> sentences = {
      "a person walks forward", "a person waves with the right hand", "someone turns left slowly",
      "a man jumps twice", "a person walks forward, then waves with the right hand"};
  std::vector<std::vector<std::string>> tokens;
  for (const auto& s : sentences) tokens.push_back(text::tokenize(s));

  model::Jl2pConfig config;
  model::TrainedModel m;
  m.vocabulary = text::Vocabulary::build(tokens);
  config.vocabulary_size = static_cast<model::Index>(m.vocabulary.size());
  config.embedding_dim = 32;
  config.hidden_size = hidden_size;
  config.feature_dim = kFeatureDim;
  m.network = std::make_shared<const model::Jl2pModel>(config);
  m.weights = m.network->initial_parameters<float>(seed);

  // Mean: a standing subject's features. Spread: 20 mm on joint positions, 5 mm/frame on the
  // root velocity, 0.02 rad/frame on the yaw velocity, 0.1 on the contacts.
  std::mt19937_64 rng(seed);
  const ProceduralMotion standing =
      animate(Meaning{{Clause{}}}, make_body(1750, rng), 12.5, rng);  // stand
  const FeatureMatrix features = motion_to_features(standing.motion);
  const Eigen::Matrix<double, 1, kFeatureDim> mean = features.colwise().mean();
  Eigen::Matrix<double, 1, kFeatureDim> variance =
      Eigen::Matrix<double, 1, kFeatureDim>::Constant(400.0);
  variance[kFeatureVelocityX] = variance[kFeatureVelocityZ] = 25.0;
  variance[kFeatureYawVelocity] = 4e-4;
  for (int c = 0; c < 4; ++c) variance[kFeatureContacts + c] = 0.01;
  m.normaliser = FeatureNormaliser(mean, variance);
  m.fps = 12.5;
  m.window = 16;
  m.start_pose = Eigen::VectorXf::Zero(kFeatureDim);
  m.training_json = R"({"untrained": true, "note": "random initial weights, for tests"})";
  m.save(path, Overwrite::kReplace);
}

}  // namespace jl2p::run
