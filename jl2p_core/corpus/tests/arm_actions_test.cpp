// Tests of the arm and head actions' animation (issue 30): every clause is a plausible motion
// (rigid bones, the feet planted, human speeds, from rest to rest) that makes what it states,
// drawn afresh by seed in varied mode and one motion in canonical mode. What the checker makes
// of them is in jl2p_core/checker/tests/arm_checks_test.cpp.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "jl2p/corpus/procedural.hpp"
#include "jl2p/motion/bvh.hpp"

namespace jl2p {
namespace {

using Vec3 = Eigen::Vector3d;

// Every arm and head action with each value of each attribute it takes.
const std::vector<std::string>& arm_clauses() {
  static const std::vector<std::string> clauses = [] {
    std::vector<std::string> c;
    for (const char* side : {"left", "right"})
      for (const char* dir : {"forward", "left", "right", "up", "down"})
        c.push_back(std::string("point side=") + side + " dir=" + dir);
    for (const char* side : {"left", "right", "both"})
      for (const char* dir : {"forward", "up", "down"})
        c.push_back(std::string("reach side=") + side + " dir=" + dir);
    for (const char* side : {"left", "right"})
      for (const char* pattern : {"back_and_forth", "circles"})
        for (const char* extra : {" count=1", " count=4", " seconds=2.5", ""})
          c.push_back(std::string("wipe side=") + side + " pattern=" + pattern + extra);
    for (const char* side : {"left", "right"})
      for (const char* style : {"overarm", "underarm"})
        c.push_back(std::string("throw side=") + side + " style=" + style);
    for (const char* side : {"left", "right", "both"})
      for (const char* extra : {" count=1", " count=3", ""})
        c.push_back(std::string("punch side=") + side + extra);
    for (const char* extra : {" count=1", " count=5", ""}) c.push_back(std::string("clap") + extra);
    for (const char* dir : {"up", "out"})
      for (const char* extra : {" seconds=3", ""})
        c.push_back(std::string("stretch dir=") + dir + extra);
    for (const char* extra : {" count=1", " count=4", ""}) c.push_back(std::string("nod") + extra);
    for (const char* dir : {"up", "down", "left", "right"})
      c.push_back(std::string("look dir=") + dir);
    return c;
  }();
  return clauses;
}

ProceduralMotion animate_text(const std::string& description, double height, double fps,
                              std::uint64_t seed, Variation variation) {
  std::mt19937_64 body_rng(seed * 7 + 1);
  const BodyShape body = make_body(height, body_rng);
  std::mt19937_64 rng(seed + 100);
  return animate(parse_description(description, "test"), body, fps, rng, variation);
}

double speed_mm_per_s(const Motion& motion, int frame, int joint) {
  return (motion.joint(frame, joint) - motion.joint(frame - 1, joint)).norm() * motion.fps();
}

// The fastest a joint may go: a throw's or a punch's arm 12 m/s (a whip), all else 4 m/s.
double speed_limit(const std::string& clause, int joint) {
  const bool arm = joint == kit::kLW || joint == kit::kRW || joint == kit::kLE || joint == kit::kRE;
  const bool ballistic = clause.starts_with("throw") || clause.starts_with("punch");
  // Raising the arms (procedural.cpp, as before issue 30) sweeps up to 170 deg in 0.6-0.9 s:
  // the wrist peaks near 4.6 m/s.
  const bool raise = clause.starts_with("raise_arms");
  return arm && ballistic ? 12000.0 : arm && raise ? 5000.0 : 4000.0;
}

// The joints above the hips (the legs' follow the idles' sway of the root over still feet).
constexpr std::array<int, 10> kUpperBody = {kit::kBP, kit::kBT, kit::kBLN, kit::kBUN, kit::kLS,
                                            kit::kLE, kit::kLW, kit::kRS,  kit::kRE,  kit::kRW};

// Rigid bones, nothing below the floor, the toes where they stand, speeds in the limit, and the
// clause starting and ending in the pose of the idles beside it (the upper body from the root).
void expect_plausible(const ProceduralMotion& result, const std::string& what,
                      const std::string& clause) {
  const Motion& motion = result.motion;
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j) {
      const int parent = kBvhParents[static_cast<std::size_t>(j)];
      if (j > 0) {
        ASSERT_NEAR((motion.joint(f, j) - motion.joint(f, parent)).norm(),
                    (motion.joint(0, j) - motion.joint(0, parent)).norm(), 1e-6)
            << what << " bone " << kit::kJointNames[static_cast<std::size_t>(j)] << " frame " << f;
      }
      ASSERT_GE(motion.joint(f, j).y(), -1e-6) << what << " below the floor at frame " << f;
      if (f > 0) {
        ASSERT_LT(speed_mm_per_s(motion, f, j), speed_limit(clause, j))
            << what << " " << kit::kJointNames[static_cast<std::size_t>(j)] << " frame " << f;
      }
    }
    for (const int toe : {kit::kLF, kit::kRF})
      ASSERT_LT((motion.joint(f, toe) - motion.joint(0, toe)).norm(), 0.5)
          << what << " a toe moved at frame " << f;
  }
  for (const ClauseRealisation& c : result.clauses) {
    for (const auto& [frame, idle] :
         {std::pair{c.first_frame, c.first_frame - 1}, std::pair{c.end_frame - 1, c.end_frame}}) {
      if (idle < 0 || idle >= motion.frame_count()) continue;
      for (const int j : kUpperBody)
        EXPECT_LT(((motion.joint(frame, j) - motion.joint(frame, kit::kRoot)) -
                   (motion.joint(idle, j) - motion.joint(idle, kit::kRoot)))
                      .norm(),
                  1.0)
            << what << " not at rest at frame " << frame;
    }
  }
}

TEST(ArmActions, AreRigidPlantedSmoothAndGoFromRestToRest) {
  for (const std::string& clause : arm_clauses())
    for (const Variation variation : {Variation::kCanonical, Variation::kVaried})
      for (const double fps : {12.5, 100.0})
        for (const double height : {1600.0, 1900.0}) {
          const std::uint64_t seed = static_cast<std::uint64_t>(height) + (fps > 50 ? 1 : 0);
          const std::string what = clause + " at " + std::to_string(fps) + " fps, " +
                                   std::to_string(height) + " mm, " +
                                   (variation == Variation::kVaried ? "varied" : "canonical");
          expect_plausible(animate_text(clause, height, fps, seed, variation), what, clause);
        }
}

// The same after a sit: the arm and head actions done seated.
TEST(ArmActions, WorkSeated) {
  for (const std::string clause :
       {"point side=right dir=left", "point side=left dir=up", "reach side=both dir=up",
        "reach side=right dir=forward", "reach side=left dir=down", "clap count=3",
        "punch side=both count=2", "stretch dir=up", "stretch dir=out seconds=2", "nod count=2",
        "look dir=right", "look dir=up", "raise_arms side=both", "raise_arms side=left",
        "wave side=right count=2"})
    for (const Variation variation : {Variation::kCanonical, Variation::kVaried}) {
      const ProceduralMotion result = animate_text("sit; " + clause, 1750, 12.5, 4, variation);
      expect_plausible(result, "seated " + clause, clause);
      // Seated all through the gesture: the root at most at 0.7 of its standing height.
      const ClauseRealisation& gesture = result.clauses.at(1);
      for (int f = gesture.first_frame; f < gesture.end_frame; ++f)
        ASSERT_LT(result.motion.joint(f, kit::kRoot).y(),
                  0.7 * result.motion.joint(0, kit::kRoot).y())
            << clause << " rose from the seat at frame " << f;
    }
}

// In the facing frame of heading 0 (x left, y up, z forward), the wrist of `arm` (0 left) from
// its shoulder at `frame`, and the arm's length.
Vec3 wrist_from_shoulder(const Motion& motion, int frame, int arm) {
  return motion.joint(frame, arm == 0 ? kit::kLW : kit::kRW) -
         motion.joint(frame, arm == 0 ? kit::kLS : kit::kRS);
}
double arm_length(const Motion& motion) {
  return (motion.joint(0, kit::kLE) - motion.joint(0, kit::kLS)).norm() +
         (motion.joint(0, kit::kLW) - motion.joint(0, kit::kLE)).norm();
}

// Pointing and reaching: in the middle of the clause (held) the stated arm(s) along the stated
// direction, the other arm down.
TEST(ArmActions, PointAndReachWithTheStatedArmWhereStated) {
  const std::vector<std::pair<std::string, Vec3>> directions = {
      {"forward", Vec3(0, 0, 1)},
      {"left", Vec3(1, 0, 0)},
      {"right", Vec3(-1, 0, 0)},
      {"up", Vec3(0, 1, 0)},
      {"down", Vec3(0, -1, 1).normalized()}};
  for (const char* action : {"point", "reach"})
    for (const char* side : {"left", "right", "both"})
      for (const auto& [name, direction] : directions) {
        if (std::string(action) == "reach" && (name == "left" || name == "right")) continue;
        if (std::string(action) == "reach" && name == "down") continue;  // bent over: below
        const std::string clause = std::string(action) + " side=" + side + " dir=" + name;
        const ProceduralMotion result = animate_text(clause, 1750, 25, 2, Variation::kVaried);
        const Motion& motion = result.motion;
        const int middle = (result.clauses[0].first_frame + result.clauses[0].end_frame) / 2;
        for (int arm = 0; arm < 2; ++arm) {
          const bool stated = std::string(side) == "both" || (arm == 0) == (side[0] == 'l');
          const Vec3 place = wrist_from_shoulder(motion, middle, arm) / arm_length(motion);
          if (stated)
            EXPECT_GT(place.dot(direction), 0.85) << clause << " arm " << arm;
          else
            EXPECT_LT(place.y(), -0.6) << clause << " the other arm rose";
        }
      }
}

// Reaching down bends the trunk over and the stated wrist goes below the knees' standing height.
TEST(ArmActions, ReachDownBendsOverTheHandLowAhead) {
  const ProceduralMotion result =
      animate_text("reach side=right dir=down", 1750, 25, 3, Variation::kVaried);
  const Motion& motion = result.motion;
  const int middle = (result.clauses[0].first_frame + result.clauses[0].end_frame) / 2;
  const Vec3 spine = motion.joint(middle, kit::kBLN) - motion.joint(middle, kit::kBP);
  EXPECT_GT(std::acos(spine.normalized().y()) * 180 / std::numbers::pi, 45.0);
  EXPECT_LT(motion.joint(middle, kit::kRW).y(), 0.7 * motion.joint(0, kit::kRoot).y());
  EXPECT_GT(motion.joint(middle, kit::kRW).z() - motion.joint(middle, kit::kRoot).z(), 400.0);
  EXPECT_GT(motion.joint(middle, kit::kLW).y(), 0.8 * motion.joint(0, kit::kRoot).y())
      << "the other hand rests on the hip";
}

// The counts made are the stated ones; unstated ones are drawn in their ranges.
TEST(ArmActions, MakeTheStatedCounts) {
  for (const char* action : {"wipe", "punch", "clap", "nod"}) {
    for (int count = 1; count <= 6; ++count) {
      const std::string clause = std::string(action) + " count=" + std::to_string(count);
      for (const Variation variation : {Variation::kCanonical, Variation::kVaried})
        EXPECT_EQ(animate_text(clause, 1750, 12.5, 5, variation).clauses[0].repetitions, count)
            << clause;
    }
    int low = 100, high = 0;
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      const int made =
          animate_text(action, 1750, 12.5, seed, Variation::kVaried).clauses[0].repetitions;
      low = std::min(low, made);
      high = std::max(high, made);
    }
    const std::string name(action);
    EXPECT_EQ(low, name == "wipe" ? 3 : 2) << name;
    EXPECT_EQ(high, name == "wipe" ? 6 : name == "nod" ? 4 : 5) << name;
  }
}

// The side range of a wrist's path over the middle half of a clause, and the larger of its
// ranges forward and up, mm.
std::pair<double, double> middle_ranges(const ProceduralMotion& result, int joint) {
  const ClauseRealisation& c = result.clauses[0];
  const int quarter = (c.end_frame - c.first_frame) / 4;
  Vec3 low = Vec3::Constant(1e9), high = Vec3::Constant(-1e9);
  for (int f = c.first_frame + quarter; f < c.end_frame - quarter; ++f) {
    low = low.cwiseMin(result.motion.joint(f, joint));
    high = high.cwiseMax(result.motion.joint(f, joint));
  }
  const Vec3 range = high - low;
  return {range.x(), std::max(range.y(), range.z())};
}

// Wiping back and forth sweeps side to side on a line, in circles round in the surface's plane
// (either surface: several seeds); the other hand stays still.
TEST(ArmActions, WipeSweepsOrCirclesWithTheStatedHand) {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const ProceduralMotion line = animate_text("wipe side=left pattern=back_and_forth count=4",
                                               1750, 25, seed, Variation::kVaried);
    const auto [line_across, line_other] = middle_ranges(line, kit::kLW);
    EXPECT_GE(line_across, 140.0) << seed;
    EXPECT_LT(line_other, 30.0) << seed;
    EXPECT_LT(middle_ranges(line, kit::kRW).first, 20.0) << seed;
    const ProceduralMotion round =
        animate_text("wipe side=right pattern=circles count=4", 1750, 25, seed, Variation::kVaried);
    const auto [round_across, round_other] = middle_ranges(round, kit::kRW);
    EXPECT_GE(round_across, 150.0) << seed;
    EXPECT_GE(round_other, 150.0) << seed;
  }
}

// Overarm the hand comes over the shoulder; underarm it stays below it. Either way the wrist
// first goes behind the shoulder, then whips forward faster than 3 m/s.
TEST(ArmActions, ThrowOverOrUnderTheShoulder) {
  for (const char* style : {"overarm", "underarm"})
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      const ProceduralMotion result = animate_text(std::string("throw side=right style=") + style,
                                                   1750, 100, seed, Variation::kVaried);
      const Motion& motion = result.motion;
      const double arm = arm_length(motion);
      double highest = -1e9, hindmost = 1e9, fastest = 0;
      for (int f = 1; f < motion.frame_count(); ++f) {
        const Vec3 place = wrist_from_shoulder(motion, f, 1);
        highest = std::max(highest, place.y() / arm);
        hindmost = std::min(hindmost, place.z() / arm);
        fastest =
            std::max(fastest, (motion.joint(f, kit::kRW) - motion.joint(f - 1, kit::kRW)).z() *
                                  motion.fps());
      }
      if (std::string(style) == "overarm")
        EXPECT_GT(highest, 0.4) << seed;
      else
        EXPECT_LT(highest, 0.15) << seed;
      EXPECT_LT(hindmost, -0.5) << style << " " << seed;
      EXPECT_GT(fastest, 3000.0) << style << " " << seed;
    }
}

// Stretching up: both wrists above the head, together; out: both arms out to the sides. Looking:
// the head pitched or the shoulders turned the stated way.
TEST(ArmActions, StretchAndLookTheStatedWay) {
  const auto middle_of = [](const ProceduralMotion& result) {
    return (result.clauses[0].first_frame + result.clauses[0].end_frame) / 2;
  };
  const ProceduralMotion up = animate_text("stretch dir=up", 1750, 25, 1, Variation::kVaried);
  const int m = middle_of(up);
  EXPECT_GT(up.motion.joint(m, kit::kLW).y(), up.motion.joint(m, kit::kBUN).y());
  EXPECT_GT(up.motion.joint(m, kit::kRW).y(), up.motion.joint(m, kit::kBUN).y());
  EXPECT_LT((up.motion.joint(m, kit::kLW) - up.motion.joint(m, kit::kRW)).norm(), 150.0);
  const ProceduralMotion out = animate_text("stretch dir=out", 1750, 25, 1, Variation::kVaried);
  const double arm = arm_length(out.motion);
  for (int s = 0; s < 2; ++s)
    EXPECT_GT(wrist_from_shoulder(out.motion, middle_of(out), s).x() * (s == 0 ? 1 : -1),
              0.9 * arm);
  for (const char* dir : {"left", "right", "up", "down"}) {
    const ProceduralMotion look =
        animate_text(std::string("look dir=") + dir, 1750, 25, 1, Variation::kVaried);
    const int f = middle_of(look);
    const Vec3 shoulders = look.motion.joint(f, kit::kLS) - look.motion.joint(f, kit::kRS);
    const double yaw = std::atan2(-shoulders.z(), shoulders.x()) * 180 / std::numbers::pi;
    const Vec3 neck = look.motion.joint(f, kit::kBUN) - look.motion.joint(f, kit::kBLN);
    const Vec3 spine = look.motion.joint(f, kit::kBLN) - look.motion.joint(f, kit::kBP);
    const double pitch = (std::atan2(neck.z(), neck.y()) - std::atan2(spine.z(), spine.y())) * 180 /
                         std::numbers::pi;
    // The stated way by more than 20 deg, the other way still.
    const std::string d(dir);
    const double stated = d == "left" ? yaw : d == "right" ? -yaw : d == "down" ? pitch : -pitch;
    EXPECT_GT(stated, 20.0) << d;
    EXPECT_LT(std::abs(d == "left" || d == "right" ? pitch : yaw), 1.0) << d;
  }
}

// Canonical variation: one motion per fully stated clause and subject, whatever the seed;
// varied, the seed changes it.
TEST(ArmActions, VaryBySeedUnlessCanonical) {
  for (const std::string& clause : arm_clauses()) {
    const bool drawn_count = (clause.starts_with("wipe") || clause.starts_with("punch") ||
                              clause.starts_with("clap") || clause.starts_with("nod")) &&
                             clause.find("count=") == std::string::npos &&
                             clause.find("seconds=") == std::string::npos;
    if (drawn_count) continue;  // an unstated count is drawn in either variation
    std::mt19937_64 body_rng(9);
    const BodyShape body = make_body(1750, body_rng);
    const Meaning meaning = parse_description(clause, "test");
    std::mt19937_64 first(1), second(2), third(1), fourth(2);
    EXPECT_EQ(animate(meaning, body, 12.5, first, Variation::kCanonical).motion.positions(),
              animate(meaning, body, 12.5, second, Variation::kCanonical).motion.positions())
        << clause;
    const Motion a = animate(meaning, body, 12.5, third, Variation::kVaried).motion;
    const Motion b = animate(meaning, body, 12.5, fourth, Variation::kVaried).motion;
    EXPECT_FALSE(a.frame_count() == b.frame_count() && a.positions() == b.positions()) << clause;
  }
}

TEST(ArmActions, RefuseWhatTheyCannotDo) {
  std::mt19937_64 rng(1);
  const BodyShape body = make_body(1750, rng);
  for (const char* text :
       {"point dir=backward", "reach dir=left", "reach dir=out", "stretch dir=forward",
        "look dir=out", "wipe side=both", "throw side=both"}) {
    EXPECT_THROW(animate(parse_description(text, "test"), body, 12.5, rng), std::invalid_argument)
        << text;
  }
  Meaning mannered = parse_description("wipe", "test");
  mannered.clauses[0].manner = Manner::kOverarm;
  EXPECT_THROW(animate(mannered, body, 12.5, rng), std::invalid_argument);
  mannered = parse_description("throw", "test");
  mannered.clauses[0].manner = Manner::kCircles;
  EXPECT_THROW(animate(mannered, body, 12.5, rng), std::invalid_argument);
}

}  // namespace
}  // namespace jl2p
