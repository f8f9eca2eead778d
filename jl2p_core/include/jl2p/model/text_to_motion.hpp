// Sentences in, motions out: the whole inference path of a trained model.
//
//   text -> tokens (text::tokenize, vocabulary lookup with base-form fallback, <unk> last)
//        -> model::generate (windows chained past T) -> de-normalise -> features_to_motion
//        -> Motion (21 joints, mm, y up, frame 0 at the origin facing +Z, at the model's fps)
#pragma once

#include <span>
#include <string>
#include <vector>

#include "jl2p/model/generate.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/motion/motion.hpp"

namespace jl2p::model {

struct SentenceTokens {
  Sentence ids;
  std::vector<std::string> unknown_words;  // words that fell back to <unk>
};

// Tokenises one sentence for the model. InputError naming `where` for an empty sentence (no
// words) or one longer than text::kMaxWords words.
SentenceTokens encode_sentence(const TrainedModel& model, std::string_view sentence,
                               const std::string& where);

class TextToMotion {
 public:
  explicit TextToMotion(const TrainedModel& model) : model_(&model) {}

  // One motion per sentence, seconds * fps frames (rounded up, at least one), starting from the
  // model's start pose. InputError for a bad sentence (naming "sentence N") or
  // seconds not in (0, 600].
  std::vector<Motion> generate(std::span<const std::string> sentences, double seconds);
  // The z-normalised features of the same (F x frames per sentence), for tests and evaluation.
  std::vector<Matrix<float>> generate_features(std::span<const Sentence> sentences, Index frames);

 private:
  const TrainedModel* model_;
  GenerationWorkspace<float> workspace_;
};

// Normalised features (F x frames, as the model outputs them) -> Motion at `fps`.
Motion motion_from_model_features(const TrainedModel& model, const Matrix<float>& features);

}  // namespace jl2p::model
