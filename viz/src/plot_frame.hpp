// Axes with ticks, grid lines and labels around a rectangle of data coordinates; shared by
// the line plots and the per-cell axes of other pictures.
#pragma once

#include <cairo.h>

#include <limits>
#include <string>

namespace jl2p::viz {

// The bounding box of the finite points seen (non-finite ones are skipped).
struct DataRange {
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  void add(double x, double y);
  bool empty() const { return !(x_min <= x_max); }
};

struct Rect {
  double left, top, right, bottom;  // canvas units, y down
};

// Where data lands on the canvas: a linear map of [x_lo, x_hi] x [y_lo, y_hi] onto the area.
struct PlotArea {
  double left, top, right, bottom;
  double x_lo, x_hi, y_lo, y_hi;
  double to_x(double x) const { return left + (x - x_lo) / (x_hi - x_lo) * (right - left); }
  double to_y(double y) const { return bottom - (y - y_lo) / (y_hi - y_lo) * (bottom - top); }
};

// Draws the frame, nice ticks (extending the range to whole ticks), light grid lines and the
// axis labels inside `outer`; returns the data area.
PlotArea draw_axes(cairo_t* cr, const Rect& outer, const DataRange& range,
                   const std::string& x_label, const std::string& y_label);

}  // namespace jl2p::viz
