#include "jl2p/retarget/lafan_export.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

JointTrajectory floating_trajectory() {
  JointTrajectory t;
  t.joint_names = {"base_x",     "base_y",    "base_z", "base_yaw",
                   "base_pitch", "base_roll", "knee",   "elbow"};
  t.times_s = {0.0, 0.02};
  t.positions = Eigen::MatrixXd::Zero(2, 8);
  t.positions.row(1) << 1.0, -0.5, 0.6, std::numbers::pi / 2, 0.2, -0.1, 0.7, -1.2;
  return t;
}

TEST(LafanExport, RowsAreRootPositionQuaternionXyzwThenJoints) {
  std::ostringstream out;
  write_lafan_csv(out, floating_trajectory());
  const NumericTable table = parse_numeric_csv("c0,c1,c2,c3,c4,c5,c6,c7,c8\n" + out.str(), "lafan");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0], (std::vector<double>{0, 0, 0, 0, 0, 0, 1, 0, 0}));
  const auto& row = table.rows[1];
  EXPECT_EQ(row[0], 1.0);
  EXPECT_EQ(row[2], 0.6);
  const Eigen::Quaterniond q(row[6], row[3], row[4], row[5]);
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_TRUE(q.toRotationMatrix().isApprox(expected, 1e-12));
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  EXPECT_EQ(row[7], 0.7);
  EXPECT_EQ(row[8], -1.2);
  EXPECT_EQ(out.str().find("base"), std::string::npos);  // no header
}

// A 1 s knee bend at `rate_hz`, standing still at both ends.
JointTrajectory knee_bend(double rate_hz) {
  JointTrajectory t = floating_trajectory();
  const int steps = static_cast<int>(rate_hz) + 1;
  t.times_s.clear();
  t.positions = Eigen::MatrixXd::Zero(steps, 8);
  for (int k = 0; k < steps; ++k) {
    t.times_s.push_back(k / rate_hz);
    t.positions(k, 2) = 0.9;  // standing height
    t.positions(k, 6) = 0.5 * (1 - std::cos(2 * std::numbers::pi * k / (steps - 1)));
  }
  return t;
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(LafanExport, FilesAreWrittenAt30FpsUnlessAskedOtherwise) {
  testing::TempDir dir;
  // 50 Hz knots, 1 s: resampled to 30 fps (the B-spline lasts two knot periods longer).
  write_lafan_file(dir / "a.csv", knee_bend(50), kLafanFps, Overwrite::kRefuse);
  const auto rows = lines_of(dir / "a.csv");
  EXPECT_NEAR(static_cast<double>(rows.size()), 1.04 * 30 + 1, 1.0);
  EXPECT_EQ(rows.front().substr(0, 9), "0,0,0.9,0");
  // Knots at the asked rate are written as they are, one row each.
  write_lafan_file(dir / "b.csv", knee_bend(30), 30, Overwrite::kRefuse);
  EXPECT_EQ(lines_of(dir / "b.csv").size(), 31u);
  write_lafan_file(dir / "c.csv", knee_bend(50), 50, Overwrite::kRefuse);
  EXPECT_EQ(lines_of(dir / "c.csv").size(), 51u);
  EXPECT_THROW(write_lafan_file(dir / "c.csv", knee_bend(50), 50, Overwrite::kRefuse), InputError);
}

TEST(LafanExport, NeedsAFloatingBase) {
  JointTrajectory t = floating_trajectory();
  t.joint_names[2] = "lift";
  std::ostringstream out;
  EXPECT_THAT(testing::input_error_of([&] { write_lafan_csv(out, t); }),
              ::testing::HasSubstr("trajectory: the LAFAN layout needs a floating-base humanoid"));
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace jl2p
