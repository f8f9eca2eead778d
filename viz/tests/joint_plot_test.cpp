// Joint plots: each joint's position, velocity and acceleration in plot units with its limits,
// derivatives by finite differences for a positions-only trajectory, clear errors.
#include "jl2p/viz/joint_plot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "canvas.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "png_image.hpp"

namespace jl2p::viz {
namespace {

using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A revolute joint at 0.5 rad/s and a prismatic lift at 0.1 m/s, positions only, 0.1 s steps.
JointTrajectory ramps() {
  JointTrajectory t;
  t.joint_names = {"yaw", "lift"};
  t.joint_kinds = {JointKind::kRevolute, JointKind::kPrismatic};
  t.limits = {{-1.0, 1.0, 2.0, 8.0}, {0.0, 0.5, 0.25, kInf}};
  for (int k = 0; k <= 10; ++k) t.times_s.push_back(0.1 * k);
  t.positions.resize(11, 2);
  for (int k = 0; k <= 10; ++k) t.positions.row(k) << 0.05 * k, 0.01 * k;
  return t;
}

TEST(JointPlot, RowsAreInDegreesOrMetresWithTheJointsLimits) {
  const std::vector<JointRow> rows = joint_plot_rows(ramps());
  ASSERT_EQ(rows.size(), 2u);
  const double deg = 180.0 / std::numbers::pi;
  const JointPanel& yaw_position = rows[0].panels[0];
  EXPECT_EQ(yaw_position.title, "yaw position");
  EXPECT_EQ(yaw_position.unit, "deg");
  EXPECT_NEAR(yaw_position.values[10], 0.5 * deg, 1e-12);
  EXPECT_NEAR(yaw_position.upper, 1.0 * deg, 1e-12);
  // Finite differences of a ramp: its slope everywhere, a zero acceleration.
  for (const double v : rows[0].panels[1].values) EXPECT_NEAR(v, 0.5 * deg, 1e-9);
  for (const double a : rows[0].panels[2].values) EXPECT_NEAR(a, 0.0, 1e-6);
  EXPECT_EQ(rows[0].panels[1].unit, "deg/s");
  EXPECT_NEAR(rows[0].panels[1].lower, -2.0 * deg, 1e-12);
  EXPECT_NEAR(rows[0].panels[2].upper, 8.0 * deg, 1e-12);
  const JointRow& lift = rows[1];
  EXPECT_EQ(lift.panels[2].unit, "m/s^2");
  for (const double v : lift.panels[1].values) EXPECT_NEAR(v, 0.1, 1e-12);
  EXPECT_EQ(lift.panels[0].lower, 0.0);
  EXPECT_EQ(lift.panels[2].upper, kInf);  // no limit: nothing drawn
}

TEST(JointPlot, TheTrajectorysOwnDerivativesAndGivenLimitsWin) {
  JointTrajectory t = ramps();
  t.velocities = Eigen::MatrixXd::Constant(11, 2, 0.3);
  t.accelerations = Eigen::MatrixXd::Constant(11, 2, -0.2);
  const std::vector<JointRow> rows =
      joint_plot_rows(t, {{-0.5, 0.5, 1.0, 1.0}, {0.0, 0.4, 0.2, 0.1}});
  EXPECT_NEAR(rows[1].panels[1].values[3], 0.3, 1e-15);
  EXPECT_NEAR(rows[1].panels[2].values[3], -0.2, 1e-15);
  EXPECT_EQ(rows[1].panels[0].upper, 0.4);
  EXPECT_EQ(rows[1].panels[2].lower, -0.1);
  EXPECT_THAT(testing::input_error_of([&] { joint_plot_rows(t, {{}}); }),
              HasSubstr("trajectory: has 2 joints but 1 limits were given"));
}

TEST(JointPlot, DrawsTheCurveAndTheLimitsOfEveryJoint) {
  testing::TempDir dir;
  write_joint_plot(dir / "j.png", ramps(), {}, "ramps", Overwrite::kRefuse);
  const testing::PngImage image(dir / "j.png");
  EXPECT_EQ(image.width(), 1020);
  const int row_height = image.height() / 2;  // two joint rows below a short header
  const Rgb blue = palette_color(0);
  const auto curve =
      testing::near_color(static_cast<int>(blue.r * 255), static_cast<int>(blue.g * 255),
                          static_cast<int>(blue.b * 255));
  const auto limit = testing::near_color(214, 38, 41, 30);
  for (int row = 0; row < 2; ++row) {
    const int top = image.height() - (2 - row) * row_height;
    // Position, velocity and acceleration panels each show the curve; the limits are dashed.
    for (int panel = 0; panel < 3; ++panel) {
      const int left = panel * 340;
      EXPECT_GT(image.count(left, top, left + 340, top + row_height, curve), 150)
          << "row " << row << " panel " << panel;
    }
    EXPECT_GT(image.count(0, top, 1020, top + row_height, limit), 200) << "row " << row;
  }
}

TEST(JointPlot, BadInputIsOneErrorAndWritesNothing) {
  testing::TempDir dir;
  EXPECT_THAT(testing::input_error_of(
                  [&] { write_joint_plot(dir / "j.bmp", ramps(), {}, "", Overwrite::kRefuse); }),
              HasSubstr("j.bmp"));
  JointTrajectory wide = ramps();
  wide.joint_names.clear();
  wide.joint_kinds.clear();
  wide.limits.clear();
  for (int j = 0; j <= static_cast<int>(kMaxPlottedJoints); ++j)
    wide.joint_names.push_back("j" + std::to_string(j));
  wide.positions = Eigen::MatrixXd::Zero(11, static_cast<Eigen::Index>(kMaxPlottedJoints) + 1);
  EXPECT_THAT(testing::input_error_of(
                  [&] { write_joint_plot(dir / "j.png", wide, {}, "", Overwrite::kRefuse); }),
              HasSubstr("trajectory: has 101 joints; at most 100 fit one picture"));
  JointTrajectory far = ramps();
  far.positions(3, 0) = 1e20;  // radians: a unit or file error
  EXPECT_THAT(testing::input_error_of(
                  [&] { write_joint_plot(dir / "j.png", far, {}, "", Overwrite::kRefuse); }),
              HasSubstr("trajectory: yaw position reaches 5.729577951308233e+21 deg: too far out"));
  JointTrajectory nan = ramps();
  nan.positions(3, 0) = std::nan("");
  EXPECT_THROW(write_joint_plot(dir / "j.png", nan, {}, "", Overwrite::kRefuse), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace jl2p::viz
