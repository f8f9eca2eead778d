#include "jl2p/model/text_to_motion.hpp"

#include <cmath>
#include <string>

#include "jl2p/text/tokenizer.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {

SentenceTokens encode_sentence(const TrainedModel& model, std::string_view sentence, const std::string& where) {
  const std::vector<std::string> words = text::tokenize(sentence, where);  // 1..kMaxWords words
  SentenceTokens tokens;
  tokens.ids = model.vocabulary.encode(words);
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (tokens.ids[i] == text::Vocabulary::kUnk) tokens.unknown_words.push_back(words[i]);
  }
  return tokens;
}

std::vector<Matrix<float>> TextToMotion::generate_features(std::span<const Sentence> sentences, Index frames) {
  const Index count = static_cast<Index>(sentences.size());
  const Matrix<float> first_frames = model_->start_pose.replicate(1, count);
  return model::generate<float>(*model_->network, model_->weights, sentences, first_frames, frames, model_->window,
                                workspace_);
}

std::vector<Motion> TextToMotion::generate(std::span<const std::string> sentences, double seconds) {
  if (!(seconds > 0 && seconds <= 600)) {
    throw InputError("--seconds", "the duration must be in (0, 600] seconds, got " + std::to_string(seconds));
  }
  if (sentences.empty()) throw InputError("sentence", "no sentence given");
  std::vector<Sentence> ids;
  ids.reserve(sentences.size());
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    ids.push_back(encode_sentence(*model_, sentences[i], "sentence " + std::to_string(i + 1)).ids);
  }
  const auto frames = std::max<Index>(1, static_cast<Index>(std::ceil(seconds * model_->fps - 1e-9)));
  std::vector<Motion> motions;
  for (const Matrix<float>& features : generate_features(ids, frames)) {
    motions.push_back(motion_from_model_features(*model_, features));
  }
  return motions;
}

Motion motion_from_model_features(const TrainedModel& model, const Matrix<float>& features) {
  if (features.rows() != kFeatureDim || features.cols() < 1) {
    throw InputError("generated features", "expected 68 x frames, got " + std::to_string(features.rows()) + " x " +
                                               std::to_string(features.cols()));
  }
  const FeatureMatrix normalised = features.transpose().cast<double>();
  return features_to_motion(model.normaliser.denormalise(normalised), model.fps);
}

}  // namespace jl2p::model
