// Layout of a batch of variable-length sequences (PyTorch's PackedSequence).
//
// Samples are ranked by length, longest first (ties keep the batch order). Step t holds the
// n_t samples still running at t, as columns [offset(t), offset(t) + n_t) of a packed matrix
// (features x total_steps), rank 0 first. Because the running samples are always a prefix of
// the ranking, a recurrent layer processes step t as ONE contiguous block of columns, padded
// steps are never computed, and every step of every sample is one GEMM column.
#pragma once

#include <span>
#include <vector>

#include "jl2p/nn/tensor.hpp"

namespace jl2p::nn {

class PackedLayout {
 public:
  PackedLayout() = default;
  // Every length must be at least 1 (InputError naming the sample otherwise).
  static PackedLayout from_lengths(std::span<const Index> lengths);

  Index batch_size() const { return static_cast<Index>(lengths_.size()); }
  Index max_length() const { return static_cast<Index>(step_sizes_.size()); }
  Index total_steps() const { return total_; }
  Index length(Index sample) const { return lengths_[static_cast<std::size_t>(sample)]; }
  // n_t: number of samples running at step t (non-increasing in t).
  Index step_size(Index t) const { return step_sizes_[static_cast<std::size_t>(t)]; }
  Index step_offset(Index t) const { return step_offsets_[static_cast<std::size_t>(t)]; }
  // Rank of a sample in the longest-first order, and back.
  Index rank_of(Index sample) const { return rank_of_[static_cast<std::size_t>(sample)]; }
  Index sample_at(Index rank) const { return sample_at_[static_cast<std::size_t>(rank)]; }
  // Packed column of `sample` at step t (t < length(sample)).
  Index column(Index sample, Index t) const { return step_offset(t) + rank_of(sample); }

 private:
  std::vector<Index> lengths_;
  std::vector<Index> rank_of_;
  std::vector<Index> sample_at_;
  std::vector<Index> step_sizes_;
  std::vector<Index> step_offsets_;
  Index total_ = 0;
};

}  // namespace jl2p::nn
