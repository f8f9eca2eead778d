#include "mpi_training_group.hpp"

#include <chrono>
#include <climits>
#include <cstdlib>
#include <vector>

#include "jl2p/util/error.hpp"

#ifdef JL2P_HAVE_MPI
#include <mpi.h>
#endif

namespace jl2p::cli {
namespace {

#ifdef JL2P_HAVE_MPI

// MPI counts and offsets are ints.
int as_count(std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(INT_MAX)) {
    throw RuntimeError("data-parallel training",
                       std::string(what) + " exceeds what one MPI message holds (2^31 values)");
  }
  return static_cast<int>(n);
}

class MpiTrainingGroup final : public model::DataParallelGroup {
 public:
  MpiTrainingGroup() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // only this thread calls
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiTrainingGroup() override { MPI_Finalize(); }
  MpiTrainingGroup(const MpiTrainingGroup&) = delete;
  MpiTrainingGroup& operator=(const MpiTrainingGroup&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::vector<double> all_gather(std::span<const double> mine) override {
    std::vector<double> all(mine.size() * static_cast<std::size_t>(size_));
    const int count = as_count(mine.size(), "a gathered report");
    MPI_Allgather(mine.data(), count, MPI_DOUBLE, all.data(), count, MPI_DOUBLE, MPI_COMM_WORLD);
    return all;
  }

  std::vector<std::string> all_gather_strings(const std::string& mine) override {
    const int length = as_count(mine.size(), "a gathered message");
    std::vector<int> lengths(static_cast<std::size_t>(size_));
    MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<int> offsets(lengths.size());
    std::size_t total = 0;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
      offsets[r] = as_count(total, "the gathered messages");
      total += static_cast<std::size_t>(lengths[r]);
    }
    std::string joined(total, '\0');
    MPI_Allgatherv(mine.data(), length, MPI_CHAR, joined.data(), lengths.data(), offsets.data(),
                   MPI_CHAR, MPI_COMM_WORLD);
    std::vector<std::string> all;
    for (std::size_t r = 0; r < lengths.size(); ++r)
      all.push_back(joined.substr(static_cast<std::size_t>(offsets[r]),
                                  static_cast<std::size_t>(lengths[r])));
    return all;
  }

  // A reduce-scatter then an all-gather, as a ring all-reduce moves (2 (N-1)/N of the gradient
  // per rank with one slice each), but with the sums made in slice order by the rank that owns
  // each segment of the parameters: segment r = [P r / N, P (r + 1) / N).
  void sum_slices_in_order(std::span<const std::span<const float>> mine,
                           std::span<const int> slices_per_rank, std::span<float> sum) override {
    const auto started = std::chrono::steady_clock::now();
    const std::size_t P = sum.size();
    const auto N = static_cast<std::size_t>(size_);
    const auto segment_begin = [&](std::size_t r) { return P * r / N; };
    const auto segment_size = [&](std::size_t r) {
      return segment_begin(r + 1) - segment_begin(r);
    };
    // Each rank's share of every own slice, destination by destination.
    std::vector<int> send_counts(N), send_offsets(N), receive_counts(N), receive_offsets(N);
    send_.resize(mine.size() * P);
    std::size_t at = 0;
    for (std::size_t r = 0; r < N; ++r) {
      send_offsets[r] = as_count(at, "this rank's gradient slices");
      for (const std::span<const float>& slice : mine) {
        const auto part = slice.subspan(segment_begin(r), segment_size(r));
        std::copy(part.begin(), part.end(), send_.begin() + static_cast<std::ptrdiff_t>(at));
        at += part.size();
      }
      send_counts[r] = as_count(at, "this rank's gradient slices") - send_offsets[r];
    }
    const std::size_t own = segment_size(static_cast<std::size_t>(rank_));
    std::size_t received = 0;
    for (std::size_t r = 0; r < N; ++r) {
      receive_offsets[r] = as_count(received, "the received gradient slices");
      received += static_cast<std::size_t>(slices_per_rank[r]) * own;
      receive_counts[r] = as_count(received, "the received gradient slices") - receive_offsets[r];
    }
    receive_.resize(received);
    MPI_Alltoallv(send_.data(), send_counts.data(), send_offsets.data(), MPI_FLOAT, receive_.data(),
                  receive_counts.data(), receive_offsets.data(), MPI_FLOAT, MPI_COMM_WORLD);
    // The received slices are in global slice order: rank by rank, each rank's in its order.
    float* out = sum.data() + segment_begin(static_cast<std::size_t>(rank_));
    std::copy(receive_.begin(), receive_.begin() + static_cast<std::ptrdiff_t>(own), out);
    for (std::size_t k = 1; k * own < received; ++k) {
      const float* slice = receive_.data() + k * own;
      for (std::size_t i = 0; i < own; ++i) out[i] += slice[i];
    }
    std::vector<int> counts(N), offsets(N);
    for (std::size_t r = 0; r < N; ++r) {
      counts[r] = as_count(segment_size(r), "a gradient segment");
      offsets[r] = as_count(segment_begin(r), "the gradient");
    }
    MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, sum.data(), counts.data(), offsets.data(),
                   MPI_FLOAT, MPI_COMM_WORLD);
    communication_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }

  double communication_seconds() const override { return communication_seconds_; }

 private:
  int rank_ = 0, size_ = 1;
  std::vector<float> send_, receive_;  // reused between batches
  double communication_seconds_ = 0;
};

#endif

}  // namespace

long launched_rank_count() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {  // Open MPI, MPICH (Hydra)
    if (const char* value = std::getenv(name)) return std::strtol(value, nullptr, 10);
  }
  return 0;
}

long launched_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK"}) {
    if (const char* value = std::getenv(name)) return std::strtol(value, nullptr, 10);
  }
  return 0;
}

std::string mpi_support() {
#ifdef JL2P_HAVE_MPI
  char version[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(version, &length);  // allowed before MPI_Init
  std::string text(version, static_cast<std::size_t>(length));
  return "built (" + text.substr(0, text.find_first_of(",\n")) + ")";  // "Open MPI v4.1.4"
#else
  return "not built (MPI was not found at build time)";
#endif
}

std::unique_ptr<model::DataParallelGroup> join_training_job() {
  const long ranks = launched_rank_count();
  if (ranks <= 1) return nullptr;
#ifdef JL2P_HAVE_MPI
  return std::make_unique<MpiTrainingGroup>();
#else
  throw RuntimeError("jl2p train",
                     "started by mpirun with " + std::to_string(ranks) +
                         " ranks, but this jl2p was built without MPI: each rank would "
                         "train alone into the same files");
#endif
}

void abort_training_job([[maybe_unused]] const model::DataParallelGroup& group, int exit_code) {
#ifdef JL2P_HAVE_MPI
  if (group.size() > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
#else
  (void)exit_code;
#endif
}

}  // namespace jl2p::cli
