#include "jl2p/viz/trajectory_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "canvas.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/utf8.hpp"
#include "plot_frame.hpp"

namespace jl2p::viz {
namespace {

constexpr double kCell = 240;    // cell side, canvas units
constexpr double kCellPad = 14;  // free border inside a cell
constexpr double kRowLabelWidth = 130;
constexpr double kTitleFont = 12, kTitleLine = 15;
constexpr double kMinExtentMm = 500;    // a path standing still still gets a readable scale
constexpr double kBottom = 70;          // scale bars and the caption
constexpr std::size_t kMaxCells = 100;  // 100 x 240 units: within cairo's 32767-pixel canvas

// Page coordinates of a floor point seen from above: page right = -x, page up = +z.
struct TopView {
  double center_x, center_z;  // mm, the column's bounding-box centre
  double scale;               // canvas units per mm
  double cell_cx, cell_cy;    // canvas, the cell centre
  double page_x(double x) const { return cell_cx - (x - center_x) * scale; }
  double page_y(double z) const { return cell_cy - (z - center_z) * scale; }
};

// Row colours: the palette without its green and red, which mark the start and the end.
Rgb row_color(std::size_t row) {
  static constexpr std::array<std::size_t, 8> kPathColors = {0, 1, 4, 5, 6, 7, 8, 9};
  return palette_color(kPathColors[row % kPathColors.size()]);
}

void check_grid(const std::filesystem::path& out, const std::vector<std::string>& column_titles,
                const std::vector<std::string>& row_labels,
                const std::vector<std::vector<Motion>>& motions) {
  if (column_titles.empty()) throw InputError(out.string(), "the grid has no column");
  // A picture at most kMaxCells cells wide and high (the widest a cairo canvas can be).
  if (column_titles.size() > kMaxCells || motions.size() > kMaxCells) {
    throw InputError(out.string(), std::to_string(column_titles.size()) + " columns x " +
                                       std::to_string(motions.size()) + " rows: at most " +
                                       std::to_string(kMaxCells) + " of each in one picture");
  }
  for (std::size_t c = 0; c < column_titles.size(); ++c) {
    check_utf8(column_titles[c], out.string() + ": column " + std::to_string(c + 1) + " title");
  }
  for (std::size_t r = 0; r < row_labels.size(); ++r) {
    check_utf8(row_labels[r], out.string() + ": row " + std::to_string(r + 1) + " label");
  }
  if (motions.size() != row_labels.size()) {
    throw InputError(out.string(), std::to_string(row_labels.size()) + " row labels for " +
                                       std::to_string(motions.size()) + " rows of motions");
  }
  for (std::size_t r = 0; r < motions.size(); ++r) {
    if (motions[r].size() != column_titles.size()) {
      throw InputError(out.string(), "row " + std::to_string(r) + " ('" + row_labels[r] +
                                         "') has " + std::to_string(motions[r].size()) +
                                         " motions for " + std::to_string(column_titles.size()) +
                                         " columns");
    }
    for (std::size_t c = 0; c < motions[r].size(); ++c) {
      motions[r][c].validate(out.string() + ": row " + std::to_string(r) + " column " +
                             std::to_string(c));
    }
  }
}

// A bar of 1, 2 or 5 x 10^k mm about a third of the cell wide, labelled.
void draw_scale_bar(cairo_t* cr, double cx, double y, double scale) {
  const double target_mm = kCell / 3 / scale;
  const double magnitude = std::pow(10.0, std::floor(std::log10(target_mm)));
  double bar_mm = magnitude;
  for (const double f : {1.0, 2.0, 5.0}) {
    if (f * magnitude <= target_mm) bar_mm = f * magnitude;
  }
  const double half = bar_mm * scale / 2;
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 2);
  cairo_move_to(cr, cx - half, y);
  cairo_line_to(cr, cx + half, y);
  cairo_move_to(cr, cx - half, y - 4);
  cairo_line_to(cr, cx - half, y + 4);
  cairo_move_to(cr, cx + half, y - 4);
  cairo_line_to(cr, cx + half, y + 4);
  cairo_stroke(cr);
  draw_text(cr, cx, y + 16, format_tick(bar_mm, bar_mm) + " mm", 11, Align::kCenter);
}

void draw_path(cairo_t* cr, const Motion& motion, const TopView& view, const Rgb& color) {
  set_color(cr, color);
  cairo_set_line_width(cr, 2);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (int f = 0; f < motion.frame_count(); ++f) {
    const Eigen::Vector3d root = motion.joint(f, kit::kRoot);
    const double px = view.page_x(root.x()), py = view.page_y(root.z());
    if (f == 0) {
      cairo_move_to(cr, px, py);
    } else {
      cairo_line_to(cr, px, py);
    }
  }
  cairo_stroke(cr);
  const Eigen::Vector3d start = motion.joint(0, kit::kRoot);
  const Eigen::Vector3d end = motion.joint(motion.frame_count() - 1, kit::kRoot);
  cairo_set_source_rgb(cr, 0.10, 0.65, 0.20);  // start: green dot
  cairo_arc(cr, view.page_x(start.x()), view.page_y(start.z()), 5, 0, 2 * std::numbers::pi);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.85, 0.15, 0.15);  // end: red square
  cairo_rectangle(cr, view.page_x(end.x()) - 4.5, view.page_y(end.z()) - 4.5, 9, 9);
  cairo_fill(cr);
}

// Column titles wrapped to the cell width. Measured on a scratch surface because the canvas
// size depends on them.
std::vector<std::vector<std::string>> wrap_titles(const std::vector<std::string>& column_titles) {
  std::vector<std::vector<std::string>> title_lines(column_titles.size());
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* measure = cairo_create(scratch);
  for (std::size_t c = 0; c < column_titles.size(); ++c) {
    title_lines[c] = wrap_text(measure, column_titles[c], kTitleFont, kCell - 8);
  }
  cairo_destroy(measure);
  cairo_surface_destroy(scratch);
  return title_lines;
}

// Where column `c`'s root paths go on the floor: x is x, y is z (mm).
DataRange column_range(const std::vector<std::vector<Motion>>& motions, std::size_t c) {
  DataRange range;
  for (std::size_t r = 0; r < motions.size(); ++r) {
    const Motion& m = motions[r][c];
    for (int f = 0; f < m.frame_count(); ++f) {
      range.add(m.joint(f, kit::kRoot).x(), m.joint(f, kit::kRoot).z());
    }
  }
  return range;
}

// Column `c` at `cell_left`: its title above `top`, one cell per row with that row's path on
// the column's common scale, and a scale bar under the cells.
void draw_column(cairo_t* cr, const std::vector<std::vector<Motion>>& motions, std::size_t c,
                 const std::vector<std::string>& title_lines, double cell_left, double top) {
  const std::size_t rows = motions.size();
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  for (std::size_t i = 0; i < title_lines.size(); ++i) {
    draw_text(cr, cell_left + kCell / 2, 12 + kTitleLine * (static_cast<double>(i) + 0.8),
              title_lines[i], kTitleFont, Align::kCenter, true);
  }
  const DataRange range = column_range(motions, c);
  const double extent =
      std::max({range.x_max - range.x_min, range.y_max - range.y_min, kMinExtentMm});
  const double scale = (kCell - 2 * kCellPad) / extent;
  for (std::size_t r = 0; r < rows; ++r) {
    const double cell_top = top + kCell * static_cast<double>(r);
    cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
    cairo_rectangle(cr, cell_left + 2, cell_top + 2, kCell - 4, kCell - 4);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    const TopView view{(range.x_min + range.x_max) / 2, (range.y_min + range.y_max) / 2, scale,
                       cell_left + kCell / 2, cell_top + kCell / 2};
    draw_path(cr, motions[r][c], view, row_color(r));
  }
  draw_scale_bar(cr, cell_left + kCell / 2, top + kCell * static_cast<double>(rows) + 14, scale);
}

// Each row's label, wrapped, right-aligned in the left margin beside its cells.
void draw_row_labels(cairo_t* cr, const std::vector<std::string>& row_labels, double top) {
  for (std::size_t r = 0; r < row_labels.size(); ++r) {
    const auto lines = wrap_text(cr, row_labels[r], 12, kRowLabelWidth - 14);
    const double mid = top + kCell * (static_cast<double>(r) + 0.5);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double offset = (static_cast<double>(i) - (static_cast<double>(lines.size()) - 1) / 2);
      draw_text(cr, kRowLabelWidth - 8, mid + 4 + 15 * offset, lines[i], 12, Align::kRight, true);
    }
  }
}

}  // namespace

void write_trajectory_grid(const std::filesystem::path& out,
                           const std::vector<std::string>& column_titles,
                           const std::vector<std::string>& row_labels,
                           const std::vector<std::vector<Motion>>& motions, Overwrite overwrite) {
  picture_format(out);
  check_grid(out, column_titles, row_labels, motions);
  const std::size_t rows = motions.size(), columns = column_titles.size();
  const bool has_row_labels =
      std::any_of(row_labels.begin(), row_labels.end(), [](const auto& l) { return !l.empty(); });
  const double left = has_row_labels ? kRowLabelWidth : 10;

  // The tallest wrapped title decides the header height.
  const std::vector<std::vector<std::string>> title_lines = wrap_titles(column_titles);
  std::size_t max_lines = 1;
  for (const auto& lines : title_lines) max_lines = std::max(max_lines, lines.size());
  const double top = 12 + kTitleLine * static_cast<double>(max_lines) + 8;
  const double width = std::max(330.0, left + kCell * static_cast<double>(columns) + 10);
  const double height = top + kCell * static_cast<double>(rows) + kBottom;

  Canvas canvas(out, width, height, overwrite);
  cairo_t* cr = canvas.cr();
  for (std::size_t c = 0; c < columns; ++c) {
    draw_column(cr, motions, c, title_lines[c], left + kCell * static_cast<double>(c), top);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  if (has_row_labels) draw_row_labels(cr, row_labels, top);
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  draw_text(cr, 10, height - 20, "top view: forward (+z) up, left (+x) to the left", 10);
  draw_text(cr, 10, height - 7, "green dot: start, red square: end", 10);
  canvas.commit();
}

}  // namespace jl2p::viz
