// The processes ("ranks") of one data-parallel training run (`mpirun -np N jl2p train`): every
// rank holds the whole training state and takes the same decisions from the same seed; only the
// work on each batch is shared. A batch is cut into S = ranks x threads contiguous slices of
// samples (fewer when the batch is smaller), rank r computes slices r*threads .. (r+1)*threads-1,
// and the slices' gradients are summed in slice order, so the sums are those one process with S
// threads makes, bit for bit (jl2p/training/training_step.hpp, ParallelGradients).
//
// This header knows nothing of MPI: the MPI group lives with the program that starts it
// (nodes/jl2p/mpi_training_group.hpp); a run of one process has no group.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace jl2p::model {

class DataParallelGroup {
 public:
  virtual ~DataParallelGroup() = default;
  virtual int rank() const = 0;  // 0-based; rank 0 writes every file and every line
  virtual int size() const = 0;  // ranks in the run, >= 1

  // Every rank's values in rank order, on every rank. Each rank gives the same count.
  virtual std::vector<double> all_gather(std::span<const double> mine) = 0;
  // Every rank's string in rank order, on every rank (any lengths).
  virtual std::vector<std::string> all_gather_strings(const std::string& mine) = 0;
  // `sum` (on every rank) = the element-wise sum of all ranks' slices in global slice order:
  // rank 0's slices first, each rank's in the order given, added one after another from the
  // first (((s0 + s1) + s2) + ...), so the result does not depend on the rank count.
  // `slices_per_rank[r]` is rank r's count (the same vector on every rank, total >= 1); each
  // slice holds sum.size() floats.
  virtual void sum_slices_in_order(std::span<const std::span<const float>> mine,
                                   std::span<const int> slices_per_rank, std::span<float> sum) = 0;

  // Wall time spent in sum_slices_in_order so far, in seconds.
  virtual double communication_seconds() const { return 0; }

  // True on every rank if `mine` is true on any rank.
  bool any(bool mine) {
    const double flag = mine ? 1 : 0;
    for (double f : all_gather(std::span<const double>(&flag, 1)))
      if (f != 0) return true;
    return false;
  }
};

}  // namespace jl2p::model
