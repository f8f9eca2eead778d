// A JL2P model file with random initial weights (no training), for tests and benchmarks of the
// sentence path before (or without) a trained model: the motion it generates means nothing,
// but every stage after the model (retarget, limits, execution, errors) is the real one.
// The normaliser's mean is the features of a standing procedural subject, so that the
// generated skeleton is a person-sized, jittering figure rather than a point.
#pragma once

#include <cstdint>
#include <filesystem>

namespace jl2p::run {

// hidden_size: the LSTM/GRU width (the shipped model's size for a fair benchmark).
void write_untrained_model(const std::filesystem::path& path, long hidden_size = 64,
                           std::uint64_t seed = 1);

}  // namespace jl2p::run
