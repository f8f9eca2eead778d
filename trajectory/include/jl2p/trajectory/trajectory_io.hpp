// Reading and writing JointTrajectory files: CSV (for spreadsheets, plotting and controllers)
// and JSON (the same content plus units, joint kinds and limits).
//
// CSV (the project's one CSV format, jl2p/util/csv.hpp):
//   # jl2p joint trajectory, format 1
//   # units: time s; revolute joints rad, rad/s, rad/s^2; prismatic joints m, m/s, m/s^2
//   # prismatic joints: lift
//   time_s,torso_yaw,lift,torso_yaw_velocity,lift_velocity
//   0,0,0.1,0,0
// One row per time step: `time_s`, then the position of each joint, then one `<joint>_velocity`
// column per joint (same order) and after those `<joint>_acceleration` (both left out of the
// positions-only form; a reader takes either).
// With `--degrees` the units line reads "revolute joints deg, deg/s, deg/s^2"; prismatic joints
// stay in metres. A reader without the comments assumes radians and revolute joints.
//
// JSON:
//   {"format": "jl2p joint trajectory", "version": 1,
//    "units": {"time": "s", "revolute": "rad", "prismatic": "m"},
//    "joints": [{"name": "torso_yaw", "type": "revolute",
//                "limits": {"lower": -1.5, "upper": 1.5, "velocity": 2, "acceleration": 8}}],
//    "times_s": [0, 0.01], "positions": [[0], [0.01]],
//    "velocities": [[0], [1]], "accelerations": [[0], [100]]}
// "velocities", "accelerations" and "limits" are optional; limits are in the file's units and
// a limit of null means "none" (infinite). "revolute" is "rad" or "deg".
//
// Whatever the file's units, a JointTrajectory in memory is in radians and metres.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>

#include "jl2p/trajectory/joint_trajectory.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p {

enum class AngleUnit { kRadians, kDegrees };

// By default a file carries what a controller needs (a ROS JointTrajectory's content): times
// from the start, positions, velocities and accelerations. `positions_only()` is the short form.
struct TrajectoryFileOptions {
  AngleUnit angle_unit = AngleUnit::kRadians;  // unit of revolute joints in the file
  bool include_velocities = true;              // the trajectory must have velocities
  bool include_accelerations = true;           // the trajectory must have accelerations

  static TrajectoryFileOptions positions_only(AngleUnit unit = AngleUnit::kRadians) {
    return {unit, false, false};
  }
};

// Format-1 writers. The trajectory is validated first (InputError naming "trajectory"); asking
// for velocities or accelerations it does not have is an InputError too.
void write_trajectory_csv(std::ostream& out, const JointTrajectory& trajectory,
                          const TrajectoryFileOptions& options = {});
void write_trajectory_json(std::ostream& out, const JointTrajectory& trajectory,
                           const TrajectoryFileOptions& options = {});
// Writes `path` atomically, as CSV or JSON by its extension (.csv, .json; anything else is an
// InputError). An existing file is replaced only with Overwrite::kReplace.
void write_trajectory_file(const std::filesystem::path& path, const JointTrajectory& trajectory,
                           const TrajectoryFileOptions& options = {},
                           Overwrite overwrite = Overwrite::kRefuse);
// The same into `file` (its target's extension says the format), left for the caller to commit.
void write_trajectory_file(AtomicFile& file, const JointTrajectory& trajectory,
                           const TrajectoryFileOptions& options = {});

// InputError unless `path` ends in .csv or .json (any case): check before long work.
void check_trajectory_file_type(const std::filesystem::path& path);

// Readers: the trajectory in radians and metres, validated. Every problem is one InputError
// naming the file (and line, column or JSON field).
JointTrajectory parse_trajectory_csv(std::string_view text, const std::string& source_name);
JointTrajectory parse_trajectory_json(std::string_view text, const std::string& source_name);
// Reads a .csv or .json trajectory file (by extension).
JointTrajectory read_trajectory_file(const std::filesystem::path& path);

}  // namespace jl2p
