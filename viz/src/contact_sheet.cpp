#include "jl2p/viz/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "canvas.hpp"
#include "jl2p/util/error.hpp"
#include "skeleton_style.hpp"

namespace jl2p::viz {
namespace {

constexpr double kCellWidth = 170, kCellHeight = 250;  // canvas units
constexpr double kCaption = 46;                         // text under each cell
constexpr int kMaxColumns = 8;
constexpr int kMaxKeyFrames = 64;

// Side view of one frame: page x = (z - root z), page y = -(y - lowest y), times `scale`.
struct SideView {
  double root_z;    // mm
  double lowest_y;  // mm: min(0, the lowest joint of the key frames), at the cell's bottom
  double scale;     // canvas units per mm
  double origin_x;  // canvas: where the root's z lands
  double bottom_y;  // canvas: where lowest_y lands
  double px(const Eigen::Vector3d& p) const { return origin_x + (p.z() - root_z) * scale; }
  double py(const Eigen::Vector3d& p) const { return bottom_y - (p.y() - lowest_y) * scale; }
  double floor_y() const { return bottom_y + lowest_y * scale; }  // canvas: y = 0
};

void draw_skeleton(cairo_t* cr, const Motion& motion, int frame, const SideView& view) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  // Left behind, centre, right in front (the viewer stands at the performer's right).
  for (const BodySide side : {BodySide::kLeft, BodySide::kCentre, BodySide::kRight}) {
    const Rgb color = side == BodySide::kLeft    ? Rgb{0.25, 0.45, 0.85}
                      : side == BodySide::kRight ? Rgb{0.85, 0.20, 0.20}
                                                 : Rgb{0.25, 0.25, 0.25};
    for (int j = 1; j < kit::kJointCount; ++j) {
      if (body_side(j) != side) continue;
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
  }
  const Eigen::Vector3d head = motion.joint(frame, kit::kBUN);  // a head circle above the neck
  const Eigen::Vector3d neck = motion.joint(frame, kit::kBLN);
  const Eigen::Vector3d centre = head + (head - neck).normalized() * 90.0;
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  cairo_set_line_width(cr, 3);
  cairo_new_sub_path(cr);
  cairo_arc(cr, view.px(centre), view.py(centre), 90.0 * view.scale, 0, 2 * std::numbers::pi);
  cairo_stroke(cr);
}

std::string time_caption(const Motion& motion, int frame) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "t = %.2f s (frame %d)", motion.time_s(frame), frame);
  return buffer;
}

}  // namespace

std::vector<int> key_frame_indices(int frame_count, int count) {
  const int n = std::min(count, frame_count);
  std::vector<int> frames;
  if (n <= 0) return frames;
  if (n == 1) return {0};
  for (int i = 0; i < n; ++i) {
    // Rounded even spacing; with n <= frame_count the rounding keeps them strictly increasing.
    frames.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (frame_count - 1) /
                                                  (n - 1))));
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

  // One scale for all cells: the tallest pose (head circle included) and the widest reach
  // forward or back from the root fit.
  // A motion whose joints go below the floor (y < 0) is lifted so they stay in the cell.
  double top_mm = 1000, reach_mm = 300, lowest_mm = 0;
  for (const int f : frames) {
    const double root_z = motion.joint(f, kit::kRoot).z();
    for (int j = 0; j < kit::kJointCount; ++j) {
      lowest_mm = std::min(lowest_mm, motion.joint(f, j).y());
      top_mm = std::max(top_mm, motion.joint(f, j).y() + 200);
      reach_mm = std::max(reach_mm, std::abs(motion.joint(f, j).z() - root_z));
    }
  }
  const double scale =
      std::min((kCellHeight - 30) / (top_mm - lowest_mm), (kCellWidth / 2 - 12) / reach_mm);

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
    const int f = frames[static_cast<std::size_t>(i)];
    const double left = 10 + kCellWidth * (i % kMaxColumns);
    const double top = header + (kCellHeight + kCaption) * (i / kMaxColumns);
    cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
    cairo_rectangle(cr, left + 3, top, kCellWidth - 6, kCellHeight);
    cairo_fill(cr);
    const SideView view{motion.joint(f, kit::kRoot).z(), lowest_mm, scale, left + kCellWidth / 2,
                        top + kCellHeight - 12};
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);  // the floor
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, left + 8, view.floor_y());
    cairo_line_to(cr, left + kCellWidth - 8, view.floor_y());
    cairo_stroke(cr);
    draw_skeleton(cr, motion, f, view);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, left + kCellWidth / 2, top + kCellHeight + 16, time_caption(motion, f), 11,
              Align::kCenter);
    if (!motion.labels().empty()) {
      const auto lines = wrap_text(cr, motion.labels()[static_cast<std::size_t>(f)], 10,
                                   kCellWidth - 10);
      cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
      for (std::size_t k = 0; k < lines.size() && k < 2; ++k) {
        draw_text(cr, left + kCellWidth / 2, top + kCellHeight + 30 + 12 * static_cast<double>(k),
                  lines[k], 10, Align::kCenter);
      }
    }
  }
  canvas.commit();
}

}  // namespace jl2p::viz
