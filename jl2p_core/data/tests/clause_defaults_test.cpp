#include "jl2p/data/clause_defaults.hpp"

#include <gtest/gtest.h>

namespace jl2p {
namespace {

std::string problem(const char* description) {
  return posture_problem(parse_description(description, "test"));
}

TEST(Postures, ASitLeavesTheBodySeatedUntilAStandUp) {
  EXPECT_EQ(problem("sit; stand_up; walk"), "");
  EXPECT_EQ(problem("sit; wave; stand_up"), "");
  EXPECT_EQ(problem("stand_up; walk dir=forward"), "");  // a first stand up rises from a seat
  EXPECT_EQ(problem("sit seconds=3; nod count=2; look dir=left"), "");
  EXPECT_EQ(problem("sit; walk"), "clause 2 (walk): not while seated: stand up first");
  EXPECT_EQ(problem("sit; wave; jump"), "clause 3 (jump): not while seated: stand up first");
  EXPECT_EQ(problem("sit; sit"), "clause 2 (sit): not while seated: stand up first");
  EXPECT_EQ(problem("walk; stand_up"), "clause 2 (stand_up): already standing");
  EXPECT_EQ(problem("stand_up; stand_up"), "clause 2 (stand_up): already standing");
  EXPECT_TRUE(starts_seated(parse_description("stand_up; wave", "test")));
  EXPECT_FALSE(starts_seated(parse_description("sit; stand_up", "test")));
}

TEST(Postures, OnlyArmAndHeadActionsAreDoneSeated) {
  int seated = 0;
  for (int a = 0; a < kActionCount; ++a) seated += can_be_done_seated(static_cast<Action>(a));
  EXPECT_EQ(seated, 9);
  EXPECT_TRUE(can_be_done_seated(Action::kPoint));
  EXPECT_TRUE(can_be_done_seated(Action::kWave));
  EXPECT_FALSE(can_be_done_seated(Action::kStand));
  EXPECT_FALSE(can_be_done_seated(Action::kWipe));  // a table is in front of a standing body
  EXPECT_FALSE(can_be_done_seated(Action::kThrow));
}

TEST(ClauseDefaults, TheNewActionsAreCompletedAsTheCorpusAnimatesThem) {
  const Clause point = completed_clause(Clause{.action = Action::kPoint});
  EXPECT_EQ(point.side, Side::kRight);
  EXPECT_EQ(point.direction, Direction::kForward);
  EXPECT_EQ(completed_clause(Clause{.action = Action::kPickUp}).manner, Manner::kFloor);
  EXPECT_EQ(completed_clause(Clause{.action = Action::kLift}).manner, Manner::kTable);
  EXPECT_EQ(completed_clause(Clause{.action = Action::kWipe}).manner, Manner::kBackAndForth);
  EXPECT_EQ(completed_clause(Clause{.action = Action::kThrow}).manner, Manner::kOverarm);
  EXPECT_EQ(completed_clause(Clause{.action = Action::kStretch}).direction, Direction::kUp);
  // What is stated stays.
  const Clause stated{.action = Action::kThrow, .side = Side::kLeft, .manner = Manner::kUnderarm};
  EXPECT_EQ(completed_clause(stated), stated);
}

}  // namespace
}  // namespace jl2p
