// Real mocap in: the KIT-ML release motion (MMM XML) retargets to every shipped robot within
// its limits, and BVH files of the LAFAN1, CMU and Mixamo namings written from that motion are
// detected by their joint names and retarget to the same trajectories as the KIT motion itself.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "jl2p/motion/bvh.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/motion/skeleton_map.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/shared_data.hpp"
#include "jl2p/trajectory/resample.hpp"
#include "jl2p/util/csv.hpp"
#include "limit_check.hpp"
#include "shipped_mapping.hpp"

namespace jl2p {
namespace {

const std::filesystem::path kSkeletons = std::filesystem::path(JL2P_CONFIG_DIR) / "skeletons";

MotionReadOptions shipped_read_options() {
  MotionReadOptions options;
  options.mmm_model = kSkeletons / "mmm_reference_model.xml";
  for (SkeletonMap& map : load_skeleton_maps(kSkeletons))
    options.bvh_skeletons.push_back(std::move(map));
  return options;
}

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// jl2p's own (KIT-named, metres) BVH rewritten in `map`'s naming and units, as another tool
// would write it: joints renamed (with `prefix`), a KIT leaf the map takes from an End Site
// turned into its parent's End Site (its channels dropped from every frame), an extra joint of
// the other skeleton the map drops, and every length in the map's units.
std::string in_naming(const std::string& kit_bvh, const SkeletonMap& map,
                      const std::string& prefix) {
  const double scale = 1000.0 / map.mm_per_unit;  // file units per metre
  std::istringstream in(kit_bvh);
  std::ostringstream out;
  std::vector<std::pair<int, int>> dropped_channels;  // [first, count) per frame
  int channel = 0;
  bool in_motion = false, skipping = false, first_joint = true;
  int skip_depth = 0;
  std::string pending_end;  // "End Site" text replacing a skipped leaf
  for (std::string line; std::getline(in, line);) {
    const auto w = words_of(line);
    if (in_motion) {
      if (w.empty() || w[0] == "Frames:" || w[0] == "Frame") {
        out << line << "\n";
        continue;
      }
      std::vector<double> values;
      for (const auto& s : w) values.push_back(std::stod(s));
      for (int a = 0; a < 3; ++a) values[static_cast<std::size_t>(a)] *= scale;
      std::string row;
      for (int c = 0; c < static_cast<int>(values.size()); ++c) {
        const bool gone =
            std::any_of(dropped_channels.begin(), dropped_channels.end(),
                        [&](auto r) { return c >= r.first && c < r.first + r.second; });
        if (!gone)
          row += (row.empty() ? "" : " ") + format_number(values[static_cast<std::size_t>(c)]);
      }
      out << row << "\n";
      continue;
    }
    if (!w.empty() && w[0] == "MOTION") in_motion = true;
    if (skipping) {
      if (w[0] == "{") ++skip_depth;
      if (w[0] == "}" && --skip_depth == 0) {
        skipping = false;
        out << pending_end;
      }
      if (w[0] == "OFFSET" && skip_depth == 1) {
        pending_end = "End Site\n{\nOFFSET " + format_number(std::stod(w[1]) * scale) + " " +
                      format_number(std::stod(w[2]) * scale) + " " +
                      format_number(std::stod(w[3]) * scale) + "\n}\n";
      }
      if (w[0] == "CHANNELS" && skip_depth == 1) {
        dropped_channels.push_back({channel, std::stoi(w[1])});
        channel += std::stoi(w[1]);
      }
      continue;
    }
    if (!w.empty() && (w[0] == "ROOT" || w[0] == "JOINT")) {
      const int k = kit::joint_index(w[1], "test");
      const std::string& target = map.joints[static_cast<std::size_t>(k)].front();
      if (target.ends_with(".end")) {
        skipping = true;
        skip_depth = 0;
        continue;
      }
      out << w[0] << " " << prefix << target << "\n";
      if (first_joint) {
        // A joint the map drops, with no channels: ignored by the reader.
        out << "{\nJOINT " << prefix << map.dropped.front() << "\n{\nOFFSET 0 0.1 0\nCHANNELS 0\n"
            << "End Site\n{\nOFFSET 0 0.1 0\n}\n}\n";
        first_joint = false;
        std::getline(in, line);  // the root's "{", written above
      }
      continue;
    }
    if (!w.empty() && w[0] == "OFFSET") {
      out << "OFFSET " << format_number(std::stod(w[1]) * scale) << " "
          << format_number(std::stod(w[2]) * scale) << " " << format_number(std::stod(w[3]) * scale)
          << "\n";
      continue;
    }
    if (!w.empty() && w[0] == "CHANNELS") channel += std::stoi(w[1]);
    out << line << "\n";
  }
  return out.str();
}

class RealMocap : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = testing::shared_data_dir();
    if (!dir) GTEST_SKIP() << "shared data not found (set JL2P_SHARED_DATA to ../shared/data)";
    motion_ = read_motion_file(*dir / "kit-ml/00001_mmm.xml", shipped_read_options());
  }
  Motion motion_{1, 1.0};
};

TEST_F(RealMocap, TheKitMlMotionRetargetsToEveryShippedRobotWithinLimits) {
  EXPECT_EQ(motion_.frame_count(), 378);
  EXPECT_DOUBLE_EQ(motion_.fps(), 100.0);
  for (const std::string robot :
       {"upper_body_11dof", "humanoid_20dof", "so100_arm", "wheeled_arm"}) {
    SCOPED_TRACE(robot);
    const Mapping m = testing::shipped_mapping(robot);
    const RetargetResult r = retarget_motion(m, motion_, "00001_mmm.xml");
    const auto limits = m.ik_model->dof_limits();
    EXPECT_TRUE(testing::within_limits(r.ik.trajectory, limits));
    EXPECT_TRUE(testing::within_limits(resample_within_limits(r.ik.trajectory, 100.0), limits));
  }
}

TEST_F(RealMocap, BvhOfEveryNamingRetargetsAsTheKitMotionDoes) {
  // A slice keeps the test short: 1.5 s of the walk.
  Motion part(150, motion_.fps());
  for (int f = 0; f < 150; ++f) {
    for (int j = 0; j < kit::kJointCount; ++j) part.set_joint(f, j, motion_.joint(f, j));
  }
  std::ostringstream kit_text;
  write_motion_bvh(kit_text, part);
  const MotionReadOptions options = shipped_read_options();
  const Motion kit = parse_motion_bvh(kit_text.str(), "kit.bvh", options.bvh_skeletons);
  const Mapping m = testing::shipped_mapping("humanoid_20dof");
  const JointTrajectory expected = retarget_motion(m, kit, "kit").trajectory;
  for (const SkeletonMap& map : load_skeleton_maps(kSkeletons)) {
    SCOPED_TRACE(map.name);
    const std::string prefix = map.name == "mixamo" ? "mixamorig:" : "";
    const std::string text = in_naming(kit_text.str(), map, prefix);
    std::string used;
    const Motion read = parse_motion_bvh(text, map.name + ".bvh", options.bvh_skeletons, &used);
    EXPECT_EQ(used, map.name);
    double worst_mm = 0;
    for (int f = 0; f < part.frame_count(); ++f) {
      for (int j = 0; j < kit::kJointCount; ++j)
        worst_mm = std::max(worst_mm, (read.joint(f, j) - kit.joint(f, j)).norm());
    }
    EXPECT_LT(worst_mm, 1e-6);
    // The retargeted trajectory matches the KIT motion's own within 1e-6 rad (and m).
    const JointTrajectory t = retarget_motion(m, read, map.name).trajectory;
    ASSERT_EQ(t.positions.rows(), expected.positions.rows());
    EXPECT_LT((t.positions - expected.positions).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(BvhSkeletons, AFileOfNoKnownNamingListsItsJointsAndTheSkeletonsTried) {
  const std::string text =
      "HIERARCHY\nROOT pelvis\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n"
      "JOINT thigh\n{\nOFFSET 0 -1 0\nCHANNELS 0\nEnd Site\n{\nOFFSET 0 -1 0\n}\n}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.01\n0 1 0\n";
  EXPECT_THAT(
      testing::input_error_of(
          [&] { parse_motion_bvh(text, "odd.bvh", shipped_read_options().bvh_skeletons); }),
      ::testing::AllOf(::testing::HasSubstr("odd.bvh: its joints match no known skeleton; "
                                            "it has pelvis, thigh; tried kit (no root for root), "
                                            "cmu ("),
                       ::testing::HasSubstr("lafan1.yaml: no Hips for root)"),
                       ::testing::HasSubstr("mixamo")));
}

}  // namespace
}  // namespace jl2p
