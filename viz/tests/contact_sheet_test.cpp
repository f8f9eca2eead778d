// Contact sheets: key frames spread over the motion, one drawn cell each, clear errors.
#include "jl2p/viz/contact_sheet.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "human_motion.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "png_image.hpp"

namespace jl2p::viz {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::PngImage;

constexpr int kCellWidth = 170, kCellHeight = 250, kCaption = 46;

TEST(KeyFrames, SpreadEvenlyIncludingFirstAndLast) {
  EXPECT_THAT(key_frame_indices(101, 5), ElementsAre(0, 25, 50, 75, 100));
  EXPECT_THAT(key_frame_indices(3, 8), ElementsAre(0, 1, 2));
  EXPECT_THAT(key_frame_indices(10, 1), ElementsAre(0));
  for (int n = 1; n <= 30; ++n) {
    const auto frames = key_frame_indices(30, n);
    ASSERT_EQ(static_cast<int>(frames.size()), n);
    EXPECT_EQ(frames.front(), 0);
    if (n > 1) {
      EXPECT_EQ(frames.back(), 29);
    }
    for (std::size_t i = 1; i < frames.size(); ++i) EXPECT_LT(frames[i - 1], frames[i]);
  }
}

TEST(ContactSheet, EveryKeyFrameCellHasASkeletonDrawnAndTheSizeFollowsTheCount) {
  testing::TempDir dir;
  const Motion wave = testing::arm_wave(4.0, 12.5);
  ContactSheetOptions options;
  options.key_frames = 6;
  options.title = "a person waves with the right hand";
  write_contact_sheet(dir / "sheet.png", wave, "wave", options, Overwrite::kRefuse);
  ASSERT_TRUE(testing::has_png_signature(dir / "sheet.png"));
  const PngImage image(dir / "sheet.png");
  EXPECT_EQ(image.width(), 6 * kCellWidth + 20);
  EXPECT_EQ(image.height(), 34 + kCellHeight + kCaption + 20);
  const auto skeleton = [](testing::Rgb8 p) {  // spine grey, left blue or right red
    return (p.r < 90 && p.g < 90 && p.b < 90) || (p.b > 180 && p.r < 100) ||
           (p.r > 180 && p.g < 80);
  };
  for (int i = 0; i < 6; ++i) {
    const int left = 10 + kCellWidth * i;
    EXPECT_GT(image.count(left, 34, left + kCellWidth, 34 + kCellHeight, skeleton), 300) << i;
  }
  // Past the last cell: nothing but white.
  EXPECT_EQ(image.count(0, 34 + kCellHeight + kCaption, image.width(), image.height(),
                        testing::not_white),
            0);
}

// From the front the raised waving arm is out to the side of the body (wide in x); from the
// side it is hidden behind the body's depth. Every view draws a skeleton in every cell.
TEST(ContactSheet, FrontAndTopViewsShowWhatTheSideViewHides) {
  testing::TempDir dir;
  const Motion wave = testing::arm_wave(4.0, 12.5);
  const auto red = [](testing::Rgb8 p) { return p.r > 180 && p.g < 80; };
  const auto skeleton = [](testing::Rgb8 p) {
    return (p.r < 90 && p.g < 90 && p.b < 90) || (p.b > 180 && p.r < 100) ||
           (p.r > 180 && p.g < 80);
  };
  std::vector<int> red_columns;
  for (const SheetView view : {SheetView::kSide, SheetView::kFront, SheetView::kTop}) {
    ContactSheetOptions options;
    options.key_frames = 3;
    options.view = view;
    const auto file = dir / ("sheet" + std::to_string(static_cast<int>(view)) + ".png");
    write_contact_sheet(file, wave, "wave", options, Overwrite::kRefuse);
    const PngImage image(file);
    int columns = 0;  // pixel columns of the middle cell (mid-wave) holding the right arm
    const int left = 10 + kCellWidth;
    for (int x = left; x < left + kCellWidth; ++x)
      columns += image.count(x, 10, x + 1, 10 + kCellHeight, red) > 0 ? 1 : 0;
    red_columns.push_back(columns);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GT(image.count(10 + kCellWidth * i, 10, 10 + kCellWidth * (i + 1), 10 + kCellHeight,
                            skeleton),
                150)
          << static_cast<int>(view) << " cell " << i;
    }
  }
  EXPECT_GT(red_columns[1], 2 * red_columns[0])
      << "front " << red_columns[1] << " side " << red_columns[0];
  EXPECT_EQ(parse_sheet_view("front", "--view"), SheetView::kFront);
  EXPECT_THROW(parse_sheet_view("diagonal", "--view"), InputError);
}

// The default view shows what the motion does: a wave (in the frontal plane) from the front, a
// walk from the side; every view is parsed by name.
TEST(ContactSheet, TheAutomaticViewIsTheOneTheMotionMovesAcross) {
  EXPECT_EQ(revealing_view(testing::arm_wave(4.0, 12.5)), SheetView::kFront);
  EXPECT_EQ(revealing_view(testing::walk(4.0, 12.5)), SheetView::kSide);
  EXPECT_EQ(ContactSheetOptions{}.view, SheetView::kAuto);
  EXPECT_EQ(parse_sheet_view("auto", "--view"), SheetView::kAuto);
  EXPECT_EQ(parse_sheet_view("side", "--view"), SheetView::kSide);
  EXPECT_EQ(parse_sheet_view("top", "--view"), SheetView::kTop);
  // The sheet drawn by default is the front one, pixel for pixel.
  testing::TempDir dir;
  const Motion wave = testing::arm_wave(4.0, 12.5);
  ContactSheetOptions options;
  options.key_frames = 3;
  write_contact_sheet(dir / "auto.png", wave, "wave", options, Overwrite::kRefuse);
  options.view = SheetView::kFront;
  write_contact_sheet(dir / "front.png", wave, "wave", options, Overwrite::kRefuse);
  options.view = SheetView::kSide;
  write_contact_sheet(dir / "side.png", wave, "wave", options, Overwrite::kRefuse);
  EXPECT_EQ(read_file(dir / "auto.png"), read_file(dir / "front.png"));
  EXPECT_NE(read_file(dir / "auto.png"), read_file(dir / "side.png"));
}

// The head has a nose, 50 mm out of its circle where the face looks: from the side (forward to
// the right), the head of a person facing forward reaches further right of the neck than left
// of it; of one turned round (yaw 180 degrees), further left. (Without the nose the circle is
// centred over the neck.)
TEST(ContactSheet, TheHeadsNoseShowsWhereTheFaceLooks) {
  testing::TempDir dir;
  struct Extent {
    int left, right, neck_x;  // px: the head's dark pixels, and the neck's column
  };
  const auto head_of = [&](double yaw_rad, const std::string& name) {
    Motion pose(2, 12.5);
    testing::HumanPose p;
    p.yaw = yaw_rad;
    for (int f = 0; f < 2; ++f) testing::set_pose(pose, f, p);
    ContactSheetOptions options;
    options.key_frames = 1;
    options.view = SheetView::kSide;
    write_contact_sheet(dir / name, pose, "pose", options, Overwrite::kRefuse);
    const PngImage image(dir / name);
    // The dark grey pixels of the cell's top quarter: the head's circle and nose, the neck.
    const auto dark = [](testing::Rgb8 q) { return q.r < 90 && q.g < 90 && q.b < 90; };
    Extent e{1 << 20, -1, 0};
    for (int y = 10; y < 10 + kCellHeight / 4; ++y) {
      for (int x = 10; x < 10 + kCellWidth; ++x) {
        if (!dark(image.at(x, y))) continue;
        e.left = std::min(e.left, x);
        e.right = std::max(e.right, x);
      }
    }
    e.neck_x = 10 + kCellWidth / 2;  // the root, under the upright neck, is the cell's middle
    return e;
  };
  const Extent ahead = head_of(0.0, "ahead.png");
  EXPECT_GT(ahead.right - ahead.neck_x, ahead.neck_x - ahead.left + 3);
  const Extent back = head_of(std::numbers::pi, "back.png");
  EXPECT_GT(back.neck_x - back.left, back.right - back.neck_x + 3);
}

TEST(ContactSheet, AMotionBelowTheFloorIsLiftedIntoItsCells) {
  testing::TempDir dir;
  const Motion wave = testing::arm_wave(2.0, 12.5);
  Motion sunk = wave;  // every joint 600 mm lower: the feet at y = -600
  for (int f = 0; f < sunk.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j) sunk.positions()(f, 3 * j + 1) -= 600;
  }
  ContactSheetOptions options;
  options.key_frames = 2;
  write_contact_sheet(dir / "a.png", wave, "wave", options, Overwrite::kRefuse);
  write_contact_sheet(dir / "b.png", sunk, "sunk", options, Overwrite::kRefuse);
  const auto drawn = [](testing::Rgb8 p) { return p.r < 200 || p.g < 200 || p.b < 200; };
  const PngImage a(dir / "a.png"), b(dir / "b.png");
  const int cell_top = 10, cell_bottom = 10 + kCellHeight;
  const int in_a = a.count(0, cell_top, a.width(), cell_bottom, drawn);
  const int in_b = b.count(0, cell_top, b.width(), cell_bottom, drawn);
  EXPECT_GT(in_b, in_a * 0.85);  // all of it inside the cell, not hanging below
}

TEST(ContactSheet, ManyKeyFramesWrapIntoRowsOfEight) {
  testing::TempDir dir;
  ContactSheetOptions options;
  options.key_frames = 12;
  write_contact_sheet(dir / "s.png", testing::walk(3.0, 12.5), "walk", options, Overwrite::kRefuse);
  const PngImage image(dir / "s.png");
  EXPECT_EQ(image.width(), 8 * kCellWidth + 20);
  EXPECT_EQ(image.height(), 10 + 2 * (kCellHeight + kCaption) + 20);
}

TEST(ContactSheet, BadCountExtensionMotionAndExistingFileAreInputErrors) {
  testing::TempDir dir;
  const Motion wave = testing::arm_wave(1.0, 12.5);
  ContactSheetOptions options;
  options.key_frames = 0;
  try {
    write_contact_sheet(dir / "s.png", wave, "wave", options, Overwrite::kRefuse);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("key frames must be 1..64, not 0"));
  }
  options.key_frames = 4;
  EXPECT_THROW(write_contact_sheet(dir / "s.gif", wave, "wave", options, Overwrite::kRefuse),
               InputError);
  Motion broken = wave;
  broken.positions()(2, 5) = NAN;
  try {
    write_contact_sheet(dir / "s.png", broken, "broken.csv", options, Overwrite::kRefuse);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("broken.csv"));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  write_contact_sheet(dir / "s.png", wave, "wave", options, Overwrite::kRefuse);
  EXPECT_THROW(write_contact_sheet(dir / "s.png", wave, "wave", options, Overwrite::kRefuse),
               InputError);
}

}  // namespace
}  // namespace jl2p::viz
