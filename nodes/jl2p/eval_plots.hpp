// The pictures of `jl2p eval --out` and `jl2p ablate` (cairo, through jl2p_viz).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "jl2p/eval/evaluate.hpp"

namespace jl2p::cli {

// "pck.png", "ape_over_time.png".
const std::vector<std::string>& eval_plot_files();

// pck.png: PCK against the threshold (mm), one curve per model (Fig. 7). ape_over_time.png:
// the first model's APE (mm) against time (s) per Fig. 6 body part (Root, Torso, Head, Arms,
// Legs), over the frames that at least a tenth of the samples reach. Returns the files written.
std::vector<std::filesystem::path> write_eval_plots(const eval::EvaluationReport& report,
                                                    const std::filesystem::path& dir,
                                                    Overwrite overwrite);

}  // namespace jl2p::cli
