// APE, PCK and APE over time on motions with known errors, and the Table-1 joint groups.
#include "jl2p/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::eval {
namespace {

Motion sample_motion(std::uint64_t index) {
  return synth_sample(7, index, 12.5).motion.motion;
}

// The motion with every joint moved by `offset_mm`.
Motion shifted(const Motion& motion, const Eigen::Vector3d& offset_mm) {
  Motion moved = motion;
  for (int f = 0; f < moved.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j)
      moved.set_joint(f, j, motion.joint(f, j) + offset_mm);
  }
  return moved;
}

Motion first_frames(const Motion& motion, int frames) {
  return Motion(motion.positions().topRows(frames), motion.fps());
}

TEST(PositionErrors, GroundTruthAgainstItselfHasApeZeroAndPckOne) {
  const Motion truth = sample_motion(0);
  PositionErrors errors;
  errors.add(truth, truth, "sample 0");
  ASSERT_EQ(errors.sample_count(), 1u);
  for (const JointGroup& group : table1_groups()) EXPECT_EQ(errors.ape_mm(group), 0) << group.name;
  for (const double share : errors.pck()) EXPECT_EQ(share, 1);
  for (const double mm : errors.ape_over_time_mm(table1_groups().front())) EXPECT_EQ(mm, 0);
  EXPECT_EQ(errors.samples_per_frame().size(), static_cast<std::size_t>(truth.frame_count()));
}

TEST(PositionErrors, AGlobalShiftOfTenMillimetresIsAnApeOfTenEverywhere) {
  // (6, 0, 8) mm has length 10 mm; the shift moves every joint, the root included.
  const Motion truth = sample_motion(1);
  PositionErrors errors(std::vector<double>{9, 11});
  errors.add(truth, shifted(truth, {6, 0, 8}), "sample 1");
  for (const JointGroup& group : table1_groups())
    EXPECT_NEAR(errors.ape_mm(group), 10, 1e-9) << group.name;
  for (const JointGroup& part : figure6_parts()) {
    for (const double mm : errors.ape_over_time_mm(part)) EXPECT_NEAR(mm, 10, 1e-9) << part.name;
  }
  const std::vector<double> pck = errors.pck();
  ASSERT_EQ(pck.size(), 2u);
  EXPECT_EQ(pck[0], 0);  // no joint within 9 mm
  EXPECT_EQ(pck[1], 1);  // every joint within 11 mm
}

TEST(PositionErrors, OneJointsErrorReachesOnlyItsGroups) {
  const Motion truth = sample_motion(2);
  Motion generated = truth;
  for (int f = 0; f < generated.frame_count(); ++f)
    generated.set_joint(f, kit::kLW, truth.joint(f, kit::kLW) + Eigen::Vector3d(0, 21, 0));
  PositionErrors errors;
  errors.add(truth, generated, "sample 2");
  const auto& groups = table1_groups();
  const auto ape = [&](const std::string& name) {
    for (const JointGroup& group : groups) {
      if (group.name == name) return errors.ape_mm(group);
    }
    ADD_FAILURE() << "no group " << name;
    return 0.0;
  };
  EXPECT_NEAR(ape("Mean"), 1.0, 1e-12);            // 21 mm / 21 joints
  EXPECT_NEAR(ape("Mean w/o Root"), 1.05, 1e-12);  // 21 mm / 20 joints
  EXPECT_NEAR(ape("LArm"), 7.0, 1e-12);            // 21 mm / 3 joints
  for (const char* name : {"Root", "Torso", "Head", "RArm", "LHip", "RHip", "LFoot", "RFoot"})
    EXPECT_EQ(ape(name), 0) << name;
}

TEST(PositionErrors, SamplesWeighEquallyAndOnlyCommonFramesAreCompared) {
  const Motion truth = first_frames(sample_motion(3), 20);
  PositionErrors errors(std::vector<double>{30});
  // Sample A: 10 generated frames 10 mm off (the truth's 20 frames are truncated to 10).
  errors.add(truth, first_frames(shifted(truth, {10, 0, 0}), 10), "A");
  // Sample B: 20 frames 40 mm off.
  errors.add(truth, shifted(truth, {0, 40, 0}), "B");
  const JointGroup& mean = table1_groups().front();
  EXPECT_EQ(errors.samples()[0].frames, 10);
  EXPECT_NEAR(errors.ape_mm(mean), 25, 1e-9);  // (10 + 40) / 2, not weighted by frames
  const std::vector<double> per_sample = errors.sample_ape_mm(mean);
  ASSERT_EQ(per_sample.size(), 2u);
  EXPECT_NEAR(per_sample[0], 10, 1e-9);
  EXPECT_NEAR(per_sample[1], 40, 1e-9);
  EXPECT_NEAR(errors.pck()[0], 0.5, 1e-12);  // A all within 30 mm, B none
  const std::vector<double> curve = errors.ape_over_time_mm(mean);
  ASSERT_EQ(curve.size(), 20u);
  for (int f = 0; f < 20; ++f) {
    EXPECT_NEAR(curve[static_cast<std::size_t>(f)], f < 10 ? 25.0 : 40.0, 1e-9) << f;
    EXPECT_EQ(errors.samples_per_frame()[static_cast<std::size_t>(f)], f < 10 ? 2u : 1u);
  }
}

TEST(PositionErrors, RejectsMismatchedRatesBadMotionsAndBadThresholds) {
  const Motion truth = sample_motion(4);
  PositionErrors errors;
  const Motion other_rate(truth.positions(), 25.0);
  try {
    errors.add(truth, other_rate, "sample 4");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fps"), std::string::npos) << e.what();
  }
  Motion broken = truth;
  broken.positions()(1, 4) = std::nan("");
  EXPECT_THROW(errors.add(truth, broken, "sample 4"), InputError);
  EXPECT_EQ(errors.sample_count(), 0u);
  EXPECT_THROW(PositionErrors(std::vector<double>{35, -1}), InputError);
  EXPECT_TRUE(std::isnan(errors.ape_mm(table1_groups().front())));
}

TEST(JointGroups, PartsCoverEveryJointOnce) {
  std::multiset<int> table;
  for (std::size_t g = 2; g < table1_groups().size(); ++g)
    table.insert(table1_groups()[g].joints.begin(), table1_groups()[g].joints.end());
  std::multiset<int> figure;
  for (const JointGroup& part : figure6_parts())
    figure.insert(part.joints.begin(), part.joints.end());
  for (int j = 0; j < kit::kJointCount; ++j) {
    EXPECT_EQ(table.count(j), 1u) << kit::kJointNames[static_cast<std::size_t>(j)];
    EXPECT_EQ(figure.count(j), 1u) << kit::kJointNames[static_cast<std::size_t>(j)];
  }
  EXPECT_EQ(table1_groups()[0].joints.size(), 21u);
  EXPECT_EQ(table1_groups()[1].joints.size(), 20u);
}

TEST(JointGroups, ReproduceThePapersMeanColumnsFromItsPartColumns) {
  // Table 1 of the paper: Mean, Mean w/o Root, Root, Torso, Head, LArm, RArm, LHip, RHip,
  // LFoot, RFoot for Lin et al., w/o Curriculum, w/o L1, w/o Joint Emb., JL2P.
  const std::array<std::array<double, 11>, 5> rows = {{
      {54.9, 50.0, 151.6, 26.6, 35.4, 61.3, 61.6, 32.2, 32.1, 63.3, 63.2},
      {52.2, 47.9, 139.2, 24.2, 32.5, 57.3, 57.2, 30.6, 30.7, 62.9, 63.2},
      {51.7, 47.0, 145.0, 24.4, 32.8, 58.0, 57.6, 29.9, 30.7, 59.3, 59.8},
      {50.4, 45.7, 143.3, 24.0, 31.0, 55.6, 54.5, 29.7, 29.5, 59.0, 59.5},
      {49.5, 45.4, 131.1, 23.0, 31.4, 55.3, 55.0, 28.6, 29.0, 59.2, 58.8},
  }};
  const auto& groups = table1_groups();
  for (const auto& row : rows) {
    // Joint-weighted mean of the parts (columns 3..10) = Mean w/o Root, to the rounding of
    // the printed values (each part within 0.05 mm).
    double sum = 0;
    for (std::size_t g = 3; g < groups.size(); ++g)
      sum += row[g] * static_cast<double>(groups[g].joints.size());
    EXPECT_NEAR(sum / 20, row[1], 0.06) << row[0];
    EXPECT_NEAR((row[2] + 20 * row[1]) / 21, row[0], 0.1) << row[0];
  }
}

}  // namespace
}  // namespace jl2p::eval
