// The paper's Fig. 3: top views of root trajectories, one column per sentence and one row per
// model (plus ground truth), as PNG, SVG or PDF (by the extension of `out`).
//
// Each cell draws the root joint's path projected on the floor (the x-z plane, millimetres) as
// seen from above: forward (+z) points up the page and the performer's left (+x) to the left,
// so the picture is not mirrored. A green dot marks the first frame, a red square the last.
// All cells of a column share one scale (the column's largest extent, at least 500 mm, fits the
// cell), so paths of different models for one sentence compare by length; a scale bar under
// each column gives the millimetres.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "jl2p/motion/motion.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p::viz {

// motions[row][column]. InputError naming `out` for an unknown extension, a grid whose rows or
// columns do not match the titles and labels, or an invalid motion (naming its row and column);
// InputError if `out` exists and `overwrite` is kRefuse.
void write_trajectory_grid(const std::filesystem::path& out,
                           const std::vector<std::string>& column_titles,
                           const std::vector<std::string>& row_labels,
                           const std::vector<std::vector<Motion>>& motions, Overwrite overwrite);

}  // namespace jl2p::viz
