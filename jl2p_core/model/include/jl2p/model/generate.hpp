// Sentence -> motion features with a trained JL2P model (inference only, no caches kept).
#pragma once

#include <span>
#include <vector>

#include "jl2p/model/jl2p_model.hpp"

namespace jl2p::model {

// Scratch space of the generator, reused between calls (one per thread).
template <typename Scalar>
struct GenerationWorkspace {
  SentenceEncoderCache<Scalar> sentence;
  Matrix<Scalar> gates, hidden_n, h, h_next, x, gh;
};

// Generates `frames` frames for each sentence, in windows of `window` frames decoded one after
// another as the authors do: the first window starts from first_frames (F x sentences, e.g. the
// dataset's first frame or the normalised mean pose 0), each later window from the previous
// window's last output, with the decoder state reset to the sentence's z every window.
// Returns one (F x frames) matrix per sentence, column k = frame k (z-normalised features, the
// space the model was trained in). InputError on empty sentences, unknown token ids, frames or
// window < 1, or a first-frame matrix of the wrong shape.
template <typename Scalar>
std::vector<Matrix<Scalar>> generate(const Jl2pModel& model, const ParameterBuffer<Scalar>& params,
                                     std::span<const Sentence> sentences,
                                     const Eigen::Ref<const Matrix<Scalar>>& first_frames,
                                     Index frames, Index window,
                                     GenerationWorkspace<Scalar>& workspace);

}  // namespace jl2p::model
