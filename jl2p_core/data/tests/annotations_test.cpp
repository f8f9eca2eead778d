#include "jl2p/data/annotations.hpp"

#include <gtest/gtest.h>

#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/shared_data.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

std::string annotations_error(const std::string& json) {
  return testing::input_error_of([&] { parse_annotations(json, "a.json"); });
}

TEST(Annotations, KitMlAnnotationsLoadWithTheirTimes) {
  JL2P_REQUIRE_SHARED_DATA(data);
  const AnnotationTable table = load_annotations(data / "kit-ml/kitml_annotations.json");
  EXPECT_EQ(table.size(), 5766u);
  std::size_t sentences = 0;
  for (const auto& [id, motion] : table) {
    sentences += motion.annotations.size();
    for (const auto& a : motion.annotations) {
      EXPECT_LE(a.start_s, a.end_s) << a.seg_id;
      EXPECT_LE(a.end_s, motion.duration_s + 1e-6) << a.seg_id;
    }
  }
  EXPECT_EQ(sentences, 12164u);
  const AnnotatedMotion& first = table.at("00001");
  EXPECT_EQ(first.path, "KIT/4/WalkingStraightForward01_poses");
  EXPECT_DOUBLE_EQ(first.duration_s, 3.78);
  ASSERT_EQ(first.annotations.size(), 1u);
  EXPECT_EQ(first.annotations[0].text, "A person is walking forwards.");
  EXPECT_EQ(first.annotations[0].seg_id, "00001_0");
  EXPECT_DOUBLE_EQ(first.annotations[0].end_s, 3.78);
  EXPECT_TRUE(table.contains("M03966"));
}

TEST(Annotations, RoundTripKeepsTextsTimesAndMeanings) {
  AnnotationTable table;
  AnnotatedMotion& motion = table["s00007"];
  motion.path = "synthetic";
  motion.duration_s = 4.5;
  motion.annotations = {
      {"s00007_0", "A person walks 4 steps forward, then turns around.", 0.0, 4.5}};
  Meaning meaning;
  meaning.clauses.push_back(
      {Action::kWalk, Direction::kForward, Speed::kSlow, 4, Side::kNone, 0, Rotation::kNone});
  meaning.clauses.push_back(
      {Action::kTurn, Direction::kLeft, Speed::kNone, 0, Side::kNone, 180, Rotation::kNone});
  motion.meaning = meaning;
  const AnnotationTable back = parse_annotations(annotations_to_json(table), "a.json");
  ASSERT_EQ(back.size(), 1u);
  const AnnotatedMotion& read = back.at("s00007");
  EXPECT_EQ(read.annotations[0].text, motion.annotations[0].text);
  EXPECT_DOUBLE_EQ(read.duration_s, 4.5);
  ASSERT_TRUE(read.meaning.has_value());
  EXPECT_EQ(*read.meaning, meaning);
  EXPECT_EQ(describe(meaning), "walk dir=forward speed=slow count=4; turn dir=left angle=180");
}

TEST(Annotations, PerformancesAndDurationsRoundTrip) {
  AnnotationTable table;
  AnnotatedMotion& motion = table["s00009"];
  motion.duration_s = 6;
  motion.annotations = {{"s00009_0", "Wave for 2.5 seconds, then stand still.", 0.0, 6}};
  motion.meaning = parse_description("wave seconds=2.5; stand", "test");
  Performance performance;
  performance.meaning =
      parse_description("wave side=right count=3 seconds=2.48; stand seconds=2", "test");
  performance.frames = {{5, 40}, {44, 70}};
  motion.performance = performance;
  AnnotatedMotion& manners = table["s00010"];
  manners.duration_s = 5;
  manners.meaning = parse_description(
      "wipe side=left pattern=circles; pick_up from=floor; throw style=underarm", "test");
  const AnnotationTable back = parse_annotations(annotations_to_json(table), "a.json");
  EXPECT_EQ(back.at("s00010").meaning, manners.meaning);
  EXPECT_EQ(back.at("s00009").meaning, motion.meaning);
  EXPECT_EQ(back.at("s00009").performance, motion.performance);
  const std::string frames_out_of_order =
      R"({"01": {"duration": 2, "annotations": [], "performance": {"clauses": [{"action": "bow"},
      {"action": "stand"}], "frames": [[5, 9], [8, 12]]}}})";
  EXPECT_EQ(annotations_error(frames_out_of_order),
            "a.json: 01.performance.frames[1]: frames out of order");
  EXPECT_EQ(
      annotations_error(
          R"({"01": {"duration": 2, "annotations": [], "labels": {"clauses": [{"action": "wave", "duration_s": -1}]}}})"),
      "a.json: 01.labels.clauses[0].duration_s: expected seconds above 0 and at most 600");
  EXPECT_EQ(
      annotations_error(
          R"({"01": {"duration": 2, "annotations": [], "labels": {"clauses": [{"action": "wipe", "pattern": "floor"}]}}})"),
      "a.json: 01.labels.clauses[0].pattern: unknown value 'floor'");
  EXPECT_EQ(
      annotations_error(
          R"({"01": {"duration": 2, "annotations": [], "labels": {"clauses": [{"action": "lift", "from": "table", "style": "overarm"}]}}})"),
      "a.json: 01.labels.clauses[0].style: a second manner (from, pattern, style)");
}

TEST(Meaning, DescriptionsReadBackAndBadOnesAreNamed) {
  for (const char* text :
       {"walk dir=forward speed=slow count=4; turn dir=left angle=180",
        "jog dir=in_place seconds=10", "wave count=2 side=both; bow; kneel",
        "circle angle=90 rot=counterclockwise", "stand seconds=2.5", "point dir=up side=left",
        "wipe count=3 side=left pattern=circles",
        "pick_up from=table; throw side=right style=underarm", "stretch dir=out seconds=4"}) {
    EXPECT_EQ(describe(parse_description(text, "list:3")), text);
  }
  const auto error = [](const char* text) {
    return testing::input_error_of([text] { parse_description(text, "list:3"); });
  };
  EXPECT_EQ(error("fly"), "list:3: unknown action 'fly'");
  EXPECT_EQ(error("walk dir=sideways"), "list:3: unknown direction 'sideways'");
  EXPECT_EQ(error("wipe pattern=overarm"), "list:3: unknown pattern 'overarm'");
  EXPECT_EQ(error("throw style=fast"), "list:3: unknown style 'fast'");
  EXPECT_EQ(error("lift from=none"), "list:3: unknown from 'none'");
  EXPECT_EQ(error("lift from=floor style=overarm"),
            "list:3: style=overarm: a second manner (from, pattern, style)");
  EXPECT_EQ(error("shake_head count=2"), "list:3: unknown action 'shake_head'");
  EXPECT_EQ(error("walk dir=none"), "list:3: unknown direction 'none'");
  EXPECT_EQ(error("walk pace=fast"), "list:3: unknown key 'pace'");
  EXPECT_EQ(error("walk forward"), "list:3: expected key=value, got 'forward'");
  EXPECT_EQ(error("wave count=2.5"), "list:3: count=2.5: expected a whole number 0..1000");
  EXPECT_EQ(error("wave seconds=0"), "list:3: seconds=0: expected more than 0 and at most 600");
  EXPECT_EQ(error("wave seconds=nan"), "list:3: seconds=nan: not a number");
  EXPECT_EQ(error("bow; bow; bow; bow"), "list:3: 4 clauses, at most 3");
  EXPECT_EQ(error(" ; "), "list:3: no clause");
}

TEST(Annotations, BadFilesNameTheKeyPath) {
  EXPECT_EQ(annotations_error("[]"), "a.json: expected a JSON object of motions keyed by id");
  EXPECT_EQ(annotations_error(R"({"01": {"annotations": []}})"),
            "a.json: 01: missing key 'duration'");
  EXPECT_EQ(
      annotations_error(
          R"({"01": {"duration": 2, "annotations": [{"text": "x", "start": 0, "end": -1}]}})"),
      "a.json: 01.annotations[0].end: time must be a finite number >= 0");
  EXPECT_EQ(annotations_error(
                R"({"01": {"duration": 2, "annotations": [{"text": 5, "start": 0, "end": 1}]}})"),
            "a.json: 01.annotations[0].text: expected a string, got number");
  EXPECT_EQ(
      annotations_error(
          R"({"01": {"duration": 2, "annotations": [{"text": "x", "start": 1.5, "end": 1}]}})")
          .rfind("a.json: 01.annotations[0].end: ends before it starts", 0),
      0u);
  EXPECT_EQ(
      annotations_error(
          R"({"01": {"duration": 2, "annotations": [], "labels": {"clauses": [{"action": "fly"}]}}})"),
      "a.json: 01.labels.clauses[0].action: unknown action 'fly'");
  EXPECT_NE(annotations_error(R"({"01": {"duration": )").find("a.json: invalid JSON"),
            std::string::npos);
}

}  // namespace
}  // namespace jl2p
