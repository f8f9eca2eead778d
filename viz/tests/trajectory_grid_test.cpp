// The Fig. 3 grid: start and end marked where the paths are, one scale per column, clear errors.
#include "jl2p/viz/trajectory_grid.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "human_motion.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "png_image.hpp"

namespace jl2p::viz {
namespace {

using ::testing::HasSubstr;
using testing::near_color;
using testing::PngImage;

// The layout constants of trajectory_grid.cpp that the geometry checks need.
constexpr int kCell = 240, kBottom = 70;

struct Centroid {
  double x = 0, y = 0;
  int pixels = 0;
};
Centroid centroid(const PngImage& image, int y0, int y1,
                  const std::function<bool(testing::Rgb8)>& match) {
  Centroid c;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (!match(image.at(x, y))) continue;
      c.x += x;
      c.y += y;
      ++c.pixels;
    }
  }
  if (c.pixels > 0) {
    c.x /= c.pixels;
    c.y /= c.pixels;
  }
  return c;
}

const auto kStartGreen = near_color(26, 166, 51, 20);
const auto kEndRed = near_color(217, 38, 38, 20);

TEST(TrajectoryGrid, OneColumnSharesItsScaleSoAHalfAsLongWalkEndsHalfAsFar) {
  testing::TempDir dir;
  // Both walk forward (+z) from the origin at 1 m/s: 4 s and 2 s (about 3.6 m and 1.6 m, the
  // speed ramps in and out over 0.5 s).
  const Motion long_walk = testing::walk(4.0, 12.5), short_walk = testing::walk(2.0, 12.5);
  write_trajectory_grid(dir / "grid.png", {"a person walks forward"}, {"long", "short"},
                        {{long_walk}, {short_walk}}, Overwrite::kRefuse);
  const PngImage image(dir / "grid.png");
  ASSERT_GT(image.width(), 0);
  const int top = image.height() - kBottom - 2 * kCell;
  ASSERT_GT(top, 20);
  const Centroid start0 = centroid(image, top, top + kCell, kStartGreen);
  const Centroid end0 = centroid(image, top, top + kCell, kEndRed);
  const Centroid start1 = centroid(image, top + kCell, top + 2 * kCell, kStartGreen);
  const Centroid end1 = centroid(image, top + kCell, top + 2 * kCell, kEndRed);
  for (const Centroid& c : {start0, end0, start1, end1}) {
    ASSERT_GT(c.pixels, 20);
  }
  // Forward is up the page: the end is above the start, straight ahead.
  EXPECT_LT(end0.y, start0.y);
  EXPECT_NEAR(end0.x, start0.x, 2.0);
  const auto end_z = [](const Motion& m) { return m.joint(m.frame_count() - 1, kit::kRoot).z(); };
  const double expected_ratio = end_z(short_walk) / end_z(long_walk);
  EXPECT_NEAR((start1.y - end1.y) / (start0.y - end0.y), expected_ratio, 0.03);
}

TEST(TrajectoryGrid, ATurnToTheLeftBendsToTheLeftOfThePage) {
  testing::TempDir dir;
  // Turning towards +x (the performer's left: yaw about +y from +z towards +x).
  write_trajectory_grid(dir / "turn.png", {"walk and turn left"}, {""},
                        {{testing::walk(4.0, 12.5, 1000.0, 0.5)}}, Overwrite::kRefuse);
  const PngImage image(dir / "turn.png");
  const Centroid start = centroid(image, 0, image.height(), kStartGreen);
  const Centroid end = centroid(image, 0, image.height(), kEndRed);
  ASSERT_GT(start.pixels, 20);
  ASSERT_GT(end.pixels, 20);
  EXPECT_LT(end.x, start.x - 20);
  EXPECT_LT(end.y, start.y - 20);
}

TEST(TrajectoryGrid, ColumnsAndRowsMustMatchTheTitlesAndLabels) {
  testing::TempDir dir;
  const Motion m = testing::walk(1.0, 12.5);
  try {
    write_trajectory_grid(dir / "g.png", {"a", "b"}, {"JL2P"}, {{m}}, Overwrite::kRefuse);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("row 0 ('JL2P') has 1 motions for 2 columns"));
  }
  EXPECT_THROW(write_trajectory_grid(dir / "g.png", {"a"}, {"x", "y"}, {{m}}, Overwrite::kRefuse),
               InputError);
  Motion empty;
  try {
    write_trajectory_grid(dir / "g.png", {"a"}, {"x"}, {{empty}}, Overwrite::kRefuse);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("row 0 column 0"));
  }
  EXPECT_THROW(write_trajectory_grid(dir / "g.bmp", {"a"}, {"x"}, {{m}}, Overwrite::kRefuse),
               InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(TrajectoryGrid, SizeFollowsTheGridAndExistingFilesAreKept) {
  testing::TempDir dir;
  const Motion m = testing::walk(1.0, 12.5);
  write_trajectory_grid(dir / "g.png", {"a", "b", "c"}, {"x", "y"}, {{m, m, m}, {m, m, m}},
                        Overwrite::kRefuse);
  const PngImage image(dir / "g.png");
  EXPECT_EQ(image.width(), 130 + 3 * kCell + 10);
  EXPECT_EQ(image.height(), 35 + 2 * kCell + kBottom);
  EXPECT_THROW(write_trajectory_grid(dir / "g.png", {"a"}, {"x"}, {{m}}, Overwrite::kRefuse),
               InputError);
  EXPECT_EQ(PngImage(dir / "g.png").width(), image.width());
  write_trajectory_grid(dir / "g.svg", {"a"}, {"x"}, {{m}}, Overwrite::kRefuse);
  EXPECT_THAT(read_file(dir / "g.svg"), HasSubstr("<svg"));
}

}  // namespace
}  // namespace jl2p::viz
