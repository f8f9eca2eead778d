// Tests of the arm and head actions' checks (issue 30): the checker passes every motion the
// corpus makes of them (every attribute value, both variations, several seeds and subjects, at
// 12.5 and 100 fps), seated too and in meanings of two clauses; it refuses the motion of one
// attribute value under another and of one action under another, but for the listed pairs that
// look alike (or that the older checks of stand, wave and raise_arms cannot tell apart).
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "jl2p/checker/checker.hpp"
#include "jl2p/corpus/procedural.hpp"

namespace jl2p {
namespace {

Motion animate_text(const std::string& description, double height, double fps, std::uint64_t seed,
                    Variation variation) {
  std::mt19937_64 body_rng(seed * 7 + 1);
  const BodyShape body = make_body(height, body_rng);
  std::mt19937_64 rng(seed + 100);
  return animate(parse_description(description, "test"), body, fps, rng, variation).motion;
}

// A motion of each clause over a spread of cases: both variations, three subjects, three seeds
// at 12.5 fps and one at 100 fps.
struct Case {
  Variation variation;
  double height, fps;
  std::uint64_t seed;
};
const std::vector<Case>& cases() {
  static const std::vector<Case> all = [] {
    std::vector<Case> c;
    for (const Variation variation : {Variation::kCanonical, Variation::kVaried})
      for (const double height : {1550.0, 1750.0, 1950.0}) {
        for (std::uint64_t seed = 0; seed < 3; ++seed) c.push_back({variation, height, 12.5, seed});
        c.push_back({variation, height, 100, 3});
      }
    return c;
  }();
  return all;
}

// Fewer of them for the slower checks of several clauses: two seeds at 12.5 fps of the
// extreme subjects, one 100 fps case of each variation.
bool in_few_cases(const Case& c) {
  return c.fps > 50 ? c.height == 1750 : c.seed < 2 && c.height != 1750;
}

// Every value of every attribute of the arm and head actions.
std::vector<std::string> every_attribute() {
  std::vector<std::string> c;
  for (const char* side : {"left", "right"})
    for (const char* dir : {"forward", "left", "right", "up", "down"})
      c.push_back(std::string("point side=") + side + " dir=" + dir);
  for (const char* dir : {"left", "up"}) c.push_back(std::string("point dir=") + dir);
  for (const char* side : {"left", "right", "both"})
    for (const char* dir : {"forward", "up", "down"})
      c.push_back(std::string("reach side=") + side + " dir=" + dir);
  for (const char* side : {"left", "right"})
    for (const char* pattern : {"back_and_forth", "circles"})
      for (const char* extra : {"", " count=1", " count=2", " count=4", " count=6", " seconds=1.5",
                                " seconds=2", " seconds=3", " seconds=4"})
        c.push_back(std::string("wipe side=") + side + " pattern=" + pattern + extra);
  c.push_back("wipe");
  for (const char* side : {"left", "right"})
    for (const char* style : {"overarm", "underarm"})
      c.push_back(std::string("throw side=") + side + " style=" + style);
  c.push_back("throw");
  for (const char* side : {"left", "right", "both"})
    for (const char* extra :
         {"", " count=1", " count=2", " count=3", " count=4", " count=5", " count=6"})
      c.push_back(std::string("punch side=") + side + extra);
  for (const char* extra : {"", " count=1", " count=2", " count=3", " count=4", " count=6"})
    c.push_back(std::string("clap") + extra);
  for (const char* dir : {"up", "out"})
    for (const char* extra : {"", " seconds=1.5", " seconds=2", " seconds=3", " seconds=4"})
      c.push_back(std::string("stretch dir=") + dir + extra);
  for (const char* extra : {"", " count=1", " count=2", " count=3", " count=4", " count=6"})
    c.push_back(std::string("nod") + extra);
  for (const char* dir : {"up", "down", "left", "right"})
    c.push_back(std::string("look dir=") + dir);
  return c;
}

std::string case_name(const std::string& text, const Case& c) {
  std::ostringstream out;
  out << "'" << text << "' " << (c.variation == Variation::kVaried ? "varied" : "canonical") << " "
      << c.height << " mm " << c.fps << " fps seed " << c.seed;
  return out.str();
}

// The motion of `text` passes its own check in the few cases.
void expect_passed_in_few_cases(const std::string& text) {
  const Meaning meaning = parse_description(text, "test");
  for (const Case& c : cases()) {
    if (!in_few_cases(c)) continue;
    const CheckResult result =
        check_meaning(animate_text(text, c.height, c.fps, c.seed, c.variation), meaning);
    EXPECT_TRUE(result.satisfied) << case_name(text, c) << ": " << result.reason;
  }
}

TEST(ArmChecks, PassEveryMotionTheCorpusMakesOfThem) {
  std::map<std::string, std::pair<int, int>> passed;  // per action: passed, tried
  std::string failures;
  for (const std::string& text : every_attribute()) {
    const Meaning meaning = parse_description(text, "test");
    for (const Case& c : cases()) {
      const CheckResult result =
          check_meaning(animate_text(text, c.height, c.fps, c.seed, c.variation), meaning);
      auto& [ok, tried] = passed[text.substr(0, text.find(' '))];
      ok += result.satisfied;
      ++tried;
      if (!result.satisfied && failures.size() < 3000)
        failures += case_name(text, c) + ": " + result.reason + "\n";
    }
  }
  std::string rates;
  for (const auto& [action, counts] : passed)
    rates +=
        action + " " + std::to_string(counts.first) + "/" + std::to_string(counts.second) + " ";
  std::cout << "ground truth passed: " << rates << "\n";
  for (const auto& [action, counts] : passed) EXPECT_EQ(counts.first, counts.second) << action;
  EXPECT_TRUE(failures.empty()) << failures;
}

// How many of `text`'s motions (over `cases()`) each of `others` accepts, and the first case
// each accepts.
struct Accepted {
  std::vector<int> counts;
  std::vector<std::string> examples;
};
Accepted accepted(const std::string& text, const std::vector<std::string>& others) {
  std::vector<Meaning> meanings;
  for (const std::string& other : others) meanings.push_back(parse_description(other, "test"));
  Accepted result{std::vector<int>(others.size(), 0), std::vector<std::string>(others.size())};
  for (const Case& c : cases()) {
    const Motion motion = animate_text(text, c.height, c.fps, c.seed, c.variation);
    for (std::size_t k = 0; k < others.size(); ++k) {
      if (!check_meaning(motion, meanings[k]).satisfied) continue;
      if (result.counts[k]++ == 0) result.examples[k] = case_name(text, c);
    }
  }
  return result;
}

TEST(ArmChecks, RefuseTheMotionOfOneAttributeValueUnderAnother) {
  std::vector<std::pair<std::string, std::string>> pairs;  // motion, refused clause
  const std::vector<std::string> points = {"forward", "left", "right", "up", "down"};
  for (const std::string& a : points)
    for (const std::string& b : points)
      if (a != b) pairs.push_back({"point side=right dir=" + a, "point side=right dir=" + b});
  pairs.push_back({"point side=left dir=left", "point side=right dir=left"});
  pairs.push_back({"point side=right dir=up", "point side=left dir=up"});
  const std::vector<std::string> reaches = {"forward", "up", "down"};
  for (const std::string& a : reaches)
    for (const std::string& b : reaches)
      if (a != b) pairs.push_back({"reach side=both dir=" + a, "reach side=both dir=" + b});
  for (const std::string& dir : reaches) {
    pairs.push_back({"reach side=right dir=" + dir, "reach side=left dir=" + dir});
    pairs.push_back({"reach side=right dir=" + dir, "reach side=both dir=" + dir});
    pairs.push_back({"reach side=both dir=" + dir, "reach side=right dir=" + dir});
  }
  for (const auto& [a, b] : {std::pair{"back_and_forth", "circles"}, {"circles", "back_and_forth"}})
    pairs.push_back({std::string("wipe side=right count=4 pattern=") + a,
                     std::string("wipe side=right count=4 pattern=") + b});
  pairs.push_back({"wipe side=right count=4", "wipe side=left count=4"});
  for (const char* off : {"count=2", "count=6"})
    pairs.push_back({"wipe count=4", std::string("wipe ") + off});
  pairs.push_back({"wipe seconds=2", "wipe seconds=3"});
  pairs.push_back({"throw style=overarm", "throw style=underarm"});
  pairs.push_back({"throw style=underarm", "throw style=overarm"});
  pairs.push_back({"throw side=right", "throw side=left"});
  pairs.push_back({"punch side=right count=3", "punch side=left count=3"});
  pairs.push_back({"punch side=right count=3", "punch side=both count=3"});
  pairs.push_back({"punch side=both count=3", "punch side=right count=3"});
  for (const char* action : {"punch", "clap", "nod"})
    for (const char* off : {"count=1", "count=5"})
      pairs.push_back({std::string(action) + " count=3", std::string(action) + " " + off});
  pairs.push_back({"stretch dir=up", "stretch dir=out"});
  pairs.push_back({"stretch dir=out", "stretch dir=up"});
  pairs.push_back({"stretch dir=up seconds=2", "stretch dir=up seconds=3"});
  const std::vector<std::string> looks = {"up", "down", "left", "right"};
  for (const std::string& a : looks)
    for (const std::string& b : looks)
      if (a != b) pairs.push_back({"look dir=" + a, "look dir=" + b});
  for (const auto& [motion, clause] : pairs) {
    const Accepted result = accepted(motion, {clause});
    EXPECT_EQ(result.counts[0], 0) << clause << " accepted " << result.examples[0];
  }
}

// Pairs of a motion and another action's clause that the checks accept (some or all of the
// time), and why: what looks alike, or an older check (stand, wave, raise_arms) that does not
// look at what tells them apart.
const std::map<std::pair<std::string, std::string>, std::string>& alike() {
  static const std::map<std::pair<std::string, std::string>, std::string> pairs = {
      {{"stretch dir=up", "reach side=both dir=up"}, "both arms overhead on the toes"},
      {{"stretch dir=up", "raise_arms side=both"}, "both arms overhead"},
      {{"reach side=both dir=up", "raise_arms side=both"}, "both arms overhead"},
      {{"punch side=right count=3", "raise_arms side=both"},
       "raise_arms: both fists over the shoulders in the guard"},
      {{"punch side=both count=4", "raise_arms side=both"},
       "raise_arms: both fists over the shoulders in the guard"},
      {{"reach side=both dir=forward", "raise_arms side=both"},
       "raise_arms: both wrists at shoulder height, now and then just above it"},
      {{"stretch dir=out", "raise_arms side=both"},
       "raise_arms: both wrists at shoulder height, now and then just above it"},
      {{"point side=right dir=up", "wave side=right"}, "wave: one raise counts as one wave"},
      {{"point side=right dir=left", "wave side=right"},
       "wave: the hand just over the shoulder, swung across once, counts as one wave"},
      {{"reach side=right dir=up", "wave side=right"}, "wave: one raise counts as one wave"},
      {{"wipe side=right pattern=circles", "wave side=right"},
       "wave: circles on a window, over the shoulder, swing the forearm across"},
  };
  return pairs;
}
// Motions the stand check accepts: it sees no arm or head, only travel, turns, steps, a hand over
// the shoulder and bending.
const std::set<std::string>& still_enough_for_stand() {
  static const std::set<std::string> motions = {"point side=right dir=forward",
                                                "point side=right dir=right",
                                                "point side=right dir=down",
                                                "point side=left dir=left",
                                                "wipe side=right pattern=back_and_forth",
                                                "wipe side=right pattern=circles",
                                                "throw side=right style=underarm",
                                                "clap",
                                                "stretch dir=out",
                                                "nod",
                                                "look dir=left",
                                                "look dir=right",
                                                "look dir=up",
                                                "look dir=down"};
  return motions;
}

TEST(ArmChecks, RefuseTheMotionOfOneActionUnderAnother) {
  const std::vector<std::string> motions = {"point side=right dir=forward",
                                            "point side=right dir=left",
                                            "point side=right dir=right",
                                            "point side=right dir=up",
                                            "point side=right dir=down",
                                            "point side=left dir=left",
                                            "reach side=right dir=forward",
                                            "reach side=right dir=up",
                                            "reach side=right dir=down",
                                            "reach side=both dir=forward",
                                            "reach side=both dir=up",
                                            "reach side=both dir=down",
                                            "wipe side=right pattern=back_and_forth",
                                            "wipe side=right pattern=circles",
                                            "throw side=right style=overarm",
                                            "throw side=right style=underarm",
                                            "punch side=right count=3",
                                            "punch side=both count=4",
                                            "clap",
                                            "stretch dir=up",
                                            "stretch dir=out",
                                            "nod",
                                            "look dir=left",
                                            "look dir=right",
                                            "look dir=up",
                                            "look dir=down",
                                            "stand"};
  // Each action's clause as the corpus completes it (its defaults), and the old arm actions.
  const std::vector<std::string> clauses = {"point side=right dir=forward",
                                            "point side=right dir=up",
                                            "reach side=right dir=forward",
                                            "reach side=both dir=up",
                                            "wipe side=right pattern=back_and_forth",
                                            "throw side=right style=overarm",
                                            "punch side=right",
                                            "clap",
                                            "stretch dir=up",
                                            "nod",
                                            "look dir=left",
                                            "stand",
                                            "wave side=right",
                                            "raise_arms side=both"};
  std::string table;
  for (const std::string& motion : motions) {
    const std::string action = motion.substr(0, motion.find(' '));
    std::vector<std::string> others;
    for (const std::string& clause : clauses)
      if (clause.substr(0, clause.find(' ')) != action) others.push_back(clause);
    const Accepted result = accepted(motion, others);
    for (std::size_t k = 0; k < others.size(); ++k) {
      const int count = result.counts[k];
      if (count > 0) table += motion + " as " + others[k] + ": " + std::to_string(count) + "\n";
      const bool listed = alike().contains({motion, others[k]}) ||
                          (others[k] == "stand" && still_enough_for_stand().contains(motion));
      if (!listed) {
        EXPECT_EQ(count, 0) << motion << " accepted as " << others[k] << ": " << result.examples[k];
      }
    }
  }
  std::cout << "accepted as another action (of " << cases().size() << "):\n" << table;
}

TEST(ArmChecks, FindTheActionsInMeaningsOfTwoOrThreeClauses) {
  for (const char* text :
       {"walk dir=forward count=4; point dir=left", "nod count=2; wave side=right count=3",
        "point side=left dir=right; walk dir=forward count=3",
        "wave count=2; point side=right dir=up", "clap count=3; nod count=2",
        "look dir=left; look dir=right", "throw style=overarm; punch count=2",
        "wipe count=3; clap count=2", "stretch dir=up seconds=2; bow",
        "reach dir=down; stand seconds=2", "kneel; stretch dir=out", "jump count=2; clap count=4",
        "turn dir=left; throw side=left style=underarm", "punch side=both count=3; kick side=right",
        "nod count=3; look dir=down; nod count=1", "point dir=forward; reach dir=forward",
        "reach dir=forward; point dir=forward",
        "walk dir=backward count=4; wipe pattern=circles seconds=3",
        "raise_arms side=both; stretch dir=out; look dir=up"}) {
    expect_passed_in_few_cases(text);
  }
}

// Seated (after a sit), a gesture is judged as standing: hands from the shoulders, the head
// from the spine.
TEST(ArmChecks, PassSeatedGestures) {
  for (const char* gesture :
       {"point side=right dir=left", "point side=left dir=up", "point dir=down",
        "reach side=both dir=up", "reach side=right dir=forward", "reach side=left dir=down",
        "clap count=3", "punch side=both count=2", "stretch dir=up", "stretch dir=out seconds=2",
        "nod count=2", "look dir=right", "look dir=up", "look dir=down"}) {
    expect_passed_in_few_cases(std::string("sit; ") + gesture);
  }
}

// A body that shows no trunk or heels (a robot's, ShownParts) is not asked to lean into a
// reach or rise on its toes: an arm held straight ahead or up is its reach. A person's body is.
TEST(ArmChecks, AskTheLeanAndTheToesOfAReachOnlyOfABodyThatShowsThem) {
  const struct {
    const char* motion;
    const char* sentence;
    const char* missing;  // what a person's reach has that the motion has not
  } reaches[] = {
      {"point side=right dir=forward", "reach side=right dir=forward", "leaned only"},
      {"point side=left dir=up", "reach side=left dir=up", "the heels rose only"},
  };
  const ShownParts no_trunk{.trunk = false, .heels = true};
  const ShownParts no_heels{.trunk = true, .heels = false};
  for (const auto& r : reaches) {
    const Meaning meaning = parse_description(r.sentence, "test");
    for (const Case& c : cases()) {
      if (!in_few_cases(c)) continue;
      const Motion motion = animate_text(r.motion, c.height, c.fps, c.seed, c.variation);
      const CheckResult person = check_meaning(motion, meaning);
      EXPECT_FALSE(person.satisfied) << case_name(r.motion, c);
      EXPECT_NE(person.reason.find(r.missing), std::string::npos)
          << case_name(r.motion, c) << ": " << person.reason;
      const bool forward = std::string(r.sentence).ends_with("forward");
      const CheckResult robot = check_meaning(motion, meaning, forward ? no_trunk : no_heels);
      EXPECT_TRUE(robot.satisfied) << case_name(r.motion, c) << ": " << robot.reason;
      // The hand is still asked of any body: the other hand's reach is not this motion.
      const Meaning other = parse_description(
          forward ? "reach side=left dir=forward" : "reach side=right dir=up", "test");
      EXPECT_FALSE(check_meaning(motion, other, ShownParts{false, false}).satisfied)
          << case_name(r.motion, c);
    }
  }
}

// The time a wipe is out on its surface and a stretch is held, measured over the clause's own
// frames, is the stated one within 10%.
TEST(ArmChecks, MeasureTheStatedTimeOfAWipeAndAStretch) {
  for (const char* text :
       {"wipe seconds=1.5", "wipe pattern=circles seconds=4", "wipe seconds=2.5",
        "stretch dir=up seconds=1.5", "stretch dir=out seconds=4", "stretch dir=up seconds=3"}) {
    const Meaning meaning = parse_description(text, "test");
    for (const Case& c : cases()) {
      std::mt19937_64 body_rng(c.seed * 7 + 1);
      const BodyShape body = make_body(c.height, body_rng);
      std::mt19937_64 rng(c.seed + 100);
      const ProceduralMotion result = animate(meaning, body, c.fps, rng, c.variation);
      const MotionMeasurer measurer(result.motion);
      const double lasted = clause_duration_s(
          measurer.measure(result.clauses[0].first_frame, result.clauses[0].end_frame),
          meaning.clauses[0].action);
      EXPECT_TRUE(duration_matches(lasted, meaning.clauses[0].duration_s))
          << case_name(text, c) << ": " << lasted << " s";
    }
  }
}

// A throw's whip lasts two or three frames at 12.5 fps: its fastest forward step is still seen
// over 2.5 m/s, and near what 100 fps sees of the same throw.
TEST(ArmChecks, SeeAThrowsWhipAtTheCorpusFrameRate) {
  for (const char* style : {"overarm", "underarm"})
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      const std::string text = std::string("throw side=left style=") + style;
      std::array<double, 2> speed{};  // at 12.5 and 100 fps
      for (const int k : {0, 1}) {
        const Motion motion =
            animate_text(text, 1750, k == 0 ? 12.5 : 100, seed, Variation::kVaried);
        const MotionMeasurer measurer(motion);
        speed[static_cast<std::size_t>(k)] =
            measurer.measure(0, motion.frame_count()).arm.throw_speed[0];
      }
      EXPECT_GT(speed[0], 2500) << text << " " << seed;
      EXPECT_GT(speed[0], 0.6 * speed[1]) << text << " " << seed;
      EXPECT_LT(speed[1], 12000) << text << " " << seed;
    }
}

}  // namespace
}  // namespace jl2p
