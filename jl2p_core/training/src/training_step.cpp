#include "jl2p/training/training_step.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

#include "jl2p/motion/features.hpp"
#include "jl2p/nn/allocator.hpp"
#include "jl2p/util/error.hpp"
#include "slice_threads.hpp"

namespace jl2p::model {

template <typename Scalar>
Matrix<Scalar> time_major_poses(const std::vector<Matrix<Scalar>>& windows) {
  if (windows.empty()) return {};
  const Index F = windows.front().rows();
  const Index steps = windows.front().cols();
  const Index B = static_cast<Index>(windows.size());
  Matrix<Scalar> poses(F, steps * B);
  for (Index b = 0; b < B; ++b) {
    const Matrix<Scalar>& w = windows[static_cast<std::size_t>(b)];
    if (w.rows() != F || w.cols() != steps) {
      throw InputError("pose window " + std::to_string(b),
                       "is " + std::to_string(w.rows()) + " x " + std::to_string(w.cols()) +
                           ", the first is " + std::to_string(F) + " x " + std::to_string(steps));
    }
    for (Index t = 0; t < steps; ++t) poses.col(t * B + b) = w.col(t);
  }
  return poses;
}

template <typename Scalar>
Scalar batch_loss(const Jl2pModel& model, const ParameterBuffer<Scalar>& params,
                  const TrainingBatch<Scalar>& batch, EncoderPath path, nn::LossKind loss,
                  ModelWorkspace<Scalar>& workspace, ParameterBuffer<Scalar>* grads) {
  const Index B = batch.batch_size();
  const Index F = model.config().feature_dim;
  if (B < 1 || batch.steps < 1 || batch.poses.rows() != F ||
      batch.poses.cols() != batch.steps * B) {
    throw InputError("training batch", "poses are " + std::to_string(batch.poses.rows()) + " x " +
                                           std::to_string(batch.poses.cols()) + " for " +
                                           std::to_string(B) + " sentences of " +
                                           std::to_string(batch.steps) +
                                           " frames; the model expects " + std::to_string(F) +
                                           " features x (frames * samples), at least one of each");
  }
  if (path == EncoderPath::kSentenceToPoseEmbedding) {
    const Matrix<Scalar> target =
        model.pose_encoder().forward<Scalar>(params, batch.poses, batch.steps, workspace.pose);
    const Matrix<Scalar> z =
        model.sentence_encoder().forward(params, batch.sentences, workspace.sentence);
    const Scalar value =
        nn::loss<Scalar>(loss, z, target, grads != nullptr ? &workspace.dz : nullptr);
    if (grads == nullptr) return value;
    grads->set_zero();
    model.sentence_encoder().backward<Scalar>(params, workspace.sentence, workspace.dz, *grads);
    return value;
  }
  const Matrix<Scalar> z =
      path == EncoderPath::kSentence
          ? model.sentence_encoder().forward(params, batch.sentences, workspace.sentence)
          : model.pose_encoder().forward<Scalar>(params, batch.poses, batch.steps, workspace.pose);
  const Matrix<Scalar>& outputs = model.pose_decoder().forward<Scalar>(
      params, z, batch.poses.leftCols(B), batch.steps, workspace.decoder);
  const Scalar value = nn::loss<Scalar>(loss, outputs, batch.poses,
                                        grads != nullptr ? &workspace.d_outputs : nullptr);
  if (grads == nullptr) return value;
  grads->set_zero();
  model.pose_decoder().backward<Scalar>(params, workspace.decoder, workspace.d_outputs, *grads,
                                        workspace.dz, nullptr);
  if (path == EncoderPath::kSentence) {
    model.sentence_encoder().backward<Scalar>(params, workspace.sentence, workspace.dz, *grads);
  } else {
    model.pose_encoder().backward<Scalar>(params, workspace.pose, workspace.dz, *grads);
  }
  return value;
}

template <typename Scalar>
Scalar sequence_batch_loss(const SequenceModel& model, const ParameterBuffer<Scalar>& params,
                           const TrainingBatch<Scalar>& batch, nn::LossKind loss,
                           double duration_weight, ModelWorkspace<Scalar>& workspace,
                           ParameterBuffer<Scalar>* grads) {
  const Index B = batch.batch_size();
  const Index F = model.config().feature_dim;
  if (B < 1 || batch.steps < 1 || batch.poses.rows() != F ||
      batch.poses.cols() != (batch.steps + 1) * B ||
      static_cast<Index>(batch.durations_s.size()) != B) {
    throw InputError("training batch",
                     "poses are " + std::to_string(batch.poses.rows()) + " x " +
                         std::to_string(batch.poses.cols()) + " with " +
                         std::to_string(batch.durations_s.size()) + " durations for " +
                         std::to_string(B) + " sentences of " + std::to_string(batch.steps) +
                         " decoded frames; the sequence model expects " + std::to_string(F) +
                         " features x (frames + 1) * samples and one duration "
                         "per sample");
  }
  SequenceModelCache<Scalar>& cache = workspace.sequence;
  model.encode(params, batch.sentences, cache);
  const Matrix<Scalar>& outputs = model.decode<Scalar>(
      params, batch.poses.leftCols(B), batch.durations_s, batch.fps, batch.steps, cache);
  SequenceOutputGradients<Scalar>& d = workspace.sequence_grads;
  Scalar value = nn::loss<Scalar>(loss, outputs, batch.poses.rightCols(batch.steps * B),
                                  grads != nullptr ? &d.d_outputs : nullptr);
  d.d_duration.resize(1, B);
  for (Index b = 0; b < B; ++b) {
    const Scalar target = static_cast<Scalar>(
        std::log(batch.durations_s[static_cast<std::size_t>(b)] / kDurationReference));
    const Scalar error = cache.duration(0, b) - target;
    value += static_cast<Scalar>(duration_weight) * error * error;
    d.d_duration(0, b) = static_cast<Scalar>(2 * duration_weight) * error;
  }
  if (grads == nullptr) return value;
  grads->set_zero();
  model.backward<Scalar>(params, cache, d, *grads, nullptr);
  return value;
}

template <typename Scalar>
Scalar plan_batch_loss(const PlanDecoder& decoder, const ParameterBuffer<Scalar>& params,
                       const TrainingBatch<Scalar>& batch, nn::LossKind loss,
                       double head_loss_weight, ModelWorkspace<Scalar>& workspace,
                       ParameterBuffer<Scalar>* grads) {
  const Index B = batch.batch_size();
  const Index F = decoder.config().feature_dim;
  if (B < 1 || batch.steps < 1 || batch.poses.rows() != F ||
      batch.poses.cols() != (batch.steps + 1) * B || batch.conditions.cols() != batch.steps * B) {
    throw InputError("training batch",
                     "poses are " + std::to_string(batch.poses.rows()) + " x " +
                         std::to_string(batch.poses.cols()) + " with conditions " +
                         std::to_string(batch.conditions.rows()) + " x " +
                         std::to_string(batch.conditions.cols()) + " for " + std::to_string(B) +
                         " samples of " + std::to_string(batch.steps) +
                         " decoded frames; the plan decoder expects " + std::to_string(F) +
                         " features x (frames + 1) * samples and conditions of every frame");
  }
  const Matrix<Scalar>& outputs = decoder.decode<Scalar>(
      params, batch.poses.leftCols(B), batch.conditions, batch.steps, workspace.plan);
  const auto targets = batch.poses.rightCols(batch.steps * B);
  Scalar value =
      nn::loss<Scalar>(loss, outputs, targets, grads != nullptr ? &workspace.d_outputs : nullptr);
  if (head_loss_weight != 1) {
    // The head's rows count head_loss_weight times: (weight - 1) more of their loss, and their
    // gradient scaled.
    constexpr Index kHeadRow = feature_column(kit::kBUN, 0);
    value += static_cast<Scalar>(head_loss_weight - 1) *
             nn::loss<Scalar>(loss, outputs.middleRows(kHeadRow, 3),
                              targets.middleRows(kHeadRow, 3), nullptr);
    if (grads != nullptr)
      workspace.d_outputs.middleRows(kHeadRow, 3) *= static_cast<Scalar>(head_loss_weight);
  }
  if (grads == nullptr) return value;
  grads->set_zero();
  decoder.backward<Scalar>(params, workspace.plan, workspace.d_outputs, *grads, nullptr);
  return value;
}

template <typename Scalar>
ParallelGradients<Scalar>::ParallelGradients(const Jl2pModel* model, const SequenceModel* sequence,
                                             const PlanDecoder* plan, double loss_weight,
                                             int threads)
    : model_(model), sequence_(sequence), plan_(plan), loss_weight_(loss_weight) {
  if (threads < 1) throw InputError("threads", "must be at least 1");
  nn::keep_freed_memory_for_reuse();
  for (int k = 0; k < threads; ++k) workers_.push_back(std::make_unique<Worker>());
}

template <typename Scalar>
Scalar ParallelGradients<Scalar>::slice_loss(const ParameterBuffer<Scalar>& params,
                                             const TrainingBatch<Scalar>& batch, EncoderPath path,
                                             nn::LossKind loss, ModelWorkspace<Scalar>& workspace,
                                             ParameterBuffer<Scalar>* grads) const {
  if (sequence_ != nullptr) {
    return sequence_batch_loss(*sequence_, params, batch, loss, loss_weight_, workspace, grads);
  }
  if (plan_ != nullptr)
    return plan_batch_loss(*plan_, params, batch, loss, loss_weight_, workspace, grads);
  return batch_loss(*model_, params, batch, path, loss, workspace, grads);
}

template <typename Scalar>
Scalar ParallelGradients<Scalar>::compute(const ParameterBuffer<Scalar>& params,
                                          const TrainingBatch<Scalar>& batch, EncoderPath path,
                                          nn::LossKind loss, ParameterBuffer<Scalar>& grads) {
  return run(params, batch, path, loss, &grads);
}

template <typename Scalar>
Scalar ParallelGradients<Scalar>::evaluate(const ParameterBuffer<Scalar>& params,
                                           const TrainingBatch<Scalar>& batch, EncoderPath path,
                                           nn::LossKind loss) {
  return run(params, batch, path, loss, nullptr);
}

template <typename Scalar>
void ParallelGradients<Scalar>::share_work_with(DataParallelGroup* group) {
  if (group != nullptr && !std::is_same_v<Scalar, float>)
    throw InputError("data-parallel training", "shares float gradients only");
  group_ = group;
}

template <typename Scalar>
bool ParallelGradients<Scalar>::shapes_fit(const TrainingBatch<Scalar>& batch) const {
  const Index B = batch.batch_size();
  return B > 0 && batch.poses.cols() == frames_per_sample(batch) * B &&
         (sequence_ == nullptr || static_cast<Index>(batch.durations_s.size()) == B) &&
         (plan_ == nullptr || batch.conditions.cols() == batch.steps * B);
}

template <typename Scalar>
void ParallelGradients<Scalar>::prepare_slice(Worker& w, const TrainingBatch<Scalar>& batch,
                                              Index begin, Index end) const {
  const Index B = batch.batch_size();
  const Index n = end - begin;
  const Index frames = frames_per_sample(batch);
  w.slice.steps = batch.steps;
  w.slice.fps = batch.fps;
  w.slice.sentences.assign(batch.sentences.begin() + begin, batch.sentences.begin() + end);
  w.slice.durations_s.clear();
  if (!batch.durations_s.empty()) {
    w.slice.durations_s.assign(batch.durations_s.begin() + begin, batch.durations_s.begin() + end);
  }
  w.slice.poses.resize(batch.poses.rows(), frames * n);
  for (Index t = 0; t < frames; ++t) {
    w.slice.poses.middleCols(t * n, n) = batch.poses.middleCols(t * B + begin, n);
  }
  if (plan_ != nullptr) {
    w.slice.conditions.resize(batch.conditions.rows(), batch.steps * n);
    for (Index t = 0; t < batch.steps; ++t)
      w.slice.conditions.middleCols(t * n, n) = batch.conditions.middleCols(t * B + begin, n);
  }
}

template <typename Scalar>
void ParallelGradients<Scalar>::compute_slice(Worker& w, const ParameterBuffer<Scalar>& params,
                                              const TrainingBatch<Scalar>& batch, Index k,
                                              Index slices, EncoderPath path, nn::LossKind loss,
                                              ParameterBuffer<Scalar>* grads) const {
  const Index B = batch.batch_size();
  prepare_slice(w, batch, B * k / slices, B * (k + 1) / slices);
  if (grads != nullptr && w.grads.size() != grads->size()) {
    w.grads = ParameterBuffer<Scalar>(grads->shared_layout());  // first use: allocate
  }
  w.loss =
      slice_loss(params, w.slice, path, loss, w.workspace, grads != nullptr ? &w.grads : nullptr);
}

template <typename Scalar>
Scalar ParallelGradients<Scalar>::run(const ParameterBuffer<Scalar>& params,
                                      const TrainingBatch<Scalar>& batch, EncoderPath path,
                                      nn::LossKind loss, ParameterBuffer<Scalar>* grads) {
  const Index B = batch.batch_size();
  if (group_ != nullptr && group_->size() > 1 && shapes_fit(batch)) {
    return run_shared(params, batch, path, loss, grads);
  }
  const Index slices = std::min<Index>(static_cast<Index>(workers_.size()), std::max<Index>(B, 1));
  if (slices <= 1 || !shapes_fit(batch)) {
    // One slice, or a mismatch that the loss reports with its full message (on every rank).
    return slice_loss(params, batch, path, loss, workers_[0]->workspace, grads);
  }
  run_slices<Scalar>(
      slices,
      [&](Index k) {
        compute_slice(*workers_[static_cast<std::size_t>(k)], params, batch, k, slices, path, loss,
                      grads);
      },
      [&](Index k) -> const ParameterBuffer<Scalar>& {
        return workers_[static_cast<std::size_t>(k)]->grads;
      },
      grads);
  Scalar total = 0;
  for (Index k = 0; k < slices; ++k) total += workers_[static_cast<std::size_t>(k)]->loss;
  return total;
}

namespace {

// The exit code and message of a caught exception.
std::pair<ExitCode, std::string> describe(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const Error& e) {
    return {e.exit_code(), e.what()};
  } catch (const std::exception& e) {
    return {ExitCode::kRuntimeFailure, std::string("internal error: ") + e.what()};
  } catch (...) {
    return {ExitCode::kRuntimeFailure, "internal error"};
  }
}

// How many of the `slices` each of `ranks` ranks computes: per_rank each, in rank order, until
// the slices run out.
std::vector<int> slices_of_ranks(Index ranks, Index per_rank, Index slices) {
  std::vector<int> slices_per_rank(static_cast<std::size_t>(ranks));
  for (Index r = 0; r < ranks; ++r) {
    slices_per_rank[static_cast<std::size_t>(r)] =
        static_cast<int>(std::clamp<Index>(slices - r * per_rank, 0, per_rank));
  }
  return slices_per_rank;
}

// Runs compute(j) for j = 0..count-1, j > 0 each on its own thread, 0 on the caller's; a thread
// that cannot start leaves its exception in errors[j]. Returns once every thread has finished.
template <typename Compute>
void run_own_slices(Index count, const Compute& compute, std::vector<std::exception_ptr>& errors) {
  std::vector<std::jthread> pool;
  for (Index j = 1; j < count; ++j) {
    try {
      pool.emplace_back(compute, j);
    } catch (...) {
      errors[static_cast<std::size_t>(j)] = std::current_exception();
    }
  }
  if (count > 0) compute(0);
}

// What a rank tells the others (per_rank + 1 values): its slices' losses (loss_of(j)), then the
// exit code of its first failing slice (0: none), whose message goes to `failure`.
template <typename LossOf>
std::vector<double> rank_report(Index per_rank, const std::vector<std::exception_ptr>& errors,
                                const LossOf& loss_of, std::string& failure) {
  std::vector<double> report(static_cast<std::size_t>(per_rank + 1), 0.0);
  for (Index j = 0; j < static_cast<Index>(errors.size()); ++j) {
    const std::exception_ptr& error = errors[static_cast<std::size_t>(j)];
    if (error && failure.empty()) {
      const auto [code, message] = describe(error);
      report[static_cast<std::size_t>(per_rank)] = static_cast<double>(code);
      failure = message;
    }
    report[static_cast<std::size_t>(j)] = loss_of(j);
  }
  return report;
}

// Every rank's report, gathered in rank order.
struct GatheredReports {
  std::vector<double> all;
  Index per_rank = 0;
  // Rank r's loss of its slice j (j < per_rank), or its exit code (j = per_rank).
  double at(Index r, Index j) const {
    return all[static_cast<std::size_t>(r * (per_rank + 1) + j)];
  }
};

// If any rank failed, throws the first failing rank's error as a GroupError (on every rank:
// each takes part in gathering the ranks' `failure` messages).
void throw_first_failure(DataParallelGroup& group, const GatheredReports& reports, Index ranks,
                         const std::string& failure) {
  const Index per_rank = reports.per_rank;
  bool failed = false;
  for (Index r = 0; r < ranks; ++r) failed = failed || reports.at(r, per_rank) != 0;
  if (failed) {  // every rank ends here with the first failing rank's error
    const std::vector<std::string> messages = group.all_gather_strings(failure);
    for (Index r = 0; r < ranks; ++r) {
      if (reports.at(r, per_rank) == 0) continue;
      throw GroupError(static_cast<ExitCode>(static_cast<int>(reports.at(r, per_rank))),
                       "rank " + std::to_string(r) + ": " + messages[static_cast<std::size_t>(r)],
                       group.rank() == 0);
    }
  }
}

// The slices' losses in slice order, as one process adds them.
template <typename Scalar>
Scalar total_loss(const GatheredReports& reports, const std::vector<int>& slices_per_rank) {
  Scalar total = 0;
  for (Index r = 0; r < static_cast<Index>(slices_per_rank.size()); ++r) {
    for (Index j = 0; j < slices_per_rank[static_cast<std::size_t>(r)]; ++j)
      total += static_cast<Scalar>(reports.at(r, j));
  }
  return total;
}

}  // namespace

template <typename Scalar>
Scalar ParallelGradients<Scalar>::run_shared(const ParameterBuffer<Scalar>& params,
                                             const TrainingBatch<Scalar>& batch, EncoderPath path,
                                             nn::LossKind loss, ParameterBuffer<Scalar>* grads) {
  DataParallelGroup& group = *group_;
  const Index B = batch.batch_size();
  const Index per_rank = threads();
  const Index ranks = group.size();
  // Slice k is samples [B k / S, B (k + 1) / S), as in one process with S threads; rank r
  // computes slices r * per_rank onwards (a short batch leaves the last ranks fewer or none).
  const Index slices = std::min<Index>(ranks * per_rank, B);
  const std::vector<int> slices_per_rank = slices_of_ranks(ranks, per_rank, slices);
  const Index first = std::min<Index>(group.rank() * per_rank, slices);
  const Index mine = slices_per_rank[static_cast<std::size_t>(group.rank())];
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(mine));
  const auto compute = [&](Index j) {
    Worker& w = *workers_[static_cast<std::size_t>(j)];
    try {
      compute_slice(w, params, batch, first + j, slices, path, loss, grads);
    } catch (...) {
      errors[static_cast<std::size_t>(j)] = std::current_exception();
    }
  };
  run_own_slices(mine, compute, errors);
  // Every slice's loss and each rank's failure (its exit code, 0: none), on every rank.
  std::string failure;
  const std::vector<double> report = rank_report(
      per_rank, errors, [&](Index j) { return workers_[static_cast<std::size_t>(j)]->loss; },
      failure);
  const GatheredReports reports{group.all_gather(report), per_rank};
  throw_first_failure(group, reports, ranks, failure);
  if (grads != nullptr) {
    if constexpr (std::is_same_v<Scalar, float>) {
      std::vector<std::span<const float>> own;
      for (Index j = 0; j < mine; ++j) {
        const ParameterBuffer<Scalar>& g = workers_[static_cast<std::size_t>(j)]->grads;
        own.emplace_back(g.flat().data(), static_cast<std::size_t>(g.size()));
      }
      group.sum_slices_in_order(
          own, slices_per_rank,
          std::span<float>(grads->flat().data(), static_cast<std::size_t>(grads->size())));
    }
  }
  return total_loss<Scalar>(reports, slices_per_rank);
}

#define JL2P_INSTANTIATE_TRAINING(S)                                                               \
  template Matrix<S> time_major_poses<S>(const std::vector<Matrix<S>>&);                           \
  template S batch_loss<S>(const Jl2pModel&, const ParameterBuffer<S>&, const TrainingBatch<S>&,   \
                           EncoderPath, nn::LossKind, ModelWorkspace<S>&, ParameterBuffer<S>*);    \
  template S sequence_batch_loss<S>(const SequenceModel&, const ParameterBuffer<S>&,               \
                                    const TrainingBatch<S>&, nn::LossKind, double,                 \
                                    ModelWorkspace<S>&, ParameterBuffer<S>*);                      \
  template S plan_batch_loss<S>(const PlanDecoder&, const ParameterBuffer<S>&,                     \
                                const TrainingBatch<S>&, nn::LossKind, double, ModelWorkspace<S>&, \
                                ParameterBuffer<S>*);                                              \
  template class ParallelGradients<S>;
JL2P_INSTANTIATE_TRAINING(float)
JL2P_INSTANTIATE_TRAINING(double)
#undef JL2P_INSTANTIATE_TRAINING

}  // namespace jl2p::model
