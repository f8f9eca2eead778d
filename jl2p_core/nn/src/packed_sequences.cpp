#include "jl2p/nn/packed_sequences.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "jl2p/util/error.hpp"

namespace jl2p::nn {

PackedLayout PackedLayout::from_lengths(std::span<const Index> lengths) {
  PackedLayout layout;
  layout.lengths_.assign(lengths.begin(), lengths.end());
  for (std::size_t b = 0; b < lengths.size(); ++b) {
    if (lengths[b] < 1) {
      throw InputError("sequence batch: sample " + std::to_string(b),
                       "has length " + std::to_string(lengths[b]) + " (at least 1 needed)");
    }
  }
  layout.sample_at_.resize(lengths.size());
  std::iota(layout.sample_at_.begin(), layout.sample_at_.end(), Index{0});
  std::stable_sort(layout.sample_at_.begin(), layout.sample_at_.end(), [&](Index a, Index b) {
    return lengths[static_cast<std::size_t>(a)] > lengths[static_cast<std::size_t>(b)];
  });
  layout.rank_of_.resize(lengths.size());
  for (std::size_t rank = 0; rank < lengths.size(); ++rank) {
    layout.rank_of_[static_cast<std::size_t>(layout.sample_at_[rank])] = static_cast<Index>(rank);
  }
  const Index max_length = lengths.empty() ? 0 : *std::max_element(lengths.begin(), lengths.end());
  layout.step_sizes_.assign(static_cast<std::size_t>(max_length), 0);
  for (Index length : lengths) {
    for (Index t = 0; t < length; ++t) ++layout.step_sizes_[static_cast<std::size_t>(t)];
  }
  layout.step_offsets_.resize(layout.step_sizes_.size());
  for (std::size_t t = 0; t < layout.step_sizes_.size(); ++t) {
    layout.step_offsets_[t] = layout.total_;
    layout.total_ += layout.step_sizes_[t];
  }
  return layout;
}

}  // namespace jl2p::nn
