#include "jl2p/retarget/retarget.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "jl2p/motion/rigid_bones.hpp"
#include "jl2p/retarget/amplitude_fit.hpp"
#include "jl2p/retarget/time_scaling.hpp"
#include "jl2p/trajectory/resample.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {

FitMode parse_fit_mode(const std::string& text, const std::string& where) {
  for (const FitMode mode : {FitMode::kTime, FitMode::kAmplitude, FitMode::kAuto, FitMode::kNone}) {
    if (text == fit_mode_name(mode)) return mode;
  }
  throw InputError(where, "expected 'time', 'amplitude', 'auto' or 'none', got '" + text + "'");
}

std::string_view fit_mode_name(FitMode mode) {
  switch (mode) {
    case FitMode::kTime: return "time";
    case FitMode::kAmplitude: return "amplitude";
    case FitMode::kAuto: return "auto";
    case FitMode::kNone: return "none";
  }
  return "auto";
}

FitMode parse_time_scaling_mode(const std::string& text, const std::string& where) {
  if (text == "auto") return FitMode::kTime;
  if (text == "none") return FitMode::kNone;
  throw InputError(where, "expected 'auto' or 'none', got '" + text + "'");
}

double AmplitudeSummary::smallest() const {
  return min_amplitude.empty() ? 1.0
                               : *std::min_element(min_amplitude.begin(), min_amplitude.end());
}

int AmplitudeSummary::smallest_joint() const {
  return smallest() < 1.0 ? limiting_joint : -1;
}

namespace {

// Per frame (dt apart): does it keep its timing? All frames for kAmplitude, the frames inside a
// span for kAuto, none otherwise.
std::vector<bool> frames_keeping_timing(const RetargetOptions& options, Eigen::Index frames,
                                        double dt) {
  std::vector<bool> keep(static_cast<std::size_t>(frames), options.fit == FitMode::kAmplitude);
  if (options.fit != FitMode::kAuto) return keep;
  for (Eigen::Index k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) * dt;
    keep[static_cast<std::size_t>(k)] =
        std::any_of(options.keep_timing.begin(), options.keep_timing.end(),
                    [t](const TimeSpan& s) { return t >= s.begin_s && t <= s.end_s; });
  }
  return keep;
}

// The targets of a path fitted in amplitude: the human's, moved by what the fit changed in what
// the targets measure (so that a frame the fit left alone keeps the human's targets exactly,
// and its report stays the human's). Heights over the floor (world-anchored position targets:
// the pelvis, the feet) stay the person's, so a stance foot stays on the floor and a lifted one
// is lifted as high while the stride shrinks (the shrunk legs alone would lift or sink the feet
// beyond first order; kept this way the robot-side checks pass more often on seed 5's corpora,
// 84.2% against 80.3%, though the shrunk legs lift the feet that high only partly and the report
// counts those frames unreachable). Direction targets are renormalised.
IkTargetFrames fitted_targets(const IkSolver& solver, const IkTargetFrames& desired,
                              const Eigen::MatrixXd& path, const Eigen::MatrixXd& fitted) {
  IkTargetFrames out = desired;
  for (Eigen::Index k = 0; k < desired.rows(); ++k) {
    if (path.row(k) == fitted.row(k)) continue;
    const std::vector<double> before = solver.measure(path.row(k).transpose());
    const std::vector<double> after = solver.measure(fitted.row(k).transpose());
    for (std::size_t i = 0; i < before.size(); ++i) {
      const IkTarget& target = solver.targets()[i / 3];
      const bool height = i % 3 == 2;
      if (height && target.kind == IkTargetKind::kPosition && target.anchor < 0) continue;
      out(k, static_cast<Eigen::Index>(i)) += after[i] - before[i];
    }
    for (std::size_t t = 0; t < solver.targets().size(); ++t) {
      if (solver.targets()[t].kind != IkTargetKind::kDirection) continue;
      auto v = out.block<1, 3>(k, static_cast<Eigen::Index>(3 * t));
      const double norm = v.norm();
      if (norm > 1e-12) v /= norm;
    }
  }
  return out;
}

// When the trajectory shows each of the human's `frames`: solved frame k (the human's fractional
// frame human_frames[k]) is IK step frames[k].step, shown at (step + delay) * dt; between them
// linearly, beyond them one human frame per dt.
std::vector<double> human_frame_times(const RetargetResult& r, int frames, double dt,
                                      double delay_knots) {
  std::vector<double> times(static_cast<std::size_t>(std::max(frames, 0)));
  const std::size_t solved = r.ik.frames.size();
  if (solved == 0 || r.human_frames.size() != solved) {
    for (std::size_t f = 0; f < times.size(); ++f) times[f] = static_cast<double>(f) * dt;
    return times;
  }
  const auto time_of = [&](std::size_t k) { return (r.ik.frames[k].step + delay_knots) * dt; };
  std::size_t k = 0;
  for (std::size_t f = 0; f < times.size(); ++f) {
    const double h = static_cast<double>(f);
    while (k + 1 < solved && r.human_frames[k + 1] <= h) ++k;
    const double h0 = r.human_frames[k];
    if (h <= h0 || k + 1 == solved) {
      times[f] = std::max(0.0, time_of(k) + (h - h0) * dt);
    } else {
      const double h1 = r.human_frames[k + 1];
      const double u = h1 > h0 ? (h - h0) / (h1 - h0) : 0.0;
      times[f] = time_of(k) + u * (time_of(k + 1) - time_of(k));
    }
  }
  return times;
}

// The travel joints: a moving base's virtual x, y and yaw (a fixed base has none, whatever
// its joints are called); per configuration value of the IK model.
std::vector<bool> travel_joints(const Mapping& mapping) {
  std::vector<bool> travel;
  for (const std::string& name : mapping.ik_model->dof_names()) {
    travel.push_back(mapping.base != BaseMotion::kFixed &&
                     (name == "base_x" || name == "base_y" || name == "base_yaw"));
  }
  return travel;
}

// A progress callback: (frames done, frames in all).
using FrameProgress = std::function<void(std::size_t, std::size_t)>;

// Progress of the path solve with two passes: its N frames of N + N (the second solve
// estimated as long); empty without a callback or a second pass.
FrameProgress path_progress(const RetargetOptions& options, bool two_passes) {
  FrameProgress on_path;
  if (options.on_frame && two_passes) {
    on_path = [&options](std::size_t done, std::size_t total) {
      options.on_frame(done, 2 * total);
    };
  }
  return on_path;
}

// Progress of the solve under the limits: its M frames after the path's `offset` frames.
FrameProgress final_progress(const RetargetOptions& options, std::size_t offset) {
  return [&options, offset](std::size_t done, std::size_t total) {
    options.on_frame(offset + done, offset + total);
  };
}

// The fits between the two solves and the targets the final solve follows: the mapped ones
// (`targets` starts there) or ones a fit made, owned here.
struct TargetFits {
  TargetFits(const Mapping& m, const IkSolver& s, const IkTargetFrames* t)
      : mapping(m), solver(s), targets(t) {}
  TargetFits(const TargetFits&) = delete;  // `targets` may point into this object
  TargetFits& operator=(const TargetFits&) = delete;

  const Mapping& mapping;
  const IkSolver& solver;
  const IkTargetFrames* targets;  // the targets the IK follows: the mapped, fitted or retimed ones
  IkTargetFrames fitted, retimed;

  // Fits `path` in amplitude over the frames in `keep` (dt apart; result in `amplitude`); when
  // the fit changes it, `path` becomes the fitted path and `targets` follows it.
  void fit_amplitude_over(const std::vector<bool>& keep, const std::vector<JointLimits>& limits,
                          double dt, Eigen::MatrixXd& path, AmplitudeSummary& amplitude) {
    AmplitudeFit fit = fit_amplitude(path, limits, travel_joints(mapping), keep, dt);
    amplitude.min_amplitude = fit.min_amplitude;
    amplitude.limiting_joint = fit.limiting_joint;
    if (fit.changed()) {
      fitted = fitted_targets(solver, *targets, path, fit.path);
      targets = &fitted;
      path = std::move(fit.path);
    }
  }

  // Resamples `targets` (dt apart) to `scaling`; sets result.human_frames and time_scale.
  void retime(const TimeScaling& scaling, double dt, RetargetResult& result) {
    std::vector<IkTargetKind> kinds;
    for (const IkTarget& t : mapping.ik_targets) kinds.push_back(t.kind);
    retimed = resample_targets(*targets, kinds, scaling, dt);
    targets = &retimed;
    const double step = retimed.rows() > 1
                            ? scaling.duration_s() / static_cast<double>(retimed.rows() - 1)
                            : 0.0;  // dt, stretched to whole steps
    for (Eigen::Index k = 0; k < retimed.rows(); ++k)
      result.human_frames.push_back(scaling.frame_at(static_cast<double>(k) * step));
    result.time_scale = static_cast<double>(retimed.rows() - 1) * dt / result.human_duration_s;
  }
};

}  // namespace

RetargetResult retarget_motion(const Mapping& mapping, const Motion& motion,
                               const std::string& source, const RetargetOptions& options) {
  RetargetResult result;
  result.fit = options.fit;
  result.human = motion;
  if (options.rigid_bones) {
    RigidBonesFit fit = fit_rigid_bones(motion, source);
    result.rigid_bones_change_mm = fit.max_change_mm;
    result.human = std::move(fit.motion);
  }
  const Motion* human = &result.human;
  result.mapped = map_motion(mapping, *human, source);
  result.human_duration_s = human->duration_s();
  IkSolver solver(*mapping.ik_model, mapping.ik_targets, mapping.ik);
  IkTrajectoryOptions trajectory_options = mapping.trajectory;
  trajectory_options.start_pose = options.start_pose;
  const double dt = 1.0 / human->fps();
  // Progress over both solves: the path (N frames, the second solve estimated as long), then the
  // solve under the limits (M frames): N + M in all.
  const auto path_frames = static_cast<std::size_t>(result.mapped.desired.rows());
  const bool two_passes = options.fit != FitMode::kNone && result.mapped.desired.rows() > 1;
  const FrameProgress on_path = path_progress(options, two_passes);
  if (options.on_frame)
    trajectory_options.on_frame = final_progress(options, two_passes ? path_frames : 0);
  TargetFits fits(mapping, solver, &result.mapped.desired);
  if (two_passes) {
    Eigen::MatrixXd path = solve_ik_path(solver, *fits.targets, dt, options.start_pose, on_path);
    const std::vector<JointLimits> limits = mapping.ik_model->dof_limits();
    const std::vector<bool> keep = frames_keeping_timing(options, path.rows(), dt);
    result.amplitude.kept_frames = static_cast<int>(std::count(keep.begin(), keep.end(), true));
    if (result.amplitude.kept_frames > 0)
      fits.fit_amplitude_over(keep, limits, dt, path, result.amplitude);
    // kAuto: the kept spans keep the human's pace in the time scaling too.
    TimeScalingOptions timing;
    if (result.amplitude.kept_frames > 0) timing.keep_pace = keep;
    const TimeScaling scaling = options.fit == FitMode::kAmplitude
                                    ? TimeScaling{}
                                    : time_scale_path(path, limits, dt, timing);
    if (scaling.duration_s() > result.human_duration_s * (1.0 + 1e-9))
      fits.retime(scaling, dt, result);
  }
  const IkTargetFrames* targets = fits.targets;
  if (result.human_frames.empty()) {
    for (Eigen::Index k = 0; k < targets->rows(); ++k)
      result.human_frames.push_back(static_cast<double>(k));
  }
  result.ik = solve_ik_trajectory(solver, *targets, dt, trajectory_options);
  // At every rate, the motion's own included, the output samples the one cubic B-spline through
  // the IK's steps: its (position, velocity, acceleration) are the curve's, so a controller (or
  // the executor) drawing through them redraws a curve within the limits. The steps themselves
  // are within limits only as finite differences; a cubic through them and their differences
  // is not (a wave's elbow needed 19.06 rad/s^2 of an 18 limit at 200 Hz).
  result.trajectory = resample_within_limits(
      result.ik.trajectory, options.rate_hz > 0.0 ? options.rate_hz : human->fps());
  result.human_frame_times_s =
      human_frame_times(result, human->frame_count(), dt, resample_delay_knots());
  return result;
}

std::vector<double> sorted_position_errors_mm(const Mapping& mapping,
                                              const IkTrajectoryResult& ik) {
  std::vector<double> errors;
  for (const IkFrameReport& frame : ik.frames) {
    for (std::size_t t = 0; t < frame.target_errors.size(); ++t) {
      if (mapping.ik_targets[t].kind == IkTargetKind::kPosition)
        errors.push_back(frame.target_errors[t]);
    }
  }
  std::sort(errors.begin(), errors.end());
  return errors;
}

bool RetargetFidelity::follows() const {
  return frames > 0 && static_cast<double>(unreachable_frames.size()) <= 0.05 * frames &&
         p95_error_mm <= 30.0;
}

RetargetFidelity summarise_fidelity(const Mapping& mapping, const RetargetResult& result) {
  RetargetFidelity f;
  const auto errors = sorted_position_errors_mm(mapping, result.ik);
  f.median_error_mm = quantile(errors, 0.5);
  f.p95_error_mm = quantile(errors, 0.95);
  f.max_error_mm = errors.empty() ? 0.0 : errors.back();
  for (const IkFrameReport& frame : result.ik.frames)
    f.worst_direction_error_deg =
        std::max(f.worst_direction_error_deg, frame.max_direction_error_deg);
  f.frames = static_cast<int>(result.ik.frames.size());
  f.unreachable_frames = result.ik.unreachable_frames;
  f.time_scale = result.time_scale;
  f.fit = result.fit;
  f.kept_frames = result.amplitude.kept_frames;
  f.smallest_amplitude = result.amplitude.smallest();
  if (const int j = result.amplitude.smallest_joint(); j >= 0)
    f.smallest_amplitude_joint = mapping.ik_model->dof_names()[static_cast<std::size_t>(j)];
  return f;
}

void print_fidelity(std::ostream& out, const RetargetFidelity& f) {
  const auto fixed1 = [](double v) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(1) << v;
    return text.str();
  };
  out << "keypoint error (mm): median " << fixed1(f.median_error_mm) << ", p95 "
      << fixed1(f.p95_error_mm) << ", max " << fixed1(f.max_error_mm) << "; worst direction error "
      << fixed1(f.worst_direction_error_deg) << " deg\n";
  out << "unreachable frames: " << f.unreachable_frames.size() << " of " << f.frames;
  for (std::size_t i = 0; i < f.unreachable_frames.size() && i < 10; ++i)
    out << (i ? ", " : " (") << f.unreachable_frames[i];
  if (!f.unreachable_frames.empty()) out << (f.unreachable_frames.size() > 10 ? ", ...)" : ")");
  out << "\n";
  if (f.fit == FitMode::kNone) {
    out << "fit: none (the human's timing and size; where the robot is slower it lags, and the "
           "lag shows as keypoint error)\n";
  } else {
    out << "fit: " << fit_mode_name(f.fit) << "; ";
    if (f.kept_frames > 0) {
      out << "timing kept over " << f.kept_frames << " of the person's frames, ";
      if (f.smallest_amplitude_joint.empty()) {
        out << "at full size";
      } else {
        out << "the motion there down to " << fixed1(100.0 * f.smallest_amplitude)
            << "% of the person's (" << f.smallest_amplitude_joint << ")";
      }
      out << (f.fit == FitMode::kAmplitude ? "\n" : "; ");
    }
    if (f.fit == FitMode::kAmplitude) {
      if (f.kept_frames == 0) out << "nothing to fit\n";  // a single frame
    } else if (f.time_scale > 1.0) {
      out << "the robot's motion lasts " << fixed1(100.0 * (f.time_scale - 1.0))
          << "% longer than the human's (slowed where the human is faster than the robot's "
             "velocity and acceleration limits)\n";
    } else {
      out << "the human's timing (within the robot's limits)\n";
    }
  }
  out << "follows the human motion: "
      << (f.follows() ? "yes"
                      : "partly (over 5% of the frames out of reach or a p95 error over 30 mm)")
      << "\n";
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (at - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace jl2p
