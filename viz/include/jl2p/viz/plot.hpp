// Line plots (PCK curves, APE over time, loss curves) written as PNG, SVG or PDF with cairo.
//
// The picture format follows the extension of `out` (case-insensitive): .png (raster,
// 960 x 600 pixels), .svg or .pdf (vector, 960 x 600 points). Axes carry "nice" tick values
// (1, 2 or 5 times a power of ten) covering the data, a title, axis labels, and a legend with one
// entry per series (drawn only when a series has a label). The file is written through
// AtomicFile: a failure leaves no partial picture, and an existing file is kept unless
// `overwrite` is Overwrite::kReplace.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "jl2p/util/atomic_file.hpp"

namespace jl2p::viz {

// One curve: points (x[i], y[i]) joined in order. x and y have the same length; non-finite
// points break the line (a gap) instead of being drawn.
struct Series {
  std::string label;
  std::vector<double> x, y;
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
};

// Throws InputError naming `out` for an unknown extension, a series whose x and y differ in
// length, or a plot with no finite point at all; InputError if `out` exists and `overwrite` is
// kRefuse; RuntimeError if cairo or the file system fails.
void write_line_plot(const std::filesystem::path& out, const LinePlot& plot, Overwrite overwrite);

}  // namespace jl2p::viz
