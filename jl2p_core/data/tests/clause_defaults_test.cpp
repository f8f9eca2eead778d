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
  EXPECT_EQ(start_posture(parse_description("stand_up; wave", "test")), Posture::kSeated);
  EXPECT_EQ(start_posture(parse_description("sit; stand_up", "test")), Posture::kStanding);
}

TEST(Postures, AKneelBeforeAStandUpStaysOnItsKnees) {
  EXPECT_EQ(problem("kneel; stand_up"), "");  // the stand up rises from the knees
  EXPECT_EQ(problem("kneel; stand_up from=knees; walk"), "");
  EXPECT_EQ(problem("stand_up from=knees; wave"), "");  // a motion that starts kneeling
  EXPECT_EQ(start_posture(parse_description("stand_up from=knees", "test")), Posture::kKneeling);
  EXPECT_TRUE(kneels_until_stand_up(parse_description("kneel; stand_up", "test"), 0));
  EXPECT_FALSE(kneels_until_stand_up(parse_description("kneel; wave", "test"), 0));
  EXPECT_FALSE(kneels_until_stand_up(parse_description("walk; kneel", "test"), 1));
  // A kneel alone rises again by itself.
  EXPECT_EQ(problem("kneel; walk; stand_up"), "clause 3 (stand_up): already standing");
  EXPECT_EQ(problem("sit; stand_up from=knees"), "clause 2 (stand_up): not kneeling: seated");
  EXPECT_EQ(problem("kneel; stand_up; stand_up"), "clause 3 (stand_up): already standing");
  // Kneeling, the knees are on the floor: getting up off the floor after a kneel is from them.
  EXPECT_EQ(problem("kneel; stand_up from=floor"), "");
  EXPECT_EQ(problem("sit; stand_up from=floor"), "clause 2 (stand_up): not lying: seated");
  for (const char* after_kneel : {"kneel; stand_up", "kneel; stand_up from=floor"}) {
    const Meaning sourced = with_stand_up_sources(parse_description(after_kneel, "test"));
    EXPECT_EQ(sourced.clauses[1].manner, Manner::kKnees) << after_kneel;
    EXPECT_EQ(sourced.clauses[0].manner, Manner::kNone) << after_kneel;
  }
  const Meaning after_sit = with_stand_up_sources(parse_description("sit; stand_up", "test"));
  EXPECT_EQ(after_sit.clauses[1].manner, Manner::kNone);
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
