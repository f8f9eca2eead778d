#include "jl2p/viz/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "canvas.hpp"
#include "jl2p/util/error.hpp"
#include "plot_frame.hpp"

namespace jl2p::viz {
namespace {

constexpr double kWidth = 960, kHeight = 600;

void draw_legend(cairo_t* cr, const LinePlot& plot, const PlotArea& area) {
  constexpr double kFont = 12, kRow = 18, kSwatch = 24, kPad = 8;
  double widest = 0;
  int rows = 0;
  for (const Series& s : plot.series) {
    if (s.label.empty()) continue;
    widest = std::max(widest, text_width(cr, s.label, kFont));
    ++rows;
  }
  if (rows == 0) return;
  const double box_w = kPad * 3 + kSwatch + widest, box_h = kPad * 2 + rows * kRow;
  const double x = area.right - box_w - 8, y = area.top + 8;
  cairo_rectangle(cr, x, y, box_w, box_h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
  double row_y = y + kPad + kRow / 2;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    if (plot.series[i].label.empty()) continue;
    set_color(cr, palette_color(i));
    cairo_set_line_width(cr, 2);
    cairo_move_to(cr, x + kPad, row_y);
    cairo_line_to(cr, x + kPad + kSwatch, row_y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, x + kPad * 2 + kSwatch, row_y + kFont * 0.35, plot.series[i].label, kFont);
    row_y += kRow;
  }
}

}  // namespace

void write_line_plot(const std::filesystem::path& out, const LinePlot& plot, Overwrite overwrite) {
  picture_format(out);  // a bad extension is reported before the data
  DataRange range;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    if (s.x.size() != s.y.size()) {
      throw InputError(out.string(), "series " + std::to_string(i) + " ('" + s.label + "') has " +
                                         std::to_string(s.x.size()) + " x values but " +
                                         std::to_string(s.y.size()) + " y values");
    }
    for (std::size_t k = 0; k < s.x.size(); ++k) range.add(s.x[k], s.y[k]);
  }
  if (range.empty()) throw InputError(out.string(), "the plot has no finite point to draw");
  // Headroom for the legend (top right), so it covers less of the curves.
  const bool has_legend = std::any_of(plot.series.begin(), plot.series.end(),
                                      [](const Series& s) { return !s.label.empty(); });
  if (has_legend) range.add(range.x_max, range.y_max + 0.15 * (range.y_max - range.y_min));

  Canvas canvas(out, kWidth, kHeight, overwrite);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  draw_text(cr, kWidth / 2, 30, plot.title, 16, Align::kCenter, true);
  const PlotArea area =
      draw_axes(cr, {80, 50, kWidth - 24, kHeight - 60}, range, plot.x_label, plot.y_label);
  cairo_save(cr);
  cairo_rectangle(cr, area.left, area.top, area.right - area.left, area.bottom - area.top);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    set_color(cr, palette_color(i));
    cairo_set_line_width(cr, 2);
    bool pen_down = false;
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        pen_down = false;  // a gap
        continue;
      }
      const double px = area.to_x(s.x[k]), py = area.to_y(s.y[k]);
      if (pen_down) {
        cairo_line_to(cr, px, py);
      } else {
        cairo_move_to(cr, px, py);
        cairo_line_to(cr, px, py);  // a lone point still shows (round cap)
      }
      pen_down = true;
    }
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  draw_legend(cr, plot, area);
  canvas.commit();
}

}  // namespace jl2p::viz
