// The KIT-ML-style wording of the corpus's meanings (Phrasing::kKit in jl2p/corpus/synth.hpp).
//
// The templates follow how the annotators of KIT-ML's training split describe these motions:
// light verbs with a noun ("performs a kick", "makes a left turn", "does two squats"), counts
// as "for 4 steps" or "with 4 steps", vague counts ("a few steps"), "counter clockwise" in two
// words, "180degree", "with medium speed", order words ("before turning", "after walking
// forward, ..."), subjects such as "Somebody", "Subject" or "The human", fragments without
// "is" ("A person jogging forward"), and the surface of typed text: lower-case starts,
// missing full stops, typos. No sentence of the dataset is copied. The arm, trunk and head
// actions' templates ("points in front of him with his right hand", "performs a wiping motion",
// "is boxing with his left hand") follow the training split's sentences of those kinds only:
// the test split's are the held-out measure (bench/kit_action_sentences.py).
//
// Every template is written in the third person and turned into the -ing form word by word
// (in_form), so the two forms always state the same attributes.
#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "jl2p/corpus/synth.hpp"
#include "phrasing.hpp"

namespace jl2p {
namespace {

using namespace phrasing;
using Words = std::vector<std::string>;

constexpr double kKitClauseShare = 0.6;  // clauses worded here; the rest use the procedural ones
constexpr double kLowerCaseStart = 0.3;  // "a person walks forward."
constexpr double kNoFullStop = 0.3;      // "A person walks forward"
constexpr double kTypo = 0.04;           // one mistyped word

std::string side_word(Side side) {
  return side == Side::kLeft ? "left" : "right";
}

// "the left foot", "his left leg".
std::string limb(Side side, const std::string& his, const Words& limbs, Rng& rng) {
  return pick(rng, Words{"the", his}) + " " + side_word(side) + " " + pick(rng, limbs);
}

std::string speed_phrase(Speed speed, Rng& rng) {
  switch (speed) {
    case Speed::kSlow:
      return pick(
          rng, Words{"slowly", "quite slow", "very slowly", "with slow speed", "at a slow speed"});
    case Speed::kFast:
      return pick(rng, Words{"quickly", "quite fast", "fast", "with high speed", "at a high speed",
                             "hastily"});
    case Speed::kNormal:
      return pick(rng, Words{"with medium speed", "at medium speed", "at a normal speed",
                             "in a normal pace"});
    default: return "";
  }
}

std::string direction_phrase(Direction direction, const std::string& his, Rng& rng) {
  switch (direction) {
    case Direction::kForward:
      return pick(rng, Words{"forward", "forwards", "straight forward", "in forward direction"});
    case Direction::kBackward:
      return pick(rng, Words{"backwards", "backward", "in backward direction"});
    case Direction::kLeft:
    case Direction::kRight: {
      const std::string side = direction == Direction::kLeft ? "left" : "right";
      return pick(rng, Words{"to the " + side, "to the " + side + " side", side + "wards",
                             "sideways to the " + side, "to " + his + " " + side});
    }
    case Direction::kInPlace:
      return pick(rng, Words{"in place", "on the spot", "on the same spot"});
    default: return "";
  }
}

Phrase locomotion(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = full.action;
  // Phrases that state the action only ("performs a running motion").
  if (full.direction == Direction::kForward && chance(rng, 0.15)) {
    static const std::map<Action, Words> kActionOnly = {
        {Action::kWalk, {"walks a few meters", "walks a short distance"}},
        {Action::kJog,
         {"jogs a short distance", "jogs for some meters", "performs a jogging motion"}},
        {Action::kRun,
         {"performs a running motion", "makes a short run", "runs a short distance"}}};
    return {pick(rng, kActionOnly.at(full.action)), stated};
  }
  const bool sideways = full.direction == Direction::kLeft || full.direction == Direction::kRight;
  std::string verb = full.action == Action::kJog   ? "jogs"
                     : full.action == Action::kRun ? "runs"
                     : full.direction == Direction::kInPlace
                         ? pick(rng, Words{"walks", "steps"})
                         : pick(rng, Words{"walks", "walks", "goes", "moves"});
  if (full.action == Action::kWalk && sideways && chance(rng, 0.3)) verb = "steps sideways";
  std::string direction;
  if (full.direction != Direction::kForward || chance(rng, 0.8)) {
    stated.direction = full.direction;
    direction = direction_phrase(full.direction, his, rng);
    if (verb == "steps sideways")
      direction =
          "to the " + side_word(full.direction == Direction::kLeft ? Side::kLeft : Side::kRight);
  }
  std::string speed;
  if (full.speed != Speed::kNormal ? chance(rng, 0.85) : chance(rng, 0.2)) {
    stated.speed = full.speed;
    speed = speed_phrase(full.speed, rng);
  }
  const bool counts = verb != "steps sideways";         // not "steps sideways 4 steps"
  if (counts && chance(rng, 0.45) && full.count > 0) {  // 0: a duration says how long
    stated.count = full.count;
    const std::string n = number_word(full.count, rng);
    switch (uniform_int(rng, 0, 3)) {
      case 0: return {join({verb, direction, "for " + n + " steps", speed}), stated};
      case 1: return {join({verb, n + " steps", direction, speed}), stated};
      case 2: return {join({verb, direction, "with " + n + " steps", speed}), stated};
      default:
        if (full.action == Action::kWalk)
          return {join({pick(rng, Words{"makes", "takes"}), n, "steps", direction, speed}), stated};
        return {join({verb, direction, "for " + n + " steps", speed}), stated};
    }
  }
  if (counts && chance(rng, 0.3)) {
    return {join({verb, pick(rng, Words{"a few steps", "some steps", "several steps"}), direction,
                  speed}),
            stated};
  }
  if (!speed.empty() && speed.ends_with("ly") && speed.find(' ') == std::string::npos &&
      chance(rng, 0.25))
    return {join({speed, verb, direction}), stated};
  return {join({verb, direction, speed}), stated};
}

Phrase turn(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kTurn;
  const std::string side = full.direction == Direction::kLeft ? "left" : "right";
  if (full.angle_deg == 180 && chance(rng, 0.35)) {
    stated.angle_deg = 180;
    if (chance(rng, 0.5)) {
      stated.direction = full.direction;
      return {pick(rng, Words{"turns around to the " + side,
                              "turns around over " + his + " " + side + " shoulder",
                              "turns around on the spot to the " + side}),
              stated};
    }
    return {pick(rng, Words{"turns around", "turns around on the spot", "turns back"}), stated};
  }
  stated.direction = full.direction;
  if (chance(rng, 0.3))
    return {pick(rng, Words{"makes a " + side + " turn", "does a " + side + " turn",
                            "performs a " + side + " turn"}),
            stated};
  if (chance(rng, 0.4))
    return {"turns " + pick(rng, Words{side, "to the " + side, "to " + his + " " + side,
                                       "on the spot to the " + side}),
            stated};
  stated.angle_deg = full.angle_deg;
  const bool quarter = full.angle_deg == 90;
  const std::string number = quarter ? pick(rng, Words{"90", "90", "ninety"})
                                     : pick(rng, Words{"180", "180", "a hundred and eighty"});
  if (chance(rng, 0.3)) {
    const std::string degrees = number.starts_with("a ") ? "180" : number;  // not "a a hundred"
    return {join({pick(rng, Words{"does", "makes", "performs"}), "a", degrees, "degree turn to the",
                  side}),
            stated};
  }
  const std::string angle =
      chance(rng, 0.15) && number.find(' ') == std::string::npos && number[0] != 'n'
          ? number + "degree"
          : pick(rng, Words{"", "by "}) + number +
                pick(rng, Words{" degrees", " degrees", " degree"});
  return {
      join({"turns", angle, pick(rng, Words{"to the " + side, "to " + his + " " + side, side})}),
      stated};
}

Phrase circle(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kCircle;
  const bool clockwise = full.rotation == Rotation::kClockwise;
  std::string rotation;
  if (chance(rng, 0.85)) {
    stated.rotation = full.rotation;
    rotation =
        clockwise
            ? pick(rng, Words{"clockwise", "clockwise", "clock wise", "in clockwise direction",
                              "to the right"})
            : pick(rng, Words{"counter clockwise", "counterclockwise", "anti-clockwise",
                              "anticlockwise", "in counterclockwise direction", "to the left"});
  }
  std::string part;
  if (full.angle_deg != 360 || chance(rng, 0.5)) {
    stated.angle_deg = full.angle_deg;
    part = full.angle_deg == 90 ? pick(rng, Words{"a quarter circle", "a quarter of a circle"})
           : full.angle_deg == 180
               ? pick(rng, Words{"a half circle", "half a circle", "a semicircle"})
               : pick(rng, Words{"a full circle", "a whole circle", "a complete circle"});
  }
  const std::string verb = pick(rng, Words{"walks", "walks", "goes", "moves"});
  // "walks in a clockwise circle", "walks a counter clockwise half circle"
  // (only where the rotation can stand before the noun: not "a clockwise full circle")
  const bool before_noun = part.empty() || part == "a quarter circle" || part == "a half circle" ||
                           part == "a semicircle";
  if (!rotation.empty() && rotation.find(' ') == std::string::npos && before_noun &&
      chance(rng, 0.3)) {
    const std::string article = rotation.starts_with("a") ? "an" : "a";  // "an anticlockwise"
    const std::string noun = part.empty() ? "circle" : part.substr(2);   // "quarter circle"
    return {join({verb, part.empty() ? "in" : "", article, rotation, noun}), stated};
  }
  if (part.empty()) part = pick(rng, Words{"in a circle", "around in a circle", "in a big circle"});
  return {join({verb, part, rotation}), stated};
}

Phrase jump(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kJump;
  std::string where;
  if (full.direction == Direction::kForward) {
    stated.direction = Direction::kForward;
    where = pick(rng, Words{"forward", "forwards", "to the front", "forward with both feet"});
  } else if (chance(rng, 0.7)) {
    stated.direction = Direction::kInPlace;
    where = pick(rng, Words{"in place", "on the spot", "up and down", "on the same spot"});
  }
  if (chance(rng, 0.5) && full.count > 0) {
    stated.count = full.count;
    if (full.count == 1)
      return {join({pick(rng, Words{"makes a single jump", "does one jump",
                                    "performs a single jump", "jumps once"}),
                    where}),
              stated};
    if (chance(rng, 0.5))
      return {join({pick(rng, Words{"makes", "does", "performs"}), number_word(full.count, rng),
                    "jumps", where}),
              stated};
    return {join({"jumps", where, times_phrase(full.count, rng)}), stated};
  }
  if (full.count > 1 && chance(rng, 0.3)) return {join({"jumps", where, "a few times"}), stated};
  return {join({"jumps", where}), stated};
}

Phrase hop(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kHop;
  std::string leg;
  if (chance(rng, 0.85)) {
    stated.side = full.side;
    leg = pick(rng, Words{"on", "on", "with"}) + " " + limb(full.side, his, {"leg", "foot"}, rng);
  } else {
    leg = pick(rng, Words{"on one leg", "on one foot", "on a single leg"});
  }
  if (chance(rng, 0.4) && full.count > 0) {
    stated.count = full.count;
    if (chance(rng, 0.4))
      return {join({pick(rng, Words{"makes", "does", "performs"}), number_word(full.count, rng),
                    "hops", leg}),
              stated};
    return chance(rng, 0.5) ? Phrase{join({"hops", times_phrase(full.count, rng), leg}), stated}
                            : Phrase{join({"hops", leg, times_phrase(full.count, rng)}), stated};
  }
  return {join({pick(rng, Words{"hops", "hops", "does a few hops"}), leg}), stated};
}

Phrase wave(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kWave;
  std::string hand;  // starts with "with"
  if (chance(rng, 0.85)) {
    stated.side = full.side;
    hand =
        full.side == Side::kBoth
            ? pick(rng, Words{"with both hands", "with both arms", "with both hands symmetrically"})
            : "with " + limb(full.side, his, {"hand", "hand", "arm"}, rng);
  }
  std::string times;
  if (chance(rng, 0.25) && full.count > 0) {
    stated.count = full.count;
    times = times_phrase(full.count, rng);
  }
  if (hand.empty())
    return {join({"waves", pick(rng, Words{"", "to someone", "to greet"}), times}), stated};
  switch (uniform_int(rng, 0, 3)) {
    case 0: return {join({"performs a waving motion", hand, times}), stated};
    case 1: return {join({"stands and waves", hand, times}), stated};
    case 2: return {join({"waves", times, hand}), stated};
    default:
      return {join({"waves", hand, times, pick(rng, Words{"", "to greet", "to someone"})}), stated};
  }
}

Phrase raise_arms(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kRaiseArms;
  stated.side = full.side;
  if (full.side == Side::kBoth && chance(rng, 0.3)) {
    return {pick(rng, Words{"stretches both arms up", "stretches " + his + " arms up to the sky",
                            "puts both hands in the air"}),
            stated};
  }
  const std::string limbs =
      full.side == Side::kBoth
          ? pick(rng, Words{"both arms", "both hands", his + " arms", "the arms"})
          : limb(full.side, his, {"arm", "arm", "hand"}, rng);
  const std::string verb = pick(rng, Words{"raises", "lifts", "lifts up", "puts up"});
  const std::string where = verb.ends_with(" up")
                                ? pick(rng, Words{"", "above the head", "over " + his + " head"})
                                : pick(rng, Words{"", "", "up", "above the head", "up high"});
  return {join({verb, limbs, where}), stated};
}

Phrase kick(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kKick;
  if (chance(rng, 0.15))
    return {pick(rng, Words{"performs a kick", "performs a high kick", "does a kick",
                            "kicks the air", "kicks something in front"}),
            stated};
  stated.side = full.side;
  if (chance(rng, 0.25))
    return {pick(rng, Words{"performs a ", "does a ", "makes a "}) + side_word(full.side) + " kick",
            stated};
  const std::string foot = limb(full.side, his, {"foot", "leg"}, rng);
  return {pick(rng, Words{"performs a kick with ", "does a kick with ", "makes a kick with ",
                          "kicks with ", "kicks the air with "}) +
              foot,
          stated};
}

Phrase posture(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = full.action;
  if (full.action == Action::kKneel && chance(rng, 0.2))
    return {pick(rng, Words{"goes down on " + his + " knees", "gets down on " + his + " knees",
                            "goes down to " + his + " knees"}),
            stated};
  static const std::map<Action, Words> kPhrases = {
      {Action::kSquat,
       {"performs a squat", "does a squat", "performs a single squat", "makes a squat", "crouches",
        "goes down into a squat", "does a squat and stands up again",
        "goes down into a squat and comes back up"}},
      {Action::kKneel,
       {"kneels down", "gets down on one knee", "kneels down on the floor", "goes down on one knee",
        "kneels down and stands up again", "kneels down for a moment"}},
      {Action::kBow,
       {"bows slightly", "bows gently", "does a ninety degree bow", "makes a bow",
        "bends forward in a bow", "bows down", "takes a bow", "performs a bow"}},
      {Action::kStand,
       {"stands still", "stands on the same spot", "stands around", "stands without moving",
        "stands in a relaxed pose", "stands and does nothing"}}};
  return {pick(rng, kPhrases.at(full.action)), stated};
}

// ---- the arm, trunk and head actions, as KIT-ML's annotators word them: "points in front of
// him with his right hand", "reaches for something with their right hand", "picks something up
// from the ground", "performs a wiping motion with the left hand", "makes a throwing gesture",
// "is boxing with his left hand", "stretches his arms up to the sky", "bends over" ----

// "with his right hand", "using the left fist"; both sides: "with both hands".
std::string kit_hand(Side side, const std::string& his, Rng& rng,
                     const Words& limbs = {"hand", "hand", "arm"}) {
  return with_hand(side, {"the", his}, limbs, rng);
}

// Where an arm points or reaches, the arms stretch or the head looks, in KIT-ML's words.
std::string kit_where(Action action, Direction direction, const std::string& his, Rng& rng) {
  const std::string him = object_pronoun(his);
  switch (direction) {
    case Direction::kForward:
      return pick(rng, Words{"in front of " + him, "forward", "to the front", "straight forward"});
    case Direction::kLeft:
    case Direction::kRight: {
      const std::string side =
          side_word(direction == Direction::kLeft ? Side::kLeft : Side::kRight);
      return pick(rng,
                  Words{"to the " + side, "to the " + side + " side", "to " + his + " " + side,
                        action == Action::kPoint ? "to something on the " + side : side + "wards"});
    }
    case Direction::kUp:
      if (action == Action::kStretch)
        return pick(rng, Words{"up to the sky", "upwards", "above the head", "up"});
      if (action == Action::kReach)
        return pick(rng, Words{"up", "upwards", "for something high above", "up high"});
      return pick(rng, Words{"into the air", "upwards", "up to the sky", "up to the ceiling"});
    case Direction::kDown:
      if (action == Action::kReach)
        return pick(rng, Words{"down", "down to the floor", "for something on the ground"});
      return pick(rng, Words{"to the ground", "down to the floor", "downwards", "at the floor"});
    case Direction::kOut:
      return pick(rng, Words{"out to the side", "out to the sides", "sideways", "to the sides"});
    default: return "";
  }
}

// The direction or hand said (recorded) or left unsaid ("").
std::string kit_stated_where(const Clause& full, const std::string& his, double share, Rng& rng,
                             Clause& stated) {
  return said_direction(full, share, rng, stated,
                        [&] { return kit_where(full.action, full.direction, his, rng); });
}
std::string kit_stated_hand(const Clause& full, const std::string& his, double share, Rng& rng,
                            Clause& stated) {
  return said_side(full, share, rng, stated, [&] { return kit_hand(full.side, his, rng); });
}

Phrase point(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kPoint;
  const std::string where = kit_stated_where(full, his, 0.8, rng, stated);
  const std::string hand = kit_stated_hand(full, his, 0.8, rng, stated);
  if (where.empty())
    return {join({pick(rng, Words{"points to something", "points at something",
                                  "performs a pointing gesture"}),
                  hand}),
            stated};
  if (chance(rng, 0.2)) return {join({"performs a pointing gesture", where, hand}), stated};
  return {chance(rng, 0.6) ? join({"points", where, hand}) : join({"points", hand, where}), stated};
}

Phrase reach(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kReach;
  std::string where = kit_stated_where(full, his, 0.75, rng, stated);
  if (where.empty()) where = pick(rng, Words{"for something", "for an object"});
  const std::string hand = kit_stated_hand(full, his, 0.8, rng, stated);
  return {join({"reaches", where, hand}), stated};
}

// "from the ground", "from a table in front of him"
std::string kit_from(Manner manner, const std::string& his, Rng& rng) {
  return manner == Manner::kFloor
             ? pick(rng, Words{"from the ground", "from the floor",
                               "from the ground in front of " + object_pronoun(his)})
             : pick(rng, Words{"from a table", "from the table",
                               "from a table in front of " + object_pronoun(his)});
}

Phrase pick_up(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kPickUp;
  std::string from;
  if (chance(rng, 0.75)) {
    stated.manner = full.manner;
    from = kit_from(full.manner, his, rng);
  }
  const std::string thing = pick(rng, Words{"something", "an object", "a box"});
  if (full.manner == Manner::kFloor && chance(rng, 0.2))
    return {join({"bends down and picks up", thing, from}), stated};
  return {chance(rng, 0.5) ? join({"picks up", thing, from}) : join({"picks", thing, "up", from}),
          stated};
}

Phrase lift(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kLift;
  std::string from;
  if (chance(rng, 0.75)) {
    stated.manner = full.manner;
    from = kit_from(full.manner, his, rng);
  }
  const std::string thing =
      pick(rng, Words{"something", "something heavy", "a heavy object", "an object", "a box"});
  const std::string hands = pick(rng, Words{"", "with both hands", "using both hands"});
  switch (uniform_int(rng, 0, 2)) {
    case 0: return {join({"lifts", thing, "up", hands, from}), stated};
    case 1: return {join({"lifts", thing, from, "and puts it down again"}), stated};
    default: return {join({"lifts", thing, from, "up to the chest and lowers it again"}), stated};
  }
}

Phrase wipe(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kWipe;
  const bool circles = full.manner == Manner::kCircles;
  std::string pattern;
  if (chance(rng, 0.65)) {
    stated.manner = full.manner;
    pattern = circles
                  ? pick(rng, Words{"in circles", "in a circular motion", "in circular movements"})
                  : pick(rng, Words{"back and forth", "from side to side", "to and fro"});
  }
  std::string times;
  if (full.count > 0 && chance(rng, 0.3)) {
    stated.count = full.count;
    times = times_phrase(full.count, rng);
  }
  const std::string hand = kit_stated_hand(full, his, 0.8, rng, stated);
  switch (uniform_int(rng, 0, 3)) {
    case 0:
      return {join({"wipes", pick(rng, Words{"a surface", "something", "a table", "the table"}),
                    pattern, hand, times}),
              stated};
    case 1:
      return {join({pick(rng, Words{"performs a wiping motion", "makes a wiping movement",
                                    "does a wiping move"}),
                    hand, pattern, times}),
              stated};
    case 2: return {join({"wipes", pattern, times, hand}), stated};
    default: return {join({"wipes something", hand, pattern, times}), stated};
  }
}

Phrase throwing(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kThrow;
  std::string style;
  if (chance(rng, 0.6)) {
    stated.manner = full.manner;
    style = full.manner == Manner::kOverarm ? pick(rng, Words{"overhand", "overarm"})
                                            : pick(rng, Words{"underhand", "underarm"});
  }
  if (chance(rng, 0.8)) stated.side = full.side;
  const std::string hand = stated.side == Side::kNone ? "" : kit_hand(full.side, his, rng);
  if (!hand.empty() && style.empty() && chance(rng, 0.2))
    return {"performs a " + side_word(full.side) + " handed throwing motion", stated};
  switch (uniform_int(rng, 0, 2)) {
    case 0:
      return {join({"throws", pick(rng, Words{"something", "an object", "a ball"}), style, hand}),
              stated};
    case 1:
      return {join({pick(rng, Words{"performs a", "makes a"}), style,
                    pick(rng, Words{"throwing motion", "throwing gesture"}), hand}),
              stated};
    default: return {join({"throws something", hand, style}), stated};
  }
}

Phrase punch(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kPunch;
  std::string hand;
  if (chance(rng, 0.8)) {
    stated.side = full.side;
    hand =
        full.side == Side::kBoth
            ? pick(rng, Words{"alternately with both hands", "with both hands", "with both fists"})
            : kit_hand(full.side, his, rng, {"hand", "hand", "fist"});
  }
  if (full.count > 0 && chance(rng, 0.4)) {
    stated.count = full.count;
    if (full.count > 1 && chance(rng, 0.4))
      return {join({"performs", number_word(full.count, rng), "punches", hand}), stated};
    return {join({"punches", pick(rng, Words{"", "forward"}), times_phrase(full.count, rng), hand}),
            stated};
  }
  if (full.count == 1 && chance(rng, 0.3)) {
    stated.count = 1;  // "a punch" says one
    return {join({"performs a punch", hand}), stated};
  }
  return {join({pick(rng, Words{"punches forward", "performs a punching motion", "boxes",
                                "punches the air"}),
                hand}),
          stated};
}

Phrase clap(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kClap;
  const std::string hands = pick(rng, Words{his + " hands", his + " hands", "the hands"});
  if (full.count > 0 && chance(rng, 0.5)) {
    stated.count = full.count;
    if (chance(rng, 0.3))
      return {join({"performs", number_word(full.count, rng), "claps"}), stated};
    return {join({"claps", hands, times_phrase(full.count, rng)}), stated};
  }
  return {join({"claps", pick(rng, Words{hands, hands + " together", "in front of the chest"})}),
          stated};
}

Phrase stretch(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kStretch;
  const std::string where = kit_stated_where(full, his, 0.75, rng, stated);
  if (where.empty())
    return {pick(rng, Words{"stretches " + his + " body", "performs a stretching movement",
                            "stretches " + his + " arms"}),
            stated};
  if (full.direction == Direction::kUp && chance(rng, 0.2))
    return {"stretches with the arms above the head", stated};
  return {join({"stretches", pick(rng, Words{his + " arms", "both arms", "the arms"}), where}),
          stated};
}

Phrase bend(const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kBend;
  return {pick(rng, Words{"bends over", "bends down", "bends forward with a straight back",
                          "bends " + his + " upper body forward", "bends down and comes back up",
                          "performs a forward bend", "bends forward"}),
          stated};
}

Phrase sit(const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kSit;
  return {
      pick(rng, Words{"sits down on a chair", "sits on a chair", "sits down", "takes a seat",
                      "sits down on something", "sits on something behind " + object_pronoun(his)}),
      stated};
}

// How a stand up is helped, as KIT-ML's annotators add it a quarter of the time ("using his
// hands", "with the support of the left hand", from the train split); "" otherwise. A hand
// said here is no side of the stand up, which has none.
std::string kit_rising_support(const std::string& his, Rng& rng) {
  if (!chance(rng, 0.25)) return "";
  const std::string hand = pick(rng, Words{"left", "right"}) + " hand";
  const std::string self = reflexive_pronoun(his);
  return pick(
      rng,
      Words{"using " + his + " hands", "using both hands", "using " + his + " " + hand,
            "using the " + hand, "with the help of " + his + " hands",
            "with the support of the " + hand, "with the support of " + his + " " + hand,
            "supporting " + self + " with " + his + " " + hand,
            "by using both of " + his + " hands", "pushing " + self + " up with " + his + " hands",
            "leaning on " + his + " " + hand});
}

Phrase stand_up_words(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kStandUp;
  if (full.manner == Manner::kKnees) {
    stated.manner = Manner::kKnees;
    return {
        pick(rng, Words{"stands up from a kneeling position", "gets up from " + his + " knees",
                        "stands up from kneeling", "rises from " + his + " knees",
                        "stands up from the knees", "starts on " + his + " knees and stands up"}),
        stated};
  }
  if (full.manner == Manner::kFloor) {
    stated.manner = Manner::kFloor;
    return {pick(rng, Words{"stands up from lying on the floor", "gets up from the ground",
                            "stands up from lying on the ground", "gets up off the floor",
                            "stands up from a lying position on the floor",
                            "lies on " + his + " face and stands up",
                            "lies flat on the floor and gets up", "stands up from all fours",
                            "starts on all fours and stands up",
                            "stands up from laying flat on the ground"}),
            stated};
  }
  return {pick(rng, Words{"stands up", "stands up", "stands up from the chair", "gets up",
                          "gets up from the chair", "stands up from a sitting position",
                          "stands up from sitting", "stands up again"}),
          stated};
}

Phrase stand_up(const Clause& full, const std::string& his, Rng& rng) {
  Phrase phrase = stand_up_words(full, his, rng);
  phrase.first = join({phrase.first, kit_rising_support(his, rng)});
  return phrase;
}

Phrase nod(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kNod;
  if (full.count > 0 && chance(rng, 0.45)) {
    stated.count = full.count;
    return {join({"nods", pick(rng, Words{"", his + " head", "with the head"}),
                  times_phrase(full.count, rng)}),
            stated};
  }
  return {pick(rng, Words{"nods", "nods with the head", "nods " + his + " head",
                          "performs a nodding motion", "makes a nodding gesture"}),
          stated};
}

Phrase look(const Clause& full, const std::string& his, Rng& rng) {
  Clause stated;
  stated.action = Action::kLook;
  stated.direction = full.direction;
  switch (full.direction) {
    case Direction::kUp:
      return {pick(rng, Words{"looks up to the sky", "looks up to the ceiling", "looks up",
                              "looks upwards"}),
              stated};
    case Direction::kDown:
      return {pick(rng, Words{"looks down to the ground", "looks at the floor", "looks down",
                              "looks at the ground", "looks down at " + his + " feet"}),
              stated};
    default: return {"looks " + kit_where(Action::kLook, full.direction, his, rng), stated};
  }
}

// One clause in KIT style, third person.
Phrase kit_words(const Clause& full, const std::string& his, Rng& rng) {
  switch (full.action) {
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun: return locomotion(full, his, rng);
    case Action::kTurn: return turn(full, his, rng);
    case Action::kCircle: return circle(full, rng);
    case Action::kJump: return jump(full, rng);
    case Action::kHop: return hop(full, his, rng);
    case Action::kWave: return wave(full, his, rng);
    case Action::kRaiseArms: return raise_arms(full, his, rng);
    case Action::kKick: return kick(full, his, rng);
    case Action::kPoint: return point(full, his, rng);
    case Action::kReach: return reach(full, his, rng);
    case Action::kPickUp: return pick_up(full, his, rng);
    case Action::kLift: return lift(full, his, rng);
    case Action::kWipe: return wipe(full, his, rng);
    case Action::kThrow: return throwing(full, his, rng);
    case Action::kPunch: return punch(full, his, rng);
    case Action::kClap: return clap(full, his, rng);
    case Action::kStretch: return stretch(full, his, rng);
    case Action::kBend: return bend(his, rng);
    case Action::kSit: return sit(his, rng);
    case Action::kStandUp: return stand_up(full, his, rng);
    case Action::kNod: return nod(full, his, rng);
    case Action::kLook: return look(full, his, rng);
    default: return posture(full, his, rng);  // squat, kneel, bow, stand
  }
}

}  // namespace

// Either style, in `form`, with the clause's duration.
Phrase phrasing::kit_clause_phrase(const Clause& full, Form form, const std::string& his,
                                   Rng& rng) {
  Phrase phrase;
  if (!chance(rng, kKitClauseShare)) {
    phrase = procedural_clause_phrase(full, form, his, rng);
  } else {
    phrase = kit_words(full, his, rng);
    phrase.first = in_form(phrase.first, form);
  }
  add_duration(phrase, full, rng);
  return phrase;
}

namespace {

// Words that state an arm, trunk or head action or one of its attributes; a typo spares them
// in the sentences of those actions only (the sentences of the others keep their typos).
bool protected_arm_trunk_or_head_word(const std::string& word) {
  // Only words of five letters or more can get a typo.
  static const std::set<std::string> kWords = {
      // actions
      "points", "pointing", "reaches", "reaching", "picks", "picking", "lifts", "lifting", "wipes",
      "wiping", "throw", "throws", "throwing", "tosses", "tossing", "punch", "punches", "punching",
      "boxes", "boxing", "claps", "clapping", "applauds", "applauding", "stretch", "stretches",
      "stretching", "spreads", "spreading", "bends", "bending", "sitting", "seated", "stands",
      "standing", "rises", "rising", "nodding", "looks", "looking", "glances", "glancing",
      // directions, manners, sides, counts
      "forward", "forwards", "front", "ahead", "straight", "leftwards", "rightwards", "right",
      "upwards", "upward", "above", "ceiling", "downwards", "downward", "floor", "ground",
      "sideways", "sides", "table", "circles", "circle", "circular", "forth", "overarm", "overhand",
      "underarm", "underhand", "knees", "kneeling", "lying", "laying", "fours", "crawling", "hands",
      "fists", "handed", "three", "seven", "eight", "twice", "times", "single",
      // durations
      "second", "seconds", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen",
      "seventeen", "eighteen", "nineteen", "twenty"};
  return kWords.count(word) > 0;
}

// Words a typo may not touch: those that state an action or an attribute.
bool protected_word(const std::string& word) {
  // Only words of five letters or more can get a typo.
  static const std::set<std::string> kWords = {
      // actions
      "walks", "walking", "strolls", "strolling", "moves", "moving", "going", "steps", "stepping",
      "jogging", "trots", "trotting", "running", "sprints", "sprinting", "turns", "turning",
      "rotates", "rotating", "circle", "semicircle", "jumps", "jumping", "leaps", "leaping",
      "hopping", "waves", "waving", "raises", "raising", "lifts", "lifting", "stretches",
      "stretching", "putting", "kicks", "kicking", "squat", "squats", "squatting", "crouches",
      "crouching", "kneels", "kneeling", "bowing", "bends", "bending", "straightens",
      "straightening", "stands", "standing", "still",
      // directions, rotations, angles, speeds, sides, counts
      "forward", "forwards", "backward", "backwards", "sideways", "leftwards", "rightwards",
      "front", "place", "ahead", "straight", "reverse", "around", "clock", "clockwise",
      "counterclockwise", "anticlockwise", "counter", "quarter", "whole", "complete", "degree",
      "degrees", "ninety", "hundred", "eighty", "slowly", "quickly", "hastily", "briskly",
      "rapidly", "leisurely", "medium", "normal", "moderate", "right", "hands", "three", "seven",
      "eight", "twice", "times", "single",
      // durations
      "second", "seconds", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen",
      "seventeen", "eighteen", "nineteen", "twenty"};
  return kWords.count(word) > 0;
}

}  // namespace

std::string phrasing::with_typo(const std::string& sentence, const Meaning& meaning, Rng& rng) {
  const bool arm_trunk_or_head =
      std::any_of(meaning.clauses.begin(), meaning.clauses.end(),
                  [](const Clause& clause) { return is_arm_trunk_or_head_action(clause.action); });
  std::vector<std::pair<std::size_t, std::size_t>> candidates;  // [begin, end) of a word
  for (std::size_t i = 0; i < sentence.size();) {
    std::size_t end = i;
    while (end < sentence.size() && std::isalpha(static_cast<unsigned char>(sentence[end]))) ++end;
    if (end - i >= 5) {
      std::string word = sentence.substr(i, end - i);
      for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (!protected_word(word) && !(arm_trunk_or_head && protected_arm_trunk_or_head_word(word)))
        candidates.emplace_back(i, end);
    }
    i = end == i ? i + 1 : end;
  }
  if (candidates.empty()) return sentence;
  const auto [begin, end] = pick(rng, candidates);
  // A position inside the word, never its first letter.
  const std::size_t at =
      begin + 1 + static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(end - begin) - 3));
  std::string typed = sentence;
  switch (uniform_int(rng, 0, 2)) {
    case 0: typed.insert(at, 1, typed[at]); break;  // "joggs"
    case 1: typed.erase(at, 1); break;              // "quater"
    default:  // "perofrms" (two equal letters: dropped instead, "helo")
      if (typed[at] == typed[at + 1]) {
        typed.erase(at, 1);
      } else {
        std::swap(typed[at], typed[at + 1]);
      }
      break;
  }
  return typed;
}

namespace {

// The procedural subjects and those KIT-ML's annotators add.
Subject pick_kit_subject(Rng& rng) {
  static const std::vector<Subject> kSubjects = {
      {"A person", "his"}, {"A person", "his"},    {"A person", "their"},      {"A person", "her"},
      {"Someone", "his"},  {"Somebody", "his"},    {"A human", "its"},         {"The human", "its"},
      {"Subject", "his"},  {"The subject", "his"}, {"The person", "his"},      {"A man", "his"},
      {"A woman", "her"},  {"Person", "his"},      {"A human subject", "his"}, {"He", "his"},
      {"She", "her"},      {"The man", "his"},     {"The woman", "her"},       {"A figure", "its"}};
  return pick(rng, kSubjects);
}

// A first clause's stand up whose start is said of the subject, as KIT-ML's annotators often
// put it ("A kneeling person stands up", "A sitting person is standing up", "A crawling person
// stands up", from the train split), three times in ten; none for other clauses. A stand up
// without a manner rises from a seat (only a first clause stands up: next_clause in synth.cpp).
std::optional<Subject> low_start_subject(const Clause& full, Rng& rng) {
  if (full.action != Action::kStandUp) return std::nullopt;
  if (!chance(rng, 0.3)) return std::nullopt;
  static const std::vector<Subject> kKneeling = {{"A kneeling person", "his"},
                                                 {"A person on his knees", "his"},
                                                 {"A person down on his knees", "his"},
                                                 {"Someone kneeling", "his"},
                                                 {"A kneeling human", "its"},
                                                 {"A person on both knees", "their"},
                                                 {"A person sitting on his knees", "his"},
                                                 {"The kneeling person", "his"},
                                                 {"Kneeling person", "his"},
                                                 {"A person who is kneeling", "her"},
                                                 {"The person kneeled down", "his"}};
  static const std::vector<Subject> kLying = {{"A crawling person", "his"},
                                              {"A person on all fours", "his"},
                                              {"A person lying on the floor", "his"},
                                              {"Someone lying on the ground", "his"},
                                              {"A person lying face down", "his"},
                                              {"A person lying on his belly", "his"},
                                              {"The person lying on the floor", "his"}};
  static const std::vector<Subject> kSeated = {{"A sitting person", "his"},
                                               {"A seated person", "his"},
                                               {"A person sitting on a chair", "his"},
                                               {"Someone sitting on a chair", "her"},
                                               {"A person who is sitting", "their"},
                                               {"The sitting person", "his"},
                                               {"A seated human", "its"}};
  switch (full.manner) {
    case Manner::kKnees: return pick(rng, kKneeling);
    case Manner::kFloor: return pick(rng, kLying);
    default: return pick(rng, kSeated);
  }
}

}  // namespace

Description describe_meaning_kit_style(const Meaning& full, Rng& rng, ActionSet actions) {
  Subject subject = pick_kit_subject(rng);
  // "A person walks", "A person is walking", "A person walking", "Walking".
  const int style = std::discrete_distribution<int>({65, 20, 8, 7})(rng);
  const Form form = style == 0 ? Form::kThird : Form::kIng;
  const std::optional<Subject> low = low_start_subject(full.clauses[0], rng);
  if (low) subject = *low;
  // A fragment without its subject says nothing of where a stand up starts.
  const bool subjectless = style == 3 && !low;
  const std::string head = subjectless ? "" : style == 1 ? subject.text + " is" : subject.text;
  // Clause `c` in `clause_form`; the first clause's stand up of a low start in a word or two.
  const auto clause_phrase = [&](std::size_t c, Form clause_form) -> Phrase {
    if (c == 0 && low) {
      Clause stated;
      stated.action = Action::kStandUp;
      stated.manner = full.clauses[0].manner;
      return {join({in_form(pick(rng, Words{"stands up", "gets up", "rises"}), clause_form),
                    kit_rising_support(subject.his, rng)}),
              stated};
    }
    return phrase_in_meaning(full, c, clause_form, actions, rng, [&](const Clause& clause) {
      return kit_clause_phrase(clause, clause_form, subject.his, rng);
    });
  };
  Description description;
  std::string sentence;
  if (full.clauses.size() == 1) {
    const auto [phrase, stated] = clause_phrase(0, form);
    description.stated.clauses.push_back(stated);
    sentence = join({head, phrase});
  } else if (full.clauses.size() == 3) {
    std::vector<std::string> phrases;
    for (std::size_t c = 0; c < full.clauses.size(); ++c) {
      auto [phrase, stated] = clause_phrase(c, form);
      phrases.push_back(phrase);
      description.stated.clauses.push_back(stated);
    }
    sentence = join({head, three_in_order(phrases[0], phrases[1], phrases[2], rng)});
  } else {
    // How the two clauses are put in order; fragments only take the plain joins. A low start
    // keeps its subject first ("A kneeling person gets up and then walks forward").
    int order = style >= 2 ? uniform_int(rng, 0, 2) : uniform_int(rng, 0, 7);
    if (low && order == 6) order = 0;
    const Form first_form = order == 6 ? Form::kIng : form;
    const Form second_form = order == 5 ? Form::kIng : order == 6 ? Form::kThird : form;
    const auto [first, first_stated] = clause_phrase(0, first_form);
    const auto [second, second_stated] = clause_phrase(1, second_form);
    description.stated.clauses = {first_stated, second_stated};
    std::string lowered = subject.text;
    lowered[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(lowered[0])));
    switch (order) {
      case 0: sentence = join({head, first, "and then", second}); break;
      case 1: sentence = join({head, first + ",", "then", second}); break;
      case 2: sentence = join({head, first, "then", second}); break;
      case 3: sentence = join({head, "first", first, "and then", second}); break;
      case 4:
        sentence =
            join({head, first, pick(rng, Words{"and afterwards", "and after that"}), second});
        break;
      case 5: sentence = join({head, first, "before", second}); break;
      case 6: sentence = join({"after", first + ",", lowered, second}); break;
      default:
        sentence = join({head, first + ". " + pick(rng, Words{"Then", "After that", "Afterwards"}),
                         subject_pronoun(subject), style == 1 ? "is" : "", second});
        break;
    }
  }
  if (chance(rng, kLowerCaseStart)) {
    sentence[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(sentence[0])));
  } else {
    sentence = capitalised(sentence);
  }
  if (!chance(rng, kNoFullStop)) sentence += ".";
  if (chance(rng, kTypo)) sentence = with_typo(sentence, full, rng);
  description.sentence = sentence;
  return description;
}

}  // namespace jl2p
