// Loss and gradients of one batch along one path of Algorithm 1 (the paper's coordinate
// descent): the trainer flips a coin per batch to pick the sentence path (cross-modal loss L_c)
// or the pose path (autoencoder loss L_u), calls ParallelGradients::compute, then clips the
// gradient norm and takes an Adam step (jl2p/nn/optimizer.hpp).
#pragma once

#include <memory>
#include <vector>

#include "jl2p/model/jl2p_model.hpp"
#include "jl2p/model/plan_decoder.hpp"
#include "jl2p/model/sequence_model.hpp"
#include "jl2p/nn/loss.hpp"
#include "jl2p/training/data_parallel.hpp"

namespace jl2p::model {

enum class EncoderPath {
  kSentence,  // z = pe(sentence): L_c
  kPose,      // z = qe(poses):   L_u
  // Lin et al.'s second stage: the sentence encoder regresses the pose encoder's z, loss
  // d(pe(sentence), qe(poses)) on z itself (no decoding); gradients reach pe only.
  kSentenceToPoseEmbedding,
};

// `batch` samples with their sentences. JL2P: `steps` frames per sample, all compared. The
// sequence model: steps + 1 frames per sample, the first given and the next `steps` decoded
// and compared, with each sample's whole-motion duration for the time features and the
// duration head (frames past a motion's end hold its last pose).
template <typename Scalar>
struct TrainingBatch {
  std::vector<Sentence> sentences;  // one per sample
  Matrix<Scalar> poses;             // F x frames*batch, time-major, z-normalised features
  Index steps = 0;
  std::vector<double> durations_s;  // sequence model: per sample, the motion's length
  double fps = 12.5;                // sequence model: frame rate of the poses
  // Plan model: the plan's conditions of frames 1..steps (kPlanConditions x steps*batch,
  // time-major); its poses are those of the sequence model (steps + 1 frames per sample) and
  // its sentences empty (one per sample).
  Matrix<Scalar> conditions;
  Index batch_size() const { return static_cast<Index>(sentences.size()); }
  // Frames per sample in `poses`.
  Index frames() const { return batch_size() > 0 ? poses.cols() / batch_size() : 0; }
};

// Builds the time-major pose matrix from per-sample windows, each (F x steps): column = frame.
template <typename Scalar>
Matrix<Scalar> time_major_poses(const std::vector<Matrix<Scalar>>& windows);

// Scratch space of one thread (reused between calls).
template <typename Scalar>
struct ModelWorkspace {
  SentenceEncoderCache<Scalar> sentence;
  nn::GruCache<Scalar> pose;
  PoseDecoderCache<Scalar> decoder;
  Matrix<Scalar> d_outputs;
  Matrix<Scalar> dz;
  SequenceModelCache<Scalar> sequence;
  SequenceOutputGradients<Scalar> sequence_grads;
  PlanDecoderCache<Scalar> plan;
};

// The sequence model's summed loss of the batch: the pose loss of frames 1..steps plus
// duration_weight * (u - ln(D / kDurationReference))^2 per sample for its duration head u.
// If grads is not null it is SET to the gradient. Sizes that do not match are an InputError.
template <typename Scalar>
Scalar sequence_batch_loss(const SequenceModel& model, const ParameterBuffer<Scalar>& params,
                           const TrainingBatch<Scalar>& batch, nn::LossKind loss,
                           double duration_weight, ModelWorkspace<Scalar>& workspace,
                           ParameterBuffer<Scalar>* grads);

// The plan model's summed pose loss of frames 1..steps, decoded from each sample's first frame
// under the batch's conditions, the head's three features (BUN's, a nod's and a look's) weighted
// head_loss_weight. If grads is not null it is SET to the gradient.
template <typename Scalar>
Scalar plan_batch_loss(const PlanDecoder& decoder, const ParameterBuffer<Scalar>& params,
                       const TrainingBatch<Scalar>& batch, nn::LossKind loss,
                       double head_loss_weight, ModelWorkspace<Scalar>& workspace,
                       ParameterBuffer<Scalar>* grads);

// Summed loss of the batch: z from `path`, decoded for batch.steps frames from each window's
// first frame and compared with every frame. If grads is not null it is SET to the gradient of
// that loss (not added to). Sizes that do not match the model are an InputError.
template <typename Scalar>
Scalar batch_loss(const Jl2pModel& model, const ParameterBuffer<Scalar>& params,
                  const TrainingBatch<Scalar>& batch, EncoderPath path, nn::LossKind loss,
                  ModelWorkspace<Scalar>& workspace, ParameterBuffer<Scalar>* grads);

// batch_loss over `threads` threads: the batch is cut into that many contiguous slices of
// samples, each thread computes its slice's loss and gradient in its own buffers, and the
// slices are summed in slice order, so the result is the same on every run for a given thread
// count (and equal to the single-thread result up to float rounding).
// Shared with a DataParallelGroup, the batch is cut into ranks x threads slices instead, this
// process computes its own and the group sums them in the same order.
// Constructing one calls nn::keep_freed_memory_for_reuse() (a process-wide malloc setting).
template <typename Scalar>
class ParallelGradients {
 public:
  ParallelGradients(const Jl2pModel& model, int threads)
      : ParallelGradients(&model, nullptr, nullptr, 0, threads) {}
  // For the sequence model (`path` is then ignored: it has only the sentence path).
  ParallelGradients(const SequenceModel& model, double duration_weight, int threads)
      : ParallelGradients(nullptr, &model, nullptr, duration_weight, threads) {}
  // For the plan model's decoder (`path` is ignored), the head's loss weighted
  // `head_loss_weight` (plan_batch_loss).
  ParallelGradients(const PlanDecoder& decoder, double head_loss_weight, int threads)
      : ParallelGradients(nullptr, nullptr, &decoder, head_loss_weight, threads) {}
  int threads() const { return static_cast<int>(workers_.size()); }
  // From now on every batch is shared with the group's other ranks (float only; nullptr: this
  // process alone). Every rank must then call compute and evaluate with the same batches.
  void share_work_with(DataParallelGroup* group);

  // Returns the summed loss and sets `grads` to its gradient.
  Scalar compute(const ParameterBuffer<Scalar>& params, const TrainingBatch<Scalar>& batch,
                 EncoderPath path, nn::LossKind loss, ParameterBuffer<Scalar>& grads);
  // The summed loss only (validation), over the same slices.
  Scalar evaluate(const ParameterBuffer<Scalar>& params, const TrainingBatch<Scalar>& batch,
                  EncoderPath path, nn::LossKind loss);

 private:
  struct Worker {
    ModelWorkspace<Scalar> workspace;
    TrainingBatch<Scalar> slice;
    ParameterBuffer<Scalar> grads;
    Scalar loss = 0;
  };
  // Exactly one of the models is given; `loss_weight` is the sequence model's duration_weight or
  // the plan decoder's head_loss_weight.
  ParallelGradients(const Jl2pModel* model, const SequenceModel* sequence, const PlanDecoder* plan,
                    double loss_weight, int threads);
  Scalar run(const ParameterBuffer<Scalar>& params, const TrainingBatch<Scalar>& batch,
             EncoderPath path, nn::LossKind loss, ParameterBuffer<Scalar>* grads);

  // This process's slices of the batch, summed by the group.
  Scalar run_shared(const ParameterBuffer<Scalar>& params, const TrainingBatch<Scalar>& batch,
                    EncoderPath path, nn::LossKind loss, ParameterBuffer<Scalar>* grads);
  // Copies samples [begin, end) of the batch into the worker's slice.
  void prepare_slice(Worker& worker, const TrainingBatch<Scalar>& batch, Index begin,
                     Index end) const;
  // Frames per sample: JL2P compares `steps`; the sequence model is given one more.
  Index frames_per_sample(const TrainingBatch<Scalar>& batch) const {
    return sequence_ != nullptr || plan_ != nullptr ? batch.steps + 1 : batch.steps;
  }
  bool shapes_fit(const TrainingBatch<Scalar>& batch) const;
  // Slice k of `slices` into the worker: its loss in w.loss, its gradient in w.grads (if
  // grads is not null).
  void compute_slice(Worker& worker, const ParameterBuffer<Scalar>& params,
                     const TrainingBatch<Scalar>& batch, Index k, Index slices, EncoderPath path,
                     nn::LossKind loss, ParameterBuffer<Scalar>* grads) const;

  Scalar slice_loss(const ParameterBuffer<Scalar>& params, const TrainingBatch<Scalar>& batch,
                    EncoderPath path, nn::LossKind loss, ModelWorkspace<Scalar>& workspace,
                    ParameterBuffer<Scalar>* grads) const;

  const Jl2pModel* model_ = nullptr;  // one of the two
  const SequenceModel* sequence_ = nullptr;
  const PlanDecoder* plan_ = nullptr;
  double loss_weight_ = 0;
  std::vector<std::unique_ptr<Worker>> workers_;
  DataParallelGroup* group_ = nullptr;  // not owned
};

}  // namespace jl2p::model
