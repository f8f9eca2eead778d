#include "jl2p/motion/motion_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "test_motions.hpp"

namespace jl2p {
namespace {

std::string input_error(const std::function<void()>& action) {
  return testing::input_error_of(action);
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(MotionIo, CsvRoundTripIsExactAndStatesUnitsAndFps) {
  testing::TempDir dir;
  Motion motion = testing::make_swaying_motion(17, 12.5);
  write_motion_file(dir / "walk.csv", motion, Overwrite::kRefuse);
  const Motion back = read_motion_file(dir / "walk.csv");
  EXPECT_EQ(back.frame_count(), 17);
  EXPECT_DOUBLE_EQ(back.fps(), 12.5);
  EXPECT_EQ(back.positions(), motion.positions());  // shortest round-trip numbers: exact

  std::ifstream in(dir / "walk.csv");
  std::string comment, header;
  std::getline(in, comment);
  std::getline(in, header);
  EXPECT_EQ(comment.rfind("# ", 0), 0u);
  EXPECT_NE(comment.find("mm"), std::string::npos);
  EXPECT_NE(comment.find("y up"), std::string::npos);
  EXPECT_NE(comment.find("fps: 12.5"), std::string::npos);
  EXPECT_EQ(header.rfind("frame,time_s,root_x,root_y,root_z,BP_x,BP_y,BP_z,BT_x", 0), 0u) << header;
  EXPECT_EQ(header.substr(header.size() - 9), "RF_y,RF_z");
}

TEST(MotionIo, JsonRoundTripIsExactAndKeepsLabels) {
  testing::TempDir dir;
  Motion motion = testing::make_swaying_motion(9, 100.0);
  for (int f = 0; f < 9; ++f) motion.labels().push_back(f < 5 ? "walk" : "turn");
  write_motion_file(dir / "walk.JSON", motion, Overwrite::kRefuse);
  const Motion back = read_motion_file(dir / "walk.JSON");
  EXPECT_EQ(back.positions(), motion.positions());
  EXPECT_DOUBLE_EQ(back.fps(), 100.0);
  EXPECT_EQ(back.labels(), motion.labels());
}

TEST(MotionIo, CsvWithoutFpsCommentTakesTheRateFromTimeAndAcceptsAnyColumnOrder) {
  std::string text = "time_s,frame";
  for (int j = kit::kJointCount - 1; j >= 0; --j) {
    for (int a = 0; a < 3; ++a) text += "," + motion_csv_column(j, a);
  }
  text += "\n";
  for (int f = 0; f < 3; ++f) {
    text += std::to_string(f * 0.04) + "," + std::to_string(f);
    for (int c = 0; c < 63; ++c) text += "," + std::to_string(62 - c + f);
    text += "\n";
  }
  const Motion motion = parse_motion_csv(text, "m.csv");
  EXPECT_NEAR(motion.fps(), 25.0, 1e-9);
  // The first position column written is RF_x with value 62 + f.
  EXPECT_EQ(motion.joint(2, kit::kRF), Eigen::Vector3d(64, 63, 62));
  EXPECT_EQ(motion.joint(0, kit::kRoot), Eigen::Vector3d(2, 1, 0));
}

TEST(MotionIo, BadFilesGiveOneClearErrorNamingFileAndField) {
  testing::TempDir dir;
  EXPECT_EQ(input_error([&] { read_motion_file(dir / "walk.txt"); }),
            (dir / "walk.txt").string() +
                ": unknown motion file extension '.txt' (expected .csv, .json, .bvh, .xml (KIT-ML "
                "MMM) or .npy (HumanML3D joints))");
  EXPECT_NE(input_error([&] { read_motion_file(dir / "absent.csv"); }).find("no such file"),
            std::string::npos);

  std::ostringstream csv;
  write_motion_csv(csv, testing::make_swaying_motion(3, 10));
  std::string missing_column = csv.str();
  missing_column.replace(missing_column.find(",LK_y,"), 6, ",LK_w,");
  EXPECT_EQ(input_error([&] { parse_motion_csv(missing_column, "m.csv"); }),
            "m.csv: missing column 'LK_y'");

  std::string with_nan = csv.str();
  const auto row = with_nan.find("\n1,");
  with_nan.replace(with_nan.find(',', row + 4) + 1, 0, "nan");  // "nan<number>" in root_x
  EXPECT_NE(input_error([&] { parse_motion_csv(with_nan, "m.csv"); }).find("m.csv:4:"),
            std::string::npos);

  std::string uneven = csv.str();
  uneven.replace(uneven.find("\n2,0.2,"), 7, "\n2,0.3,");
  EXPECT_NE(input_error([&] { parse_motion_csv(uneven, "m.csv"); }).find("evenly spaced"),
            std::string::npos);

  std::string header_only = csv.str().substr(0, csv.str().find("\n0,") + 1);
  EXPECT_EQ(input_error([&] { parse_motion_csv(header_only, "m.csv"); }),
            "m.csv: motion has no frames");

  std::ostringstream json;
  write_motion_json(json, testing::make_swaying_motion(2, 10));
  const std::string good = json.str();
  std::string bad_joint = good;
  bad_joint.replace(bad_joint.find("\"LK\""), 4, "\"LQ\"");
  EXPECT_NE(input_error([&] {
              parse_motion_json(bad_joint, "m.json");
            }).find("m.json: joints[12]: unknown KIT joint 'LQ'"),
            std::string::npos);
  std::string nan_json = good;  // JSON has no NaN: writers emit null, which must be rejected
  const auto first = nan_json.find("[[") + 2;
  nan_json.replace(first, nan_json.find(',', first) - first, "null");
  EXPECT_EQ(input_error([&] { parse_motion_json(nan_json, "m.json"); }),
            "m.json: frames[0][0]: expected a number, got null");
  EXPECT_NE(input_error([&] {
              parse_motion_json(good.substr(0, good.size() / 2), "m.json");
            }).find("m.json: invalid JSON"),
            std::string::npos);
  std::string other_units = good;
  other_units.replace(other_units.find("\"mm\""), 4, "\"m\"");
  EXPECT_EQ(input_error([&] {
              parse_motion_json(other_units, "m.json");
            }).rfind("m.json: units: expected \"mm\"", 0),
            0u);
  std::string newer = good;
  newer.replace(newer.find("\"version\":1"), 11, "\"version\":7");
  EXPECT_NE(input_error([&] { parse_motion_json(newer, "m.json"); }).find("unsupported version 7"),
            std::string::npos);
}

TEST(MotionIo, WritingRefusesToReplaceAndNeverLeavesAPartialFile) {
  testing::TempDir dir;
  const Motion motion = testing::make_swaying_motion(4, 12.5);
  write_text(dir / "keep.csv", "old\n");
  EXPECT_THROW(write_motion_file(dir / "keep.csv", motion, Overwrite::kRefuse), InputError);
  std::ifstream kept(dir / "keep.csv");
  std::string line;
  std::getline(kept, line);
  EXPECT_EQ(line, "old");
  write_motion_file(dir / "keep.csv", motion, Overwrite::kReplace);
  EXPECT_EQ(read_motion_file(dir / "keep.csv").frame_count(), 4);

  Motion bad = motion;
  bad.positions()(1, 5) = std::nan("");
  EXPECT_THROW(write_motion_file(dir / "bad.json", bad, Overwrite::kRefuse), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.json"));
}

}  // namespace
}  // namespace jl2p
