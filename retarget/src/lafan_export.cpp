#include "jl2p/retarget/lafan_export.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>

#include "jl2p/trajectory/resample.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

constexpr std::array<const char*, 6> kFloatingBase = {"base_x",   "base_y",     "base_z",
                                                      "base_yaw", "base_pitch", "base_roll"};

void check_floating(const JointTrajectory& t) {
  t.validate("trajectory");
  bool floating = t.joint_count() > 6;
  for (std::size_t i = 0; floating && i < kFloatingBase.size(); ++i) {
    floating = t.joint_names[i] == kFloatingBase[i];
  }
  if (!floating) {
    throw InputError("trajectory",
                     "the LAFAN layout needs a floating-base humanoid (a mapping with "
                     "'base: floating'), this trajectory has none");
  }
}

}  // namespace

void write_lafan_csv(std::ostream& out, const JointTrajectory& t) {
  check_floating(t);
  // Rows are written by hand: the layout has no header line (CsvWriter always writes one).
  std::string line;
  for (int k = 0; k < t.step_count(); ++k) {
    const auto q = t.positions.row(k);
    const Eigen::Quaterniond r = Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(q[5], Eigen::Vector3d::UnitX());
    const std::array<double, 7> root = {q[0], q[1], q[2], r.x(), r.y(), r.z(), r.w()};
    line.clear();
    for (double v : root) line += format_number(v) + ",";
    for (int j = 6; j < t.joint_count(); ++j)
      line += format_number(q[j]) + (j + 1 < t.joint_count() ? "," : "");
    out << line << "\n";
  }
}

void write_lafan_file(AtomicFile& file, const JointTrajectory& knots, double fps) {
  check_floating(knots);
  if (!(fps > 0.0) || !std::isfinite(fps)) throw InputError("fps", "must be a positive number");
  const bool at_rate =
      knots.step_count() < 2 || std::abs((knots.times_s[1] - knots.times_s[0]) * fps - 1.0) < 1e-9;
  write_lafan_csv(file.stream(), at_rate ? knots : resample_within_limits(knots, fps));
}

void write_lafan_file(const std::filesystem::path& path, const JointTrajectory& knots, double fps,
                      Overwrite overwrite) {
  check_floating(knots);
  AtomicFile file(path, overwrite);
  write_lafan_file(file, knots, fps);
  file.commit();
}

}  // namespace jl2p
