#include "jl2p/model/generate.hpp"

#include <string>

#include "jl2p/nn/products.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {

template <typename Scalar>
std::vector<Matrix<Scalar>> generate(const Jl2pModel& model, const ParameterBuffer<Scalar>& params,
                                     std::span<const Sentence> sentences,
                                     const Eigen::Ref<const Matrix<Scalar>>& first_frames,
                                     Index frames, Index window, GenerationWorkspace<Scalar>& ws) {
  const Index B = static_cast<Index>(sentences.size());
  const Index F = model.config().feature_dim;
  const Index H = model.config().hidden_size;
  if (frames < 1) throw InputError("generate", "the number of frames must be at least 1");
  if (window < 1) throw InputError("generate", "the window length must be at least 1 frame");
  if (first_frames.rows() != F || first_frames.cols() != B) {
    throw InputError("generate", "first frames are " + std::to_string(first_frames.rows()) + " x " +
                                     std::to_string(first_frames.cols()) + ", expected " +
                                     std::to_string(F) + " x " + std::to_string(B));
  }
  const Matrix<Scalar> z = model.sentence_encoder().forward(params, sentences, ws.sentence);
  const nn::GruCell& cell = model.pose_decoder().cell();
  const nn::Linear& out = model.pose_decoder().output();
  std::vector<Matrix<Scalar>> motions(static_cast<std::size_t>(B), Matrix<Scalar>(F, frames));
  ws.gates.resize(3 * H, B);
  ws.hidden_n.resize(H, B);
  ws.h_next.resize(H, B);
  ws.x = first_frames;
  for (Index frame = 0; frame < frames; ++frame) {
    if (frame % window == 0) ws.h = z;  // every window restarts from the sentence's z
    cell.project_input<Scalar>(params, ws.x, ws.gates);
    cell.step_forward<Scalar>(params, ws.h, {ws.gates, ws.hidden_n, ws.h_next}, ws.gh);
    ws.h.swap(ws.h_next);
    // y = x + Linear(h): x is both the residual and, once updated, the next input.
    nn::add_product(ws.x, params[out.weight()], ws.h);
    ws.x.colwise() += params[out.bias()].col(0);
    for (Index b = 0; b < B; ++b) motions[static_cast<std::size_t>(b)].col(frame) = ws.x.col(b);
  }
  return motions;
}

template std::vector<Matrix<float>> generate<float>(const Jl2pModel&, const ParameterBuffer<float>&,
                                                    std::span<const Sentence>,
                                                    const Eigen::Ref<const Matrix<float>>&, Index,
                                                    Index, GenerationWorkspace<float>&);
template std::vector<Matrix<double>> generate<double>(const Jl2pModel&,
                                                      const ParameterBuffer<double>&,
                                                      std::span<const Sentence>,
                                                      const Eigen::Ref<const Matrix<double>>&,
                                                      Index, Index, GenerationWorkspace<double>&);

}  // namespace jl2p::model
