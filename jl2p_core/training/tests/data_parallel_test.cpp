// ParallelGradients shared with a DataParallelGroup (jl2p/training/data_parallel.hpp): ranks x
// threads slices give the loss and gradient one process with that many threads gives, bit for
// bit, whatever the batch size; a failing slice on one rank ends every rank with its error.
// The ranks here are threads of this process meeting at a barrier, as MPI ranks meet in its
// collectives (the MPI group itself is tested through `mpirun jl2p train`).
#include <gtest/gtest.h>

#include <barrier>
#include <thread>

#include "jl2p/testing/gradient_check.hpp"
#include "jl2p/testing/tiny_config.hpp"
#include "jl2p/training/data_parallel.hpp"
#include "jl2p/training/training_step.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

using nn::testing::random_matrix;

// `size` ranks as threads: each collective stores this rank's part, waits for all, reads.
class ThreadRanks {
 public:
  explicit ThreadRanks(int size)
      : meet_(size),
        doubles_(static_cast<std::size_t>(size)),
        strings_(static_cast<std::size_t>(size)),
        slices_(static_cast<std::size_t>(size)) {
    for (int r = 0; r < size; ++r) ranks_.emplace_back(std::make_unique<Rank>(*this, r, size));
  }
  DataParallelGroup& rank(int r) { return *ranks_[static_cast<std::size_t>(r)]; }

 private:
  class Rank final : public DataParallelGroup {
   public:
    Rank(ThreadRanks& all, int rank, int size) : all_(all), rank_(rank), size_(size) {}
    int rank() const override { return rank_; }
    int size() const override { return size_; }
    std::vector<double> all_gather(std::span<const double> mine) override {
      all_.doubles_[static_cast<std::size_t>(rank_)].assign(mine.begin(), mine.end());
      all_.meet_.arrive_and_wait();
      std::vector<double> out;
      for (const auto& part : all_.doubles_) out.insert(out.end(), part.begin(), part.end());
      all_.meet_.arrive_and_wait();
      return out;
    }
    std::vector<std::string> all_gather_strings(const std::string& mine) override {
      all_.strings_[static_cast<std::size_t>(rank_)] = mine;
      all_.meet_.arrive_and_wait();
      std::vector<std::string> out = all_.strings_;
      all_.meet_.arrive_and_wait();
      return out;
    }
    void sum_slices_in_order(std::span<const std::span<const float>> mine,
                             std::span<const int> slices_per_rank, std::span<float> sum) override {
      auto& own = all_.slices_[static_cast<std::size_t>(rank_)];
      own.clear();
      for (const auto& slice : mine) own.emplace_back(slice.begin(), slice.end());
      EXPECT_EQ(static_cast<int>(own.size()), slices_per_rank[static_cast<std::size_t>(rank_)]);
      all_.meet_.arrive_and_wait();
      bool first = true;
      for (const auto& rank_slices : all_.slices_) {
        for (const auto& slice : rank_slices) {
          for (std::size_t i = 0; i < sum.size(); ++i)
            sum[i] = first ? slice[i] : sum[i] + slice[i];
          first = false;
        }
      }
      all_.meet_.arrive_and_wait();
    }

   private:
    ThreadRanks& all_;
    int rank_, size_;
  };

  std::barrier<> meet_;
  std::vector<std::vector<double>> doubles_;
  std::vector<std::string> strings_;
  std::vector<std::vector<std::vector<float>>> slices_;
  std::vector<std::unique_ptr<Rank>> ranks_;
};

TrainingBatch<float> batch_of(Index samples, Index steps) {
  TrainingBatch<float> batch;
  for (Index b = 0; b < samples; ++b)
    batch.sentences.push_back({static_cast<int>(b % 6), 2, static_cast<int>((b * 5) % 7)});
  batch.steps = steps;
  batch.poses = random_matrix(5, steps * samples, 31 + samples).cast<float>();
  return batch;
}

struct Result {
  float loss = 0;
  std::vector<float> grads;
  std::string error;
  bool reported_here = false;
};

// Each of `ranks` threads computes the batch with its own ParallelGradients of `threads`.
std::vector<Result> compute_on_ranks(const Jl2pModel& model, const ParameterBuffer<float>& params,
                                     const TrainingBatch<float>& batch, int ranks, int threads) {
  ThreadRanks group(ranks);
  std::vector<Result> results(static_cast<std::size_t>(ranks));
  {
    std::vector<std::jthread> pool;
    for (int r = 0; r < ranks; ++r) {
      pool.emplace_back([&, r] {
        Result& result = results[static_cast<std::size_t>(r)];
        ParallelGradients<float> gradients(model, threads);
        gradients.share_work_with(&group.rank(r));
        ParameterBuffer<float> grads(model.layout());
        try {
          result.loss = gradients.compute(params, batch, EncoderPath::kSentence,
                                          nn::LossKind::kSmoothL1, grads);
          result.grads.assign(grads.flat().data(), grads.flat().data() + grads.size());
        } catch (const GroupError& e) {
          result.error = e.what();
          result.reported_here = e.reported_here();
        }
      });
    }
  }
  return results;
}

TEST(DataParallel, RanksTimesThreadsSlicesSumLikeOneProcessBitForBit) {
  const Jl2pModel model(testing::tiny_config());
  const ParameterBuffer<float> params = model.initial_parameters<float>(4);
  // 2 and 3 samples leave some ranks fewer slices or none (the last batch of an epoch).
  for (Index samples : {2, 3, 7, 12}) {
    const TrainingBatch<float> batch = batch_of(samples, 3);
    for (const auto& [ranks, threads] : {std::pair{2, 1}, std::pair{2, 2}, std::pair{3, 1}}) {
      ParallelGradients<float> alone(model, ranks * threads);
      ParameterBuffer<float> expected(model.layout());
      const float loss =
          alone.compute(params, batch, EncoderPath::kSentence, nn::LossKind::kSmoothL1, expected);
      const std::vector<Result> results = compute_on_ranks(model, params, batch, ranks, threads);
      for (const Result& r : results) {
        ASSERT_TRUE(r.error.empty()) << r.error;
        EXPECT_EQ(r.loss, loss) << samples << " samples, " << ranks << "x" << threads;
        ASSERT_EQ(r.grads.size(), static_cast<std::size_t>(expected.size()));
        EXPECT_TRUE(std::equal(r.grads.begin(), r.grads.end(), expected.flat().data()))
            << samples << " samples, " << ranks << "x" << threads;
      }
    }
  }
}

TEST(DataParallel, AFailingSliceOnOneRankEndsEveryRankWithItsErrorReportedByRankZero) {
  const Jl2pModel model(testing::tiny_config());
  const ParameterBuffer<float> params = model.initial_parameters<float>(4);
  TrainingBatch<float> batch = batch_of(4, 3);
  batch.sentences.back() = {1, static_cast<int>(model.config().vocabulary_size) + 5};  // rank 1's
  const std::vector<Result> results = compute_on_ranks(model, params, batch, 2, 1);
  for (std::size_t r = 0; r < results.size(); ++r) {
    EXPECT_EQ(results[r].error.rfind("rank 1: ", 0), 0u) << results[r].error;
    EXPECT_EQ(results[r].reported_here, r == 0);
  }
}

}  // namespace
}  // namespace jl2p::model
