#include "jl2p/eval/robot_view.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "human_motion.hpp"
#include "jl2p/checker/checker.hpp"
#include "jl2p/corpus/procedural.hpp"
#include "shipped_mapping.hpp"

namespace jl2p {
namespace {

Motion seen_on(const Mapping& mapping, const Motion& person) {
  return robot_motion_as_person(mapping, retarget_motion(mapping, person, "person"));
}

Meaning meaning_of(Action action, Direction direction = Direction::kNone, Side side = Side::kNone) {
  Clause c;
  c.action = action;
  c.direction = direction;
  c.side = side;
  return Meaning{{c}};
}

TEST(RobotView, AHumanoidTakesThePersonsStepsAsFarAsThePersonScaledToTheirSize) {
  const Mapping m = testing::shipped_mapping("humanoid_20dof");
  for (const double turn_rad_s : {0.0, 0.4}) {  // straight, and turning left 92 deg
    const Motion person = testing::walk(4.0, 30.0, 800.0, turn_rad_s);
    const Motion robot = seen_on(m, person);
    ASSERT_GT(robot.frame_count(), 100);
    // The checker measures the same steps and travel (this test walk has flight phases the
    // checker does not call walking, so its verdict is the same on both: compare measures).
    const MotionMeasurements p = measure(person, 0, person.frame_count(), estimate_body(person));
    const MotionMeasurements r = measure(robot, 0, robot.frame_count(), estimate_body(robot));
    EXPECT_NEAR(r.forward_mm, p.forward_mm, 0.1 * std::abs(p.forward_mm));
    EXPECT_NEAR(r.lifts[0], p.lifts[0], 1);
    EXPECT_NEAR(r.lifts[1], p.lifts[1], 1);
    EXPECT_NEAR(r.turn_deg, p.turn_deg, 5.0);
    const Meaning walk = meaning_of(Action::kWalk, Direction::kForward);
    EXPECT_EQ(check_meaning(robot, walk).satisfied, check_meaning(person, walk).satisfied);
    // Feet on the floor where the person's are: the lowest ankle within 3 cm of the person's.
    double person_low = 1e9, robot_low = 1e9;
    for (int f = 0; f < person.frame_count(); ++f)
      person_low = std::min(person_low, person.joint(f, kit::kLA).y());
    for (int f = 0; f < robot.frame_count(); ++f)
      robot_low = std::min(robot_low, robot.joint(f, kit::kLA).y());
    EXPECT_NEAR(robot_low, person_low, 30.0);
  }
}

TEST(RobotView, AFixedBaseRobotDoesNotWalkWhateverThePersonDoes) {
  const Mapping m = testing::shipped_mapping("upper_body_11dof");
  const Motion robot = seen_on(m, testing::walk(4.0, 30.0, 800.0));
  const double travel =
      (robot.joint(robot.frame_count() - 1, kit::kRoot) - robot.joint(0, kit::kRoot)).norm();
  EXPECT_LT(travel, 1.0);
  EXPECT_FALSE(check_meaning(robot, meaning_of(Action::kWalk, Direction::kForward)).satisfied);
}

TEST(RobotView, TheRaisedWavingArmIsRaisedOnTheRobotToo) {
  const Motion person = testing::arm_wave(6.0, 30.0);
  for (const char* name : {"upper_body_11dof", "humanoid_20dof"}) {
    const Motion robot = seen_on(testing::shipped_mapping(name), person);
    const BodyEstimate body = estimate_body(person);
    const MotionMeasurements p = measure(person, 0, person.frame_count(), body);
    const MotionMeasurements r = measure(robot, 0, robot.frame_count(), estimate_body(robot));
    ASSERT_TRUE(p.hand_raised[1]) << "the test motion raises the right hand";
    EXPECT_TRUE(r.hand_raised[1]) << name;
    EXPECT_FALSE(r.hand_raised[0]) << name;
    EXPECT_EQ(r.waves[1], p.waves[1]) << name;
  }
}

TEST(RobotView, WhatEachShippedRobotCanShow) {
  const Mapping upper = testing::shipped_mapping("upper_body_11dof");
  const Mapping humanoid = testing::shipped_mapping("humanoid_20dof");
  const Mapping arm = testing::shipped_mapping("so100_arm");
  const Mapping wheeled = testing::shipped_mapping("wheeled_arm");
  const Meaning wave_left = meaning_of(Action::kWave, Direction::kNone, Side::kLeft);
  const Meaning wave_right = meaning_of(Action::kWave, Direction::kNone, Side::kRight);
  const Meaning walk = meaning_of(Action::kWalk, Direction::kForward);
  const Meaning jump = meaning_of(Action::kJump);
  const Meaning bow = meaning_of(Action::kBow);
  for (const Meaning& m : {wave_left, wave_right, walk, jump, bow})
    EXPECT_TRUE(robot_can_show(humanoid, m)) << describe(m);
  EXPECT_TRUE(robot_can_show(upper, wave_left));
  EXPECT_FALSE(robot_can_show(upper, walk));
  EXPECT_FALSE(robot_can_show(upper, jump));
  EXPECT_TRUE(robot_can_show(arm, wave_right));
  EXPECT_FALSE(robot_can_show(arm, wave_left));
  EXPECT_TRUE(robot_can_show(wheeled, walk));
  EXPECT_FALSE(robot_can_show(wheeled, jump));
  Meaning walk_then_wave = walk;
  walk_then_wave.clauses.push_back(wave_right.clauses[0]);
  EXPECT_TRUE(robot_can_show(wheeled, walk_then_wave));
  EXPECT_FALSE(robot_can_show(upper, walk_then_wave));
  // What of a person each shows to the checks: the humanoid leans and rises on its toes; the
  // upper body (whose neck target follows the head, not the spine) and the SO-100 do neither.
  EXPECT_TRUE(robot_shown_parts(humanoid).trunk);
  EXPECT_TRUE(robot_shown_parts(humanoid).heels);
  for (const Mapping* fixed : {&upper, &arm}) {
    EXPECT_FALSE(robot_shown_parts(*fixed).trunk) << fixed->ik_model->name();
    EXPECT_FALSE(robot_shown_parts(*fixed).heels) << fixed->ik_model->name();
  }
}

// The arm, trunk and head actions (issue 30): the stated wrists, the head, the shoulders or the
// chest, the spine, the legs. The humanoid has no head target, the upper body no spine nor
// legs, the arm and the wheeled arm one right wrist.
TEST(RobotView, WhatEachShippedRobotCanShowOfTheArmTrunkAndHeadActions) {
  const Mapping upper = testing::shipped_mapping("upper_body_11dof");
  const Mapping humanoid = testing::shipped_mapping("humanoid_20dof");
  const Mapping arm = testing::shipped_mapping("so100_arm");
  const Mapping wheeled = testing::shipped_mapping("wheeled_arm");
  const auto can = [](const Mapping& m, const std::string& notation) {
    return robot_can_show(m, parse_description(notation, "test"));
  };
  for (const char* shown :
       {"point side=left dir=up", "clap count=2", "stretch dir=out", "lift from=table", "lift",
        "nod count=2", "look dir=up", "look", "throw side=right", "wipe side=both",
        "reach dir=forward", "reach side=left dir=up", "reach"})
    EXPECT_TRUE(can(upper, shown)) << shown;
  // Reaching down to the floor bends over: a body without a spine target cannot.
  for (const char* not_shown : {"bend", "sit", "stand_up", "pick_up from=table", "lift from=floor",
                                "reach dir=down", "reach side=right dir=down"})
    EXPECT_FALSE(can(upper, not_shown)) << not_shown;
  for (const char* shown :
       {"point", "reach side=both dir=up", "reach dir=down", "pick_up", "lift from=floor",
        "bend seconds=2", "sit", "stand_up", "look dir=right", "punch"})
    EXPECT_TRUE(can(humanoid, shown)) << shown;
  for (const char* not_shown : {"nod", "look dir=down"})
    EXPECT_FALSE(can(humanoid, not_shown)) << not_shown;
  for (const char* shown : {"point side=right", "punch side=right count=3", "throw side=right"})
    EXPECT_TRUE(can(arm, shown)) << shown;
  // An unstated hand may be either: a robot of one hand cannot be sure to show it.
  for (const char* not_shown : {"point", "point side=left", "clap", "stretch", "lift", "nod"})
    EXPECT_FALSE(can(arm, not_shown)) << not_shown;
  EXPECT_TRUE(can(wheeled, "walk; wipe side=right count=3"));
  EXPECT_FALSE(can(wheeled, "sit; point side=right"));
}

// The corpus's canonical motion of `meaning` for one subject of 1.75 m, at 30 fps.
Motion canonical_motion(const Meaning& meaning) {
  std::mt19937_64 body_rng(11);
  const BodyShape body = make_body(1750.0, body_rng);
  std::mt19937_64 rng(12);
  return animate(meaning, body, 30.0, rng, Variation::kCanonical).motion;
}

// The SO-100 follows the right wrist alone: its elbow, seen as a person's, lies between the
// shoulder and the wrist the robot shows, with the person's upper arm, so a pointing arm is as
// straight on the robot as it is on the person (before, the elbow hung where the first frame had
// it and no point passed).
TEST(RobotView, AnArmFollowedOnlyAtTheWristPointsStraightWhereThePersonPoints) {
  const Mapping arm = testing::shipped_mapping("so100_arm");
  for (const char* text :
       {"point side=right dir=forward", "point side=right dir=up", "point side=right dir=right"}) {
    const Meaning meaning = parse_description(text, "test");
    const Motion person = canonical_motion(meaning);
    ASSERT_TRUE(check_meaning(person, meaning).satisfied) << text;
    const Motion robot = seen_on(arm, person);
    const CheckResult seen = check_meaning(robot, meaning);
    EXPECT_TRUE(seen.satisfied) << text << ": " << seen.reason;
    // The upper arm keeps the person's length in every frame (mm).
    for (int f = 0; f < robot.frame_count(); f += 10) {
      const double upper = (robot.joint(f, kit::kRE) - robot.joint(f, kit::kRS)).norm();
      EXPECT_NEAR(upper, (person.joint(0, kit::kRE) - person.joint(0, kit::kRS)).norm(), 5.0)
          << text << " frame " << f;
    }
  }
}

// A nearly straight arm's bend plane is noise (a model's raised arm shakes its elbow by a
// centimetre): where the robot's reach is shorter than the person's, the elbow it is seen with
// bends in a steady plane, so a raised arm is not seen as waving.
TEST(RobotView, AShakingElbowOfAStraightArmIsNotSeenAsAWave) {
  const Mapping arm = testing::shipped_mapping("so100_arm");
  const Meaning raise = parse_description("raise_arms side=right", "test");
  Motion person = canonical_motion(raise);
  for (int f = 0; f < person.frame_count(); ++f) {  // 10 mm sideways, one way then the other
    const double shake_mm = (f / 3) % 2 == 0 ? 10.0 : -10.0;
    person.set_joint(f, kit::kRE, person.joint(f, kit::kRE) + Eigen::Vector3d(shake_mm, 0, 0));
  }
  ASSERT_TRUE(check_meaning(person, raise).satisfied);
  const CheckResult seen = check_meaning(seen_on(arm, person), raise);
  EXPECT_TRUE(seen.satisfied) << seen.reason;
}

}  // namespace
}  // namespace jl2p
