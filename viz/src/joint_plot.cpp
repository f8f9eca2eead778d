#include "jl2p/viz/joint_plot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "canvas.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/utf8.hpp"
#include "plot_frame.hpp"

namespace jl2p::viz {
namespace {

constexpr double kWidth = 1020;
constexpr double kPanelWidth = kWidth / 3;
constexpr double kHeader = 50;                       // the picture's title
constexpr double kPanelTitle = 22, kPanelPlot = 96;  // per row: title, data area,
constexpr double kPanelAxes = 50;                    // then tick labels and the x label
constexpr double kRowHeight = kPanelTitle + kPanelPlot + kPanelAxes;
constexpr Rgb kLimitColor = {0.84, 0.15, 0.16};

// Finite-difference derivative of `values` over `times` (central inside, one-sided at the ends).
std::vector<double> derivative(const std::vector<double>& values,
                               const std::vector<double>& times) {
  const std::size_t n = values.size();
  std::vector<double> out(n, 0.0);
  if (n < 2) return out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    out[k] = (values[b] - values[a]) / (times[b] - times[a]);
  }
  return out;
}

std::vector<double> column(const Eigen::MatrixXd& m, int j, double scale) {
  std::vector<double> out(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index k = 0; k < m.rows(); ++k) out[static_cast<std::size_t>(k)] = m(k, j) * scale;
  return out;
}

void draw_panel(cairo_t* cr, const Rect& outer, const JointPanel& panel,
                const std::vector<double>& times) {
  DataRange range;
  for (std::size_t k = 0; k < times.size(); ++k) range.add(times[k], panel.values[k]);
  range.add(times.front(), panel.lower);  // non-finite limits are skipped
  range.add(times.front(), panel.upper);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  draw_text(cr, (outer.left + outer.right) / 2, outer.top - 8, panel.title, 12, Align::kCenter,
            true);
  const PlotArea area = draw_axes(cr, outer, range, "time (s)", panel.unit);
  cairo_save(cr);
  cairo_rectangle(cr, area.left, area.top, area.right - area.left, area.bottom - area.top);
  cairo_clip(cr);
  set_color(cr, kLimitColor);
  cairo_set_line_width(cr, 1.5);
  const double dashes[] = {6.0, 4.0};
  cairo_set_dash(cr, dashes, 2, 0);
  for (const double limit : {panel.lower, panel.upper}) {
    if (!std::isfinite(limit)) continue;
    cairo_move_to(cr, area.left, area.to_y(limit));
    cairo_line_to(cr, area.right, area.to_y(limit));
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  set_color(cr, palette_color(0));
  cairo_set_line_width(cr, 2);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double x = area.to_x(times[k]), y = area.to_y(panel.values[k]);
    if (k == 0) {
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x, y);  // a one-step trajectory still shows
    } else {
      cairo_line_to(cr, x, y);
    }
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

}  // namespace

std::vector<JointRow> joint_plot_rows(const JointTrajectory& t,
                                      const std::vector<JointLimits>& limits) {
  t.validate("trajectory");
  const auto joints = static_cast<std::size_t>(t.joint_count());
  if (joints > kMaxPlottedJoints) {
    throw InputError("trajectory", "has " + std::to_string(joints) + " joints; at most " +
                                       std::to_string(kMaxPlottedJoints) + " fit one picture");
  }
  if (!limits.empty() && limits.size() != joints) {
    throw InputError("trajectory", "has " + std::to_string(joints) + " joints but " +
                                       std::to_string(limits.size()) + " limits were given");
  }
  const std::vector<JointLimits>& bounds = limits.empty() ? t.limits : limits;
  // A value this far out is a unit or file error a picture cannot show (1e9 deg, 1e9 m).
  constexpr double kMaxPlotted = 1e9;
  std::vector<JointRow> rows;
  for (std::size_t j = 0; j < joints; ++j) {
    const int col = static_cast<int>(j);
    const bool revolute = t.joint_kind(col) == JointKind::kRevolute;
    const double scale = revolute ? 180.0 / std::numbers::pi : 1.0;
    const std::string unit = revolute ? "deg" : "m";
    const JointLimits lim = bounds.empty() ? JointLimits{} : bounds[j];
    std::vector<double> position = column(t.positions, col, scale);
    std::vector<double> velocity =
        t.velocities.size() ? column(t.velocities, col, scale) : derivative(position, t.times_s);
    std::vector<double> acceleration = t.accelerations.size() ? column(t.accelerations, col, scale)
                                                              : derivative(velocity, t.times_s);
    const std::string& name = t.joint_names[j];
    rows.push_back({name,
                    {JointPanel{name + " position", unit, std::move(position), lim.lower * scale,
                                lim.upper * scale},
                     JointPanel{name + " velocity", unit + "/s", std::move(velocity),
                                -lim.velocity * scale, lim.velocity * scale},
                     JointPanel{name + " acceleration", unit + "/s^2", std::move(acceleration),
                                -lim.acceleration * scale, lim.acceleration * scale}}});
    for (const JointPanel& panel : rows.back().panels) {
      for (const double v : panel.values) {
        if (std::abs(v) > kMaxPlotted) {
          throw InputError("trajectory", panel.title + " reaches " + format_number(v) + " " +
                                             panel.unit + ": too far out to plot");
        }
      }
    }
  }
  return rows;
}

void write_joint_plot(const std::filesystem::path& out, const JointTrajectory& trajectory,
                      const std::vector<JointLimits>& limits, const std::string& title,
                      Overwrite overwrite) {
  picture_format(out);  // a bad extension is reported before the data
  check_utf8(title, "title");
  const std::vector<JointRow> rows = joint_plot_rows(trajectory, limits);
  const double height = kHeader + static_cast<double>(rows.size()) * kRowHeight;
  Canvas canvas(out, kWidth, height, overwrite);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  draw_text(cr, kWidth / 2, 24, title, 16, Align::kCenter, true);
  draw_text(cr, kWidth / 2, 42, "dashed red: the joint's limits", 11, Align::kCenter);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double top = kHeader + static_cast<double>(r) * kRowHeight + kPanelTitle;
    for (std::size_t p = 0; p < 3; ++p) {
      const double left = static_cast<double>(p) * kPanelWidth;
      draw_panel(cr, {left + 78, top, left + kPanelWidth - 14, top + kPanelPlot}, rows[r].panels[p],
                 trajectory.times_s);
    }
  }
  canvas.commit();
}

}  // namespace jl2p::viz
