#include "plot_frame.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "canvas.hpp"

namespace jl2p::viz {

void DataRange::add(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  x_min = std::min(x_min, x);
  x_max = std::max(x_max, x);
  y_min = std::min(y_min, y);
  y_max = std::max(y_max, y);
}

PlotArea draw_axes(cairo_t* cr, const Rect& outer, const DataRange& range,
                   const std::string& x_label, const std::string& y_label) {
  constexpr double kTickFont = 11, kLabelFont = 13;
  const std::vector<double> x_ticks = nice_ticks(range.x_min, range.x_max, 8);
  const std::vector<double> y_ticks = nice_ticks(range.y_min, range.y_max, 6);
  const PlotArea area{outer.left,      outer.top,      outer.right,     outer.bottom,
                      x_ticks.front(), x_ticks.back(), y_ticks.front(), y_ticks.back()};
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;

  cairo_set_line_width(cr, 1);
  for (const double x : x_ticks) {
    const double px = area.to_x(x);
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, px, area.top);
    cairo_line_to(cr, px, area.bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_move_to(cr, px, area.bottom);
    cairo_line_to(cr, px, area.bottom + 5);
    cairo_stroke(cr);
    draw_text(cr, px, area.bottom + 18, format_tick(x, x_step), kTickFont, Align::kCenter);
  }
  for (const double y : y_ticks) {
    const double py = area.to_y(y);
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, area.left, py);
    cairo_line_to(cr, area.right, py);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_move_to(cr, area.left - 5, py);
    cairo_line_to(cr, area.left, py);
    cairo_stroke(cr);
    draw_text(cr, area.left - 8, py + kTickFont * 0.35, format_tick(y, y_step), kTickFont,
              Align::kRight);
  }
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_rectangle(cr, area.left, area.top, area.right - area.left, area.bottom - area.top);
  cairo_stroke(cr);
  draw_text(cr, (area.left + area.right) / 2, area.bottom + 40, x_label, kLabelFont,
            Align::kCenter);
  cairo_save(cr);
  cairo_translate(cr, area.left - 58, (area.top + area.bottom) / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  draw_text(cr, 0, 0, y_label, kLabelFont, Align::kCenter);
  cairo_restore(cr);
  return area;
}

}  // namespace jl2p::viz
