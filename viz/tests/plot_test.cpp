// Line plots: PNG/SVG/PDF by extension, drawn pixels where the data is, clear errors, no
// partial or replaced files.
#include "jl2p/viz/plot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "canvas.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "png_image.hpp"

namespace jl2p::viz {
namespace {

using ::testing::HasSubstr;
using testing::near_color;
using testing::PngImage;

LinePlot pck_like_plot() {
  LinePlot plot{"PCK", "threshold (mm)", "fraction of keypoints", {}};
  Series a{"JL2P", {}, {}}, b{"Lin et al.", {}, {}};
  for (int t = 35; t <= 55; ++t) {
    a.x.push_back(t);
    a.y.push_back(1 - std::exp(-t / 30.0));
    b.x.push_back(t);
    b.y.push_back(1 - std::exp(-t / 45.0));
  }
  plot.series = {a, b};
  return plot;
}

std::function<bool(testing::Rgb8)> palette_pixel(std::size_t index) {
  const Rgb c = palette_color(index);
  return near_color(static_cast<int>(c.r * 255), static_cast<int>(c.g * 255),
                    static_cast<int>(c.b * 255));
}

TEST(LinePlot, WritesAPngOfTheStatedSizeWithEachSeriesInItsColour) {
  testing::TempDir dir;
  write_line_plot(dir / "pck.png", pck_like_plot(), Overwrite::kRefuse);
  ASSERT_TRUE(testing::has_png_signature(dir / "pck.png"));
  const PngImage image(dir / "pck.png");
  EXPECT_EQ(image.width(), 960);
  EXPECT_EQ(image.height(), 600);
  // Both curves are drawn (2 px wide over most of the width) in palette colours 0 and 1.
  EXPECT_GT(image.count(palette_pixel(0)), 800);
  EXPECT_GT(image.count(palette_pixel(1)), 800);
}

TEST(LinePlot, ASeriesWithoutPointsDrawsOnlyItsLegendSwatch) {
  testing::TempDir dir;
  LinePlot plot = pck_like_plot();
  plot.series[0].x.clear();
  plot.series[0].y.clear();
  write_line_plot(dir / "p.png", plot, Overwrite::kRefuse);
  const PngImage image(dir / "p.png");
  EXPECT_LT(image.count(palette_pixel(0)), 150);  // the 24 x 2 legend swatch, anti-aliased
  EXPECT_GT(image.count(palette_pixel(1)), 800);
  EXPECT_GT(image.count(testing::not_white), 5000);  // frame, ticks, labels, curve
}

TEST(LinePlot, SvgAndPdfByExtension) {
  testing::TempDir dir;
  write_line_plot(dir / "p.svg", pck_like_plot(), Overwrite::kRefuse);
  write_line_plot(dir / "p.PDF", pck_like_plot(), Overwrite::kRefuse);
  const std::string svg = read_file(dir / "p.svg");
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("width=\"960pt\""));
  EXPECT_EQ(read_file(dir / "p.PDF").rfind("%PDF-", 0), 0u);
}

TEST(LinePlot, UnknownExtensionIsAnInputErrorAndWritesNothing) {
  testing::TempDir dir;
  try {
    write_line_plot(dir / "p.jpg", pck_like_plot(), Overwrite::kRefuse);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.jpg: unknown picture type '.jpg'"));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(LinePlot, RefusesToReplaceAnExistingFileUnlessAsked) {
  testing::TempDir dir;
  { std::ofstream(dir / "p.png") << "keep me"; }
  EXPECT_THROW(write_line_plot(dir / "p.png", pck_like_plot(), Overwrite::kRefuse), InputError);
  EXPECT_EQ(read_file(dir / "p.png"), "keep me");
  write_line_plot(dir / "p.png", pck_like_plot(), Overwrite::kReplace);
  EXPECT_TRUE(testing::has_png_signature(dir / "p.png"));
}

TEST(LinePlot, MismatchedSeriesAndNoFinitePointAreInputErrors) {
  testing::TempDir dir;
  LinePlot plot = pck_like_plot();
  plot.series[1].y.pop_back();
  try {
    write_line_plot(dir / "p.png", plot, Overwrite::kRefuse);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("series 1 ('Lin et al.') has 21 x values but 20 y values"));
  }
  const LinePlot nothing{"t", "x", "y", {{"nan", {NAN}, {1.0}}}};
  EXPECT_THROW(write_line_plot(dir / "q.png", nothing, Overwrite::kRefuse), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(NiceTicks, CoverTheRangeWithSteps1_2Or5TimesAPowerOfTen) {
  const auto ticks = nice_ticks(35, 55, 8);
  ASSERT_GE(ticks.size(), 2u);
  EXPECT_LE(ticks.front(), 35);
  EXPECT_GE(ticks.back(), 55);
  EXPECT_DOUBLE_EQ(ticks[1] - ticks[0], 5.0);  // 20 / 8 = 2.5, rounded up to 5
  const auto small = nice_ticks(0.0, 0.93, 6);
  EXPECT_NEAR(small[1] - small[0], 0.2, 1e-12);
  EXPECT_EQ(format_tick(small[1], 0.2), "0.2");
  EXPECT_EQ(format_tick(-1e-17, 0.2), "0.0");
  const auto degenerate = nice_ticks(3, 3, 5);
  EXPECT_LE(degenerate.front(), 3);
  EXPECT_GE(degenerate.back(), 3);
  EXPECT_GT(degenerate.back(), degenerate.front());
  // Far from zero or beyond double's reach: a few ticks, never a runaway loop.
  const auto far = nice_ticks(1e20, 1e20, 5);
  EXPECT_LE(far.size(), 1000u);
  EXPECT_LE(far.front(), 1e20);
  EXPECT_GE(far.back(), 1e20);
  EXPECT_LE(nice_ticks(-1e300, 1e300, 5).size(), 10u);
  const auto overflow = nice_ticks(-1e308, 1e308, 5);  // the span overflows to infinity
  ASSERT_EQ(overflow.size(), 2u);
  EXPECT_EQ(overflow[0], -1e308);
  EXPECT_EQ(format_tick(1e300, std::numeric_limits<double>::infinity()), "1e+300");
}

}  // namespace
}  // namespace jl2p::viz
