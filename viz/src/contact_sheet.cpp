#include "jl2p/viz/contact_sheet.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "canvas.hpp"
#include "jl2p/util/error.hpp"
#include "skeleton_style.hpp"

namespace jl2p::viz {
namespace {

constexpr double kCellWidth = 170, kCellHeight = 250;  // canvas units
constexpr double kCaption = 46;                        // text under each cell
constexpr int kMaxColumns = 8;
constexpr int kMaxKeyFrames = 64;

// One frame seen along an axis: page x = (across - root's) * scale, page y = -(up - lowest)
// * scale, nearer (larger `depth`) drawn on top. Side: across z, up y, depth -x (from the
// performer's right); front: across x, up y, depth z (facing them); top: across -x, up z,
// depth y (from above).
struct CellView {
  SheetView kind;
  Eigen::Vector3d root;  // mm: the frame's root
  double lowest;  // mm: the lowest `up` of the key frames (min 0 for side and front), at the bottom
  double scale;   // canvas units per mm
  double origin_x;  // canvas: where the root's `across` lands
  double bottom_y;  // canvas: where `lowest` lands
  double across(const Eigen::Vector3d& p) const {
    if (kind == SheetView::kSide) return p.z() - root.z();
    // Facing the performer their left (+x) is on the page's right; from above, with forward up
    // the page, it is on the left.
    return kind == SheetView::kFront ? p.x() - root.x() : root.x() - p.x();
  }
  double up(const Eigen::Vector3d& p) const {
    return kind == SheetView::kTop ? p.z() - root.z() : p.y();
  }
  double depth(const Eigen::Vector3d& p) const {
    return kind == SheetView::kSide ? -p.x() : kind == SheetView::kFront ? p.z() : p.y();
  }
  double px(const Eigen::Vector3d& p) const { return origin_x + across(p) * scale; }
  double py(const Eigen::Vector3d& p) const { return bottom_y - (up(p) - lowest) * scale; }
  double floor_y() const { return bottom_y + lowest * scale; }  // canvas: y = 0 (side, front)
};

void draw_skeleton(cairo_t* cr, const Motion& motion, int frame, const CellView& view) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  // Far bones first, so the nearer side is drawn on top.
  std::vector<int> bones;
  for (int j = 1; j < kit::kJointCount; ++j) bones.push_back(j);
  const auto depth_of = [&](int j) {
    return view.depth(motion.joint(frame, j)) +
           view.depth(motion.joint(frame, kit::kParents[static_cast<std::size_t>(j)]));
  };
  std::stable_sort(bones.begin(), bones.end(),
                   [&](int a, int b) { return depth_of(a) < depth_of(b); });
  for (const int j : bones) {
    const BodySide side = body_side(j);
    const Rgb color = side == BodySide::kLeft    ? Rgb{0.25, 0.45, 0.85}
                      : side == BodySide::kRight ? Rgb{0.85, 0.20, 0.20}
                                                 : Rgb{0.25, 0.25, 0.25};
    const Eigen::Vector3d a = motion.joint(frame, kit::kParents[static_cast<std::size_t>(j)]);
    const Eigen::Vector3d b = motion.joint(frame, j);
    set_color(cr, color);
    cairo_set_line_width(cr, side == BodySide::kCentre ? 4 : 3);
    cairo_move_to(cr, view.px(a), view.py(a));
    cairo_line_to(cr, view.px(b), view.py(b));
    cairo_stroke(cr);
    cairo_arc(cr, view.px(b), view.py(b), 2.5, 0, 2 * std::numbers::pi);
    cairo_fill(cr);
  }
  // A head circle (radius 90 mm) above the neck, and a nose: 50 mm out of the circle where the
  // face looks (across the shoulder line, square to the neck), so a nod and a look read.
  const Eigen::Vector3d head = motion.joint(frame, kit::kBUN);
  const Eigen::Vector3d neck = motion.joint(frame, kit::kBLN);
  const Eigen::Vector3d up = (head - neck).normalized();
  const Eigen::Vector3d centre = head + up * 90.0;
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  cairo_set_line_width(cr, 3);
  cairo_new_sub_path(cr);
  cairo_arc(cr, view.px(centre), view.py(centre), 90.0 * view.scale, 0, 2 * std::numbers::pi);
  cairo_stroke(cr);
  Eigen::Vector3d left = motion.joint(frame, kit::kLS) - motion.joint(frame, kit::kRS);
  left -= left.dot(up) * up;
  if (left.norm() < 1e-6) return;  // shoulders along the neck: no face direction
  const Eigen::Vector3d face = left.normalized().cross(up);  // +z for left +x, up +y
  const Eigen::Vector3d nose_from = centre + face * 90.0, nose_to = centre + face * 140.0;
  cairo_move_to(cr, view.px(nose_from), view.py(nose_from));
  cairo_line_to(cr, view.px(nose_to), view.py(nose_to));
  cairo_stroke(cr);
}

std::string time_caption(const Motion& motion, int frame) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "t = %.2f s (frame %d)", motion.time_s(frame), frame);
  return buffer;
}

// The scale shared by all cells and the `up` drawn at their bottom.
struct SheetFit {
  double lowest_mm = 0.0;  // mm: the lowest `up` of the key frames, with a margin
  double scale = 1.0;      // canvas units per mm
};

// One scale for all cells: the tallest pose (head circle included) and the widest reach
// across from the root fit. Side and front: a motion whose joints go below the floor (y < 0)
// is lifted so they stay in the cell; top: the cells span the frames' reach forward and back.
SheetFit fit_sheet(const Motion& motion, const std::vector<int>& frames, SheetView kind) {
  const bool from_above = kind == SheetView::kTop;
  double top_mm = from_above ? 300 : 1000, reach_mm = 300, lowest_mm = from_above ? -300 : 0;
  for (const int f : frames) {
    const CellView probe{kind, motion.joint(f, kit::kRoot), 0, 1, 0, 0};
    for (int j = 0; j < kit::kJointCount; ++j) {
      const Eigen::Vector3d p = motion.joint(f, j);
      lowest_mm = std::min(lowest_mm, probe.up(p) - (from_above ? 100 : 0));
      top_mm = std::max(top_mm, probe.up(p) + (from_above ? 100 : 200));
      reach_mm = std::max(reach_mm, std::abs(probe.across(p)) + (from_above ? 100 : 0));
    }
  }
  const double scale =
      std::min((kCellHeight - 30) / (top_mm - lowest_mm), (kCellWidth / 2 - 12) / reach_mm);
  return {lowest_mm, scale};
}

// The cell of frame `f` with its top left at (left, cell_top): background, the floor (side and
// front), the skeleton, the time and up to two lines of the frame's label.
void draw_cell(cairo_t* cr, const Motion& motion, int f, SheetView kind, const SheetFit& fit,
               double left, double cell_top) {
  cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
  cairo_rectangle(cr, left + 3, cell_top, kCellWidth - 6, kCellHeight);
  cairo_fill(cr);
  const CellView view{kind,      motion.joint(f, kit::kRoot), fit.lowest_mm,
                      fit.scale, left + kCellWidth / 2,       cell_top + kCellHeight - 12};
  if (kind != SheetView::kTop) {
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);  // the floor
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, left + 8, view.floor_y());
    cairo_line_to(cr, left + kCellWidth - 8, view.floor_y());
    cairo_stroke(cr);
  }
  draw_skeleton(cr, motion, f, view);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  draw_text(cr, left + kCellWidth / 2, cell_top + kCellHeight + 16, time_caption(motion, f), 11,
            Align::kCenter);
  if (!motion.labels().empty()) {
    const auto lines =
        wrap_text(cr, motion.labels()[static_cast<std::size_t>(f)], 10, kCellWidth - 10);
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
    for (std::size_t k = 0; k < lines.size() && k < 2; ++k) {
      draw_text(cr, left + kCellWidth / 2,
                cell_top + kCellHeight + 30 + 12 * static_cast<double>(k), lines[k], 10,
                Align::kCenter);
    }
  }
}

}  // namespace

SheetView parse_sheet_view(const std::string& text, const std::string& where) {
  if (text == "auto") return SheetView::kAuto;
  if (text == "side") return SheetView::kSide;
  if (text == "front") return SheetView::kFront;
  if (text == "top") return SheetView::kTop;
  throw InputError(where, "expected auto, side, front or top, got '" + text + "'");
}

SheetView revealing_view(const Motion& motion) {
  motion.validate("motion to draw");
  double across = 0, along = 0;  // mm, summed over frames and joints
  for (int f = 1; f < motion.frame_count(); ++f) {
    for (int j = 1; j < kit::kJointCount; ++j) {
      const Eigen::Vector3d moved = (motion.joint(f, j) - motion.joint(f, kit::kRoot)) -
                                    (motion.joint(0, j) - motion.joint(0, kit::kRoot));
      across += std::abs(moved.x());
      along += std::abs(moved.z());
    }
  }
  return across > along ? SheetView::kFront : SheetView::kSide;
}

std::vector<int> key_frame_indices(int frame_count, int count) {
  const int n = std::min(count, frame_count);
  std::vector<int> frames;
  if (n <= 0) return frames;
  if (n == 1) return {0};
  for (int i = 0; i < n; ++i) {
    // Rounded even spacing; with n <= frame_count the rounding keeps them strictly increasing.
    frames.push_back(
        static_cast<int>(std::lround(static_cast<double>(i) * (frame_count - 1) / (n - 1))));
  }
  return frames;
}

void write_contact_sheet(const std::filesystem::path& out, const Motion& motion,
                         const std::string& source, const ContactSheetOptions& options,
                         Overwrite overwrite) {
  picture_format(out);
  if (options.key_frames < 1 || options.key_frames > kMaxKeyFrames) {
    throw InputError(out.string(), "the number of key frames must be 1.." +
                                       std::to_string(kMaxKeyFrames) + ", not " +
                                       std::to_string(options.key_frames));
  }
  motion.validate(source);
  const std::vector<int> frames = key_frame_indices(motion.frame_count(), options.key_frames);
  const SheetView view = options.view == SheetView::kAuto ? revealing_view(motion) : options.view;
  const SheetFit fit = fit_sheet(motion, frames, view);

  const int count = static_cast<int>(frames.size());
  const int columns = std::min(count, kMaxColumns);
  const int rows = (count + kMaxColumns - 1) / kMaxColumns;
  const double header = options.title.empty() ? 10 : 34;
  const double width = std::max(300.0, kCellWidth * columns + 20);
  const double height = header + (kCellHeight + kCaption) * rows + 20;
  Canvas canvas(out, width, height, overwrite);
  cairo_t* cr = canvas.cr();
  if (!options.title.empty()) {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, width / 2, 24, options.title, 14, Align::kCenter, true);
  }
  for (int i = 0; i < count; ++i) {
    const double left = 10 + kCellWidth * (i % kMaxColumns);
    const double cell_top = header + (kCellHeight + kCaption) * (i / kMaxColumns);
    draw_cell(cr, motion, frames[static_cast<std::size_t>(i)], view, fit, left, cell_top);
  }
  canvas.commit();
}

}  // namespace jl2p::viz
