// What a plan says back to the user: every action in words, the new ones with their side,
// direction, manner and count, and the plan's JSON with the manner.
#include "jl2p/model/text_to_motion.hpp"

#include <gtest/gtest.h>

#include "jl2p/data/clause_defaults.hpp"

namespace jl2p::model {
namespace {

// The plan of one clause, as completed, from 0.5 s to 2.5 s of a 3 s motion.
MotionPlan one_clause(const std::string& notation) {
  const Clause stated = parse_description(notation, "test").clauses.at(0);
  return {{{completed_clause(stated), stated, 0.5, 2.5}}, 3.0};
}

std::string text_of(const std::string& notation) {
  return describe_plan(one_clause(notation));
}

TEST(DescribePlan, SaysEveryNewActionWithItsAttributes) {
  EXPECT_EQ(text_of("point"), "point forward with the right hand; about 3 s");
  EXPECT_EQ(text_of("point side=left dir=up"), "point up with the left hand; about 3 s");
  EXPECT_EQ(text_of("reach side=both dir=down"), "reach down with both hands; about 3 s");
  EXPECT_EQ(text_of("pick_up"), "pick up from the floor; about 3 s");
  EXPECT_EQ(text_of("lift from=floor"), "lift with both hands from the floor; about 3 s");
  EXPECT_EQ(text_of("wipe count=3 seconds=4"),
            "wipe back and forth with the right hand, 3 strokes, for 4 s; about 3 s");
  EXPECT_EQ(text_of("wipe side=left pattern=circles count=1"),
            "wipe in circles with the left hand, 1 stroke; about 3 s");
  EXPECT_EQ(text_of("throw style=underarm side=left"),
            "throw underarm with the left hand; about 3 s");
  EXPECT_EQ(text_of("punch side=both count=4"),
            "punch with both hands in turn, 4 times; about 3 s");
  EXPECT_EQ(text_of("clap count=2"), "clap, 2 times; about 3 s");
  EXPECT_EQ(text_of("stretch"), "stretch the arms up; about 3 s");
  EXPECT_EQ(text_of("stretch dir=out seconds=2"),
            "stretch the arms out to the sides, for 2 s; about 3 s");
  EXPECT_EQ(text_of("bend"), "bend forward; about 3 s");
  EXPECT_EQ(text_of("sit seconds=3"), "sit down, for 3 s; about 3 s");
  EXPECT_EQ(text_of("stand_up"), "stand up; about 3 s");
  EXPECT_EQ(text_of("stand_up from=knees"), "stand up from the knees; about 3 s");
  EXPECT_EQ(text_of("stand_up from=floor"), "stand up from the floor; about 3 s");
  EXPECT_EQ(text_of("nod count=3"), "nod, 3 times; about 3 s");
  EXPECT_EQ(text_of("look"), "look left; about 3 s");
  EXPECT_EQ(text_of("look dir=down"), "look down; about 3 s");
}

TEST(DescribePlan, TheOldActionsSayWhatTheySaid) {
  EXPECT_EQ(text_of("wave count=3"), "wave right hand, 3 times; about 3 s");
  EXPECT_EQ(text_of("walk count=4 speed=slow"), "walk forward, 4 steps, slow; about 3 s");
  EXPECT_EQ(text_of("kick side=left"), "kick with the left foot; about 3 s");
  EXPECT_EQ(text_of("raise_arms"), "raise both arms; about 3 s");
  EXPECT_EQ(text_of("bow seconds=2"), "bow, for 2 s; about 3 s");
}

TEST(DescribePlan, EveryActionHasWordsThatNameNoUnsetAttribute) {
  for (int a = 0; a < kActionCount; ++a) {
    const std::string text = text_of(std::string(action_name(static_cast<Action>(a))));
    EXPECT_EQ(text.find("none"), std::string::npos) << text;
    EXPECT_EQ(text.find('_'), std::string::npos) << text;
    EXPECT_EQ(text.find("  "), std::string::npos) << text;
  }
}

TEST(PlansJson, EachClauseStatesItsManner) {
  CommandUnderstanding understood;
  understood.plan = one_clause("throw style=underarm");
  const std::string json = plans_json(std::span(&understood, 1), std::vector<std::string>{"t"});
  EXPECT_NE(json.find("\"manner\": \"underarm\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"stated\": \"throw style=underarm\""), std::string::npos) << json;
}

}  // namespace
}  // namespace jl2p::model
