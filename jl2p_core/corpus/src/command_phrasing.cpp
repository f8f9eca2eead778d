// Phrasing::kCommand: sentences as robot operators give commands. Each clause comes from the
// operator idioms below (about half), or from the KIT-ML-style and procedural templates put in
// the imperative; the sentence may be polite, and its clauses are put in order with "then",
// "after that", "followed by", "first ... then", "before you ...", "after ...ing".
// Every phrase records in its clause what its words state.
#include <string>
#include <vector>

#include "jl2p/corpus/synth.hpp"
#include "phrasing.hpp"

namespace jl2p {
namespace {

using namespace phrasing;
using Words = std::vector<std::string>;

constexpr double kIdiomShare = 0.5;  // clauses worded by the idioms here

std::string side_word(Side side) {
  return side == Side::kLeft ? "left" : "right";
}
std::string your_or_the(Rng& rng) {
  return pick(rng, Words{"your", "your", "the"});
}

std::string speed_words(Speed speed, Action action, Rng& rng) {
  switch (speed) {
    case Speed::kSlow:
      return pick(rng, Words{"slowly", "slowly", "at a slow pace", "nice and slow", "very slowly"});
    case Speed::kFast:
      return action == Action::kWalk
                 ? pick(rng, Words{"quickly", "fast", "briskly", "at a fast pace"})
                 : pick(rng, Words{"quickly", "fast", "as fast as you can", "at full speed"});
    case Speed::kNormal:
      return pick(rng, Words{"at a normal pace", "at a normal speed", "at your usual pace"});
    default: return "";
  }
}

std::string direction_words(Direction direction, Rng& rng) {
  switch (direction) {
    case Direction::kForward: return pick(rng, Words{"forward", "forward", "forwards", "ahead"});
    case Direction::kBackward: return pick(rng, Words{"back", "backward", "backwards"});
    case Direction::kLeft:
    case Direction::kRight: {
      const std::string side = direction == Direction::kLeft ? "left" : "right";
      return pick(rng, Words{"to the " + side, "to your " + side, "to the " + side + " side"});
    }
    case Direction::kInPlace: return pick(rng, Words{"in place", "on the spot"});
    default: return "";
  }
}

// "keep walking forward for ten seconds": the -ing form of a clause with a stated duration.
std::string keep_going(const std::string& ing, const Clause& full, Clause& stated, Rng& rng) {
  stated.duration_s = full.duration_s;
  return join({pick(rng, Words{"keep", "keep on", "continue"}), ing, "for",
               seconds_phrase(full.duration_s, rng)});
}

// The words of a locomotion command; direction and speed are empty when it leaves them unstated.
struct LocomotionWords {
  bool walk = false;
  bool in_place = false;
  std::string verb;  // "walk", "go", "move", "step", "march", "jog", "run"
  std::string ing;   // "walking", "jogging", "running"
  std::string direction;
  std::string speed;
};

// A command stating the count: "take four steps forward", "back up 3 steps", "march in place
// five times".
Phrase counted_steps(const Clause& full, const LocomotionWords& words, Clause& stated, Rng& rng) {
  stated.count = full.count;
  const std::string n = number_word(full.count, rng);
  const std::string steps = full.count == 1 ? "step" : "steps";
  if (words.in_place)
    return {join({pick(rng, Words{"step", "march", words.verb}), words.direction,
                  times_phrase(full.count, rng), words.speed}),
            stated};
  if (words.walk && full.direction == Direction::kBackward && chance(rng, 0.3))
    return {join({"back up", n, steps, words.speed}), stated};
  switch (uniform_int(rng, 0, 2)) {
    case 0:
      if (words.walk) return {join({"take", n, steps, words.direction, words.speed}), stated};
      return {join({words.verb, n, steps, words.direction, words.speed}), stated};
    case 1: return {join({words.verb, words.direction, n, steps, words.speed}), stated};
    default: return {join({words.verb, n, steps, words.direction, words.speed}), stated};
  }
}

// The words of a command stating neither count nor duration: "march on the spot", "back up",
// "sidestep to the left", "start jogging", "sprint forward", "slowly walk ahead", ...
std::string uncounted_locomotion(const Clause& full, const LocomotionWords& words, Clause& stated,
                                 Rng& rng) {
  std::string phrase;
  if (words.walk && words.in_place && chance(rng, 0.5)) {
    phrase = join({pick(rng, Words{"march", "step"}), words.direction, words.speed});
  } else if (words.walk && full.direction == Direction::kBackward && chance(rng, 0.35)) {
    phrase = join({pick(rng, Words{"back up", "step back", "go back", "move back"}), words.speed});
    stated.direction = Direction::kBackward;
  } else if (words.walk && stated.direction != Direction::kNone && !words.in_place &&
             full.direction != Direction::kForward && chance(rng, 0.25)) {
    phrase = join({full.direction == Direction::kBackward ? "step" : "sidestep", words.direction,
                   words.speed});
  } else if (!words.walk && stated.direction == Direction::kNone && chance(rng, 0.4)) {
    phrase =
        join({pick(rng, Words{"start " + words.ing, "go " + words.ing, "do some " + words.ing}),
              words.speed});
  } else if (full.action == Action::kRun && full.speed == Speed::kFast && chance(rng, 0.3)) {
    stated.speed = Speed::kFast;
    phrase = join({"sprint", words.direction});
  } else if (!words.speed.empty() && words.speed.ends_with("ly") && chance(rng, 0.3)) {
    phrase = join({words.verb, words.speed, words.direction});
  } else {
    phrase = join({words.verb, words.direction, words.speed});
  }
  return phrase;
}

Phrase locomotion(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = full.action;
  LocomotionWords words;
  words.walk = full.action == Action::kWalk;
  words.in_place = full.direction == Direction::kInPlace;
  words.verb = words.walk ? (words.in_place ? pick(rng, Words{"walk", "step", "march"})
                                            : pick(rng, Words{"walk", "walk", "go", "move"}))
               : full.action == Action::kJog ? "jog"
                                             : "run";
  words.ing = words.walk ? "walking" : full.action == Action::kJog ? "jogging" : "running";
  if (full.direction != Direction::kForward || chance(rng, 0.75)) {
    stated.direction = full.direction;
    words.direction = direction_words(full.direction, rng);
  }
  if (full.speed != Speed::kNormal ? chance(rng, 0.8) : chance(rng, 0.1)) {
    stated.speed = full.speed;
    words.speed = speed_words(full.speed, full.action, rng);
  }
  if (full.count > 0 && chance(rng, 0.55)) return counted_steps(full, words, stated, rng);
  if (full.duration_s > 0 && chance(rng, 0.35))
    return {keep_going(join({words.ing, words.direction, words.speed}), full, stated, rng), stated};
  const std::string phrase = uncounted_locomotion(full, words, stated, rng);
  Phrase result{phrase, stated};
  add_duration(result, full, rng);
  return result;
}

Phrase turn(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kTurn;
  const std::string side = full.direction == Direction::kLeft ? "left" : "right";
  if (full.angle_deg == 180 && chance(rng, 0.45)) {
    stated.angle_deg = 180;
    if (chance(rng, 0.3)) {
      stated.direction = full.direction;
      return {pick(rng, Words{"turn around to the " + side, "turn around to your " + side,
                              "do a half turn to the " + side}),
              stated};
    }
    return {pick(rng, Words{"turn around", "turn all the way around", "do a half turn",
                            "turn 180 degrees", "spin around", "turn back"}),
            stated};
  }
  stated.direction = full.direction;
  const bool say_angle = chance(rng, 0.5);
  if (say_angle) stated.angle_deg = full.angle_deg;
  const std::string angle =
      !say_angle ? ""
      : full.angle_deg == 90
          ? pick(rng, Words{"90 degrees", "ninety degrees", "by 90 degrees"})
          : pick(rng, Words{"180 degrees", "one hundred and eighty degrees", "by 180 degrees"});
  if (say_angle && full.angle_deg == 90 && chance(rng, 0.3))
    return {pick(rng, Words{"make a quarter turn to the " + side,
                            "do a quarter turn to the " + side, "turn a quarter to your " + side}),
            stated};
  const std::string where = pick(rng, Words{side, side, "to the " + side, "to your " + side});
  const std::string verb = pick(rng, Words{"turn", "turn", "turn", "rotate"});
  return {chance(rng, 0.5) ? join({verb, angle, where}) : join({verb, where, angle}), stated};
}

Phrase circle(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kCircle;
  stated.rotation = full.rotation;
  const std::string way = full.rotation == Rotation::kClockwise
                              ? pick(rng, Words{"clockwise", "to the right", "to your right"})
                              : pick(rng, Words{"counterclockwise", "anticlockwise",
                                                "counter clockwise", "to the left"});
  std::string part;
  if (full.angle_deg != 360 || chance(rng, 0.5)) {
    stated.angle_deg = full.angle_deg;
    part = full.angle_deg == 90    ? "a quarter circle"
           : full.angle_deg == 180 ? pick(rng, Words{"a half circle", "a semicircle"})
                                   : pick(rng, Words{"a full circle", "a complete circle"});
    return {join({pick(rng, Words{"walk", "make", "do"}), part, way}), stated};
  }
  return {join({pick(rng, Words{"walk in a circle", "go around in a circle",
                                "walk around in a circle", "walk in a circle once"}),
                way}),
          stated};
}

Phrase jump(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kJump;
  std::string where;
  if (full.direction == Direction::kForward) {
    stated.direction = Direction::kForward;
    where = pick(rng, Words{"forward", "forwards", "ahead"});
  } else if (chance(rng, 0.6)) {
    stated.direction = Direction::kInPlace;
    where = pick(rng, Words{"in place", "on the spot", "up and down", "straight up"});
  }
  if (chance(rng, 0.6)) {
    stated.count = full.count;
    if (chance(rng, 0.3))
      return {join({pick(rng, Words{"do", "make"}), number_word(full.count, rng),
                    full.count == 1 ? "jump" : "jumps", where}),
              stated};
    return {join({"jump", where, times_phrase(full.count, rng)}), stated};
  }
  return {join({pick(rng, Words{"jump", "jump", "leap"}), where}), stated};
}

Phrase hop(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kHop;
  std::string leg = "on one " + pick(rng, Words{"leg", "foot"});
  if (chance(rng, 0.85)) {
    stated.side = full.side;
    leg = "on " + your_or_the(rng) + " " + side_word(full.side) + " " +
          pick(rng, Words{"leg", "foot"});
  }
  if (chance(rng, 0.5)) {
    stated.count = full.count;
    if (chance(rng, 0.5)) return {join({"hop", times_phrase(full.count, rng), leg}), stated};
    return {join({"hop", leg, times_phrase(full.count, rng)}), stated};
  }
  return {join({"hop", leg}), stated};
}

Phrase wave(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kWave;
  std::string hand;
  if (chance(rng, 0.8)) {
    stated.side = full.side;
    if (full.side == Side::kBoth) {
      hand = pick(rng, Words{"both hands", "with both hands", "with both arms", "both arms"});
    } else {
      const std::string s = side_word(full.side);
      hand = pick(rng, Words{"your " + s + " hand", "with your " + s + " hand",
                             "with your " + s + " arm", "the " + s + " hand"});
    }
  } else {
    hand = pick(rng, Words{"", "your hand", "hello", "goodbye", "at me", "to me"});
  }
  std::string count;
  if (full.count > 0 && chance(rng, 0.4)) {
    stated.count = full.count;
    count = times_phrase(full.count, rng);
  }
  if (chance(rng, 0.2)) {
    Phrase phrase{join({"give", count.empty() ? "a wave" : number_word(full.count, rng) + " waves",
                        hand.starts_with("with") || hand.empty() ? hand : ""}),
                  stated};
    if (!hand.starts_with("with")) phrase.second.side = Side::kNone;
    add_duration(phrase, full, rng);
    return phrase;
  }
  if (full.duration_s > 0 && count.empty() && chance(rng, 0.3))
    return {keep_going(join({"waving", hand}), full, stated, rng), stated};
  Phrase phrase{chance(rng, 0.5) ? join({"wave", hand, count}) : join({"wave", count, hand}),
                stated};
  add_duration(phrase, full, rng);
  return phrase;
}

Phrase raise_arms(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kRaiseArms;
  stated.side = full.side;
  std::string phrase;
  if (full.side == Side::kBoth) {
    phrase = pick(rng, Words{"raise your arms", "raise both arms", "raise both hands",
                             "lift both arms", "put your hands up", "put both hands up", "hands up",
                             "arms up", "raise your arms above your head",
                             "lift your hands over your head", "put your arms up in the air"});
  } else {
    const std::string s = side_word(full.side);
    const std::string limb = pick(rng, Words{"arm", "hand"});
    phrase = pick(
        rng, Words{"raise your " + s + " " + limb, "lift your " + s + " " + limb,
                   "put your " + s + " hand up", "raise the " + s + " arm",
                   "raise your " + s + " arm above your head", "lift your " + s + " hand up high"});
  }
  Phrase result{phrase, stated};
  if (full.duration_s > 0 && chance(rng, 0.4)) {
    result.first += " and hold " + std::string(full.side == Side::kBoth ? "them" : "it") +
                    " there for " + seconds_phrase(full.duration_s, rng);
    result.second.duration_s = full.duration_s;
    return result;
  }
  add_duration(result, full, rng);
  return result;
}

Phrase kick(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kKick;
  std::string limb;
  if (chance(rng, 0.85)) {
    stated.side = full.side;
    limb = "with " + your_or_the(rng) + " " + side_word(full.side) + " " +
           pick(rng, Words{"foot", "leg"});
  }
  if (!limb.empty() && chance(rng, 0.2))
    return {"kick your " + side_word(full.side) + " leg forward", stated};
  return {
      join({pick(rng, Words{"kick", "kick", "do a kick", "give a kick", "kick forward"}), limb}),
      stated};
}

// Squat, kneel, bow and stand: fixed phrases, a held duration when there is one.
Phrase posture(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = full.action;
  Words phrases;
  Words timed;  // phrases a duration follows ("for five seconds")
  switch (full.action) {
    case Action::kSquat:
      phrases = {"squat",          "squat down",  "do a squat",
                 "crouch",         "crouch down", "get down into a squat",
                 "go into a squat"};
      timed = {"squat", "stay in a squat", "hold a squat", "crouch down"};
      break;
    case Action::kKneel:
      phrases = {"kneel",
                 "kneel down",
                 "get down on one knee",
                 "go down on one knee",
                 "kneel on the floor",
                 "take a knee"};
      timed = {"kneel", "kneel down", "stay on one knee"};
      break;
    case Action::kBow:
      phrases = {"bow",      "take a bow", "make a bow", "bow down",
                 "do a bow", "give a bow", "bow forward"};
      timed = {"bow", "hold a bow", "bow down"};
      break;
    default:
      phrases = {"stand still",
                 "stand where you are",
                 "stay still",
                 "stay where you are",
                 "stay put",
                 "don't move",
                 "do not move",
                 "hold still",
                 "hold your position",
                 "wait",
                 "pause",
                 "stop",
                 "freeze",
                 "remain standing",
                 "stand and wait"};
      timed = {"wait",       "stand still",        "pause",           "hold still",
               "stay still", "stay where you are", "remain standing", "do nothing"};
      break;
  }
  if (full.duration_s > 0 && chance(rng, 0.96)) {
    stated.duration_s = full.duration_s;
    return {join({pick(rng, timed), "for", seconds_phrase(full.duration_s, rng)}), stated};
  }
  return {pick(rng, phrases), stated};
}

// ---- the arm, trunk and head actions ----

// Where to point, reach, stretch or look: "to your left", "up at the ceiling", "at the floor".
std::string command_where(Action action, Direction direction, Rng& rng) {
  const bool reach = action == Action::kReach;
  switch (direction) {
    case Direction::kForward:
      return reach ? pick(rng, Words{"forward", "out in front of you", "straight ahead"})
                   : pick(rng, Words{"forward", "straight ahead", "ahead", "in front of you"});
    case Direction::kLeft:
    case Direction::kRight: {
      const std::string side = direction == Direction::kLeft ? "left" : "right";
      return pick(rng, Words{"to your " + side, "to the " + side, side, "to your " + side + " side",
                             action == Action::kLook ? "over to the " + side : side});
    }
    case Direction::kUp:
      if (action == Action::kStretch)
        return pick(rng, Words{"up", "up high", "above your head", "over your head"});
      if (reach)
        return pick(rng, Words{"up", "up high", "for the ceiling", "up as high as you can"});
      return pick(rng, Words{"up", "upwards", "up at the ceiling",
                             action == Action::kLook ? "up at the sky" : "at the ceiling"});
    case Direction::kDown:
      if (reach) return pick(rng, Words{"down", "down to the floor", "down towards the ground"});
      return pick(rng, Words{"down", "at the floor", "down at the floor", "at the ground",
                             action == Action::kLook ? "down at your feet" : "down"});
    case Direction::kOut:
      return pick(rng, Words{"out to the sides", "out to your sides", "out wide", "out sideways"});
    default: return "";
  }
}

// The direction or hand said (recorded) or left unsaid (""): "with your right hand".
std::string command_stated_where(const Clause& full, double share, Rng& rng, Clause& stated) {
  return said_direction(full, share, rng, stated,
                        [&] { return command_where(full.action, full.direction, rng); });
}
std::string command_stated_hand(const Clause& full, double share, Rng& rng, Clause& stated,
                                const Words& limbs = {"hand", "hand", "arm"}) {
  return said_side(full, share, rng, stated, [&] {
    return with_hand(full.side, {"your", "your", "the"}, limbs, rng);
  });
}

Phrase point(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kPoint;
  const std::string where = command_stated_where(full, 0.7, rng, stated);
  const std::string hand = command_stated_hand(full, 0.6, rng, stated);
  if (where.empty()) return {join({"point", pick(rng, Words{"", "at something"}), hand}), stated};
  if (!hand.empty() && chance(rng, 0.25))
    return {join({"use your", side_word(full.side), "hand to point", where}), stated};
  return {chance(rng, 0.6) ? join({"point", where, hand}) : join({"point", hand, where}), stated};
}

Phrase reach(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kReach;
  std::string where = command_stated_where(full, 0.85, rng, stated);
  if (where.empty()) where = pick(rng, Words{"", "for something"});
  const std::string hand = command_stated_hand(full, 0.6, rng, stated);
  // The hand first only before a phrase ("with your left hand down to the floor").
  if (where.find(' ') != std::string::npos && chance(rng, 0.4))
    return {join({"reach", hand, where}), stated};
  return {join({"reach", where, hand}), stated};
}

// Pick up and lift: "pick up the box from the floor", "lift it off the table with both hands".
Phrase take_up(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = full.action;
  std::string from;
  if (chance(rng, 0.8)) {
    stated.manner = full.manner;
    from = full.manner == Manner::kFloor ? pick(rng, Words{"from the floor", "off the floor",
                                                           "from the ground", "off the ground"})
                                         : pick(rng, Words{"from the table", "off the table"});
  }
  if (full.action == Action::kLift) {
    const std::string thing = pick(rng, Words{"the box", "it", "that box", "the crate"});
    const std::string hands = pick(rng, Words{"", "", "with both hands"});
    if (chance(rng, 0.25)) return {join({"lift", thing, "up", from, "and put it back"}), stated};
    return {join({"lift", thing, from, hands}), stated};
  }
  if (chance(rng, 0.5))
    return {join({pick(rng, Words{"pick up", "pick up", "grab"}),
                  pick(rng, Words{"the box", "the cup", "the object", "something"}), from}),
            stated};
  return {join({"pick", pick(rng, Words{"it", "that", "the box"}), "up", from}), stated};
}

Phrase wipe(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kWipe;
  std::string pattern;
  if (chance(rng, 0.7)) {
    stated.manner = full.manner;
    pattern = full.manner == Manner::kCircles
                  ? pick(rng, Words{"in circles", "in small circles", "in a circular motion"})
                  : pick(rng, Words{"back and forth", "from side to side", "side to side"});
  }
  const std::string times = said_times(full, 0.45, rng, stated);
  const std::string hand = command_stated_hand(full, 0.6, rng, stated);
  const std::string surface = pick(rng, Words{"the table", "the table", "the surface", ""});
  if (full.duration_s > 0 && times.empty() && chance(rng, 0.3))
    return {keep_going(join({"wiping", surface, pattern, hand}), full, stated, rng), stated};
  const std::string verb = surface.empty() ? "wipe" : pick(rng, Words{"wipe", "wipe", "clean"});
  Phrase phrase{chance(rng, 0.5) ? join({verb, surface, pattern, times, hand})
                                 : join({verb, surface, hand, pattern, times}),
                stated};
  add_duration(phrase, full, rng);
  return phrase;
}

Phrase throwing(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kThrow;
  std::string style;
  if (chance(rng, 0.7)) {
    stated.manner = full.manner;
    style = full.manner == Manner::kOverarm ? pick(rng, Words{"overarm", "overarm", "overhand"})
                                            : pick(rng, Words{"underarm", "underarm", "underhand"});
  }
  const std::string hand = command_stated_hand(full, 0.7, rng, stated);
  if (!style.empty() && chance(rng, 0.2)) return {join({"do an", style, "throw", hand}), stated};
  const std::string verb =
      full.manner == Manner::kUnderarm && !style.empty() && chance(rng, 0.3) ? "toss" : "throw";
  const std::string thing = pick(rng, Words{"the ball", "it", "the ball", "something", ""});
  return {chance(rng, 0.5) ? join({verb, thing, style, hand}) : join({verb, thing, hand, style}),
          stated};
}

Phrase punch(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kPunch;
  std::string hand = command_stated_hand(full, 0.7, rng, stated, {"fist", "fist", "hand"});
  if (full.count > 0 && chance(rng, 0.2)) {
    stated.count = full.count;
    return {
        join({"throw", number_word(full.count, rng), full.count == 1 ? "punch" : "punches", hand}),
        stated};
  }
  const std::string times = said_times(full, 0.5, rng, stated);
  if (times.empty() && full.count == 1 && chance(rng, 0.3)) {
    stated.count = 1;  // "a punch" says one
    return {join({"throw a punch", hand}), stated};
  }
  const std::string verb = pick(rng, Words{"punch", "punch", "punch forward", "punch the air"});
  return {chance(rng, 0.5) ? join({verb, times, hand}) : join({verb, hand, times}), stated};
}

Phrase clap(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kClap;
  if (full.count > 1 && chance(rng, 0.15)) {
    stated.count = full.count;
    return {join({"give me", number_word(full.count, rng), "claps"}), stated};
  }
  const std::string times = said_times(full, 0.6, rng, stated);
  return {join({"clap", pick(rng, Words{"", "your hands"}), times}), stated};
}

Phrase stretch(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kStretch;
  const std::string where = command_stated_where(full, 0.85, rng, stated);
  Phrase phrase;
  if (where.empty()) {
    phrase = {pick(rng, Words{"stretch", "do a stretch", "stretch your arms"}), stated};
  } else if (full.direction == Direction::kOut && chance(rng, 0.25)) {
    phrase = {join({"spread your arms", where}), stated};
  } else {
    phrase = {join({"stretch", pick(rng, Words{"", "your arms", "both arms"}), where}), stated};
  }
  if (full.duration_s > 0 && chance(rng, 0.35)) {
    phrase.first += " and hold it for " + seconds_phrase(full.duration_s, rng);
    phrase.second.duration_s = full.duration_s;
  }
  add_duration(phrase, full, rng);
  return phrase;
}

// Bend and sit: a phrase, and the duration when there is one ("and hold it for 3 seconds").
Phrase bend_or_sit(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = full.action;
  const bool bend = full.action == Action::kBend;
  Phrase phrase{bend
                    ? pick(rng, Words{"bend forward", "bend over", "bend down",
                                      "bend forward at the waist", "bend down and touch your toes"})
                    : pick(rng, Words{"sit down", "sit down", "sit", "take a seat", "have a seat",
                                      "sit down on the chair", "sit on the chair"}),
                stated};
  if (full.duration_s > 0 && chance(rng, 0.35)) {
    phrase.first += (bend ? pick(rng, Words{" and hold it", " and stay there"})
                          : pick(rng, Words{" and stay there", " and stay seated"})) +
                    " for " + seconds_phrase(full.duration_s, rng);
    phrase.second.duration_s = full.duration_s;
  }
  add_duration(phrase, full, rng);
  return phrase;
}

Phrase stand_up(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kStandUp;
  if (full.manner == Manner::kKnees) {
    stated.manner = Manner::kKnees;
    return {pick(rng, Words{"get up off your knees", "stand up from kneeling",
                            "get up from your knees", "stand up from your knees",
                            "rise from your knees", "stand up from a kneeling position"}),
            stated};
  }
  if (full.manner == Manner::kFloor) {
    stated.manner = Manner::kFloor;
    return {pick(rng, Words{"get up off the floor", "get up from the ground",
                            "stand up from lying on the floor",
                            "get up from lying down on the floor", "stand up from the floor"}),
            stated};
  }
  return {pick(rng, Words{"stand up", "stand up", "get up", "stand back up",
                          "get up from the chair", "stand up from the chair", "get on your feet"}),
          stated};
}

Phrase nod(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kNod;
  const std::string times = said_times(full, 0.6, rng, stated);
  if (times.empty() && full.count == 1 && chance(rng, 0.3)) {
    stated.count = 1;  // "a nod" says one
    return {"give me a nod", stated};
  }
  if (times.empty() && chance(rng, 0.15)) return {"nod yes", stated};
  return {join({"nod", pick(rng, Words{"", "", "your head"}), times}), stated};
}

Phrase look(const Clause& full, Rng& rng) {
  Clause stated;
  stated.action = Action::kLook;
  stated.direction = full.direction;
  const std::string where = command_where(Action::kLook, full.direction, rng);
  const bool sideways = full.direction == Direction::kLeft || full.direction == Direction::kRight;
  if (sideways && chance(rng, 0.15)) return {join({"glance", where}), stated};
  return {join({"look", where}), stated};
}

Phrase idiom(const Clause& full, Rng& rng) {
  switch (full.action) {
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun: return locomotion(full, rng);
    case Action::kTurn: return turn(full, rng);
    case Action::kCircle: return circle(full, rng);
    case Action::kJump: return jump(full, rng);
    case Action::kHop: return hop(full, rng);
    case Action::kWave: return wave(full, rng);
    case Action::kRaiseArms: return raise_arms(full, rng);
    case Action::kKick: return kick(full, rng);
    case Action::kPoint: return point(full, rng);
    case Action::kReach: return reach(full, rng);
    case Action::kPickUp:
    case Action::kLift: return take_up(full, rng);
    case Action::kWipe: return wipe(full, rng);
    case Action::kThrow: return throwing(full, rng);
    case Action::kPunch: return punch(full, rng);
    case Action::kClap: return clap(full, rng);
    case Action::kStretch: return stretch(full, rng);
    case Action::kBend:
    case Action::kSit: return bend_or_sit(full, rng);
    case Action::kStandUp: return stand_up(full, rng);
    case Action::kNod: return nod(full, rng);
    case Action::kLook: return look(full, rng);
    default: return posture(full, rng);  // squat, kneel, bow, stand
  }
}

// One clause as a command, in `form` (the imperative, or -ing after "followed by").
Phrase command_clause(const Clause& full, Form form, Rng& rng) {
  if (form == Form::kImperative && chance(rng, kIdiomShare)) return idiom(full, rng);
  return kit_clause_phrase(full, form, "your", rng);
}

// "please walk forward", "could you walk forward", ...
std::string politely(const std::string& command, Rng& rng) {
  switch (std::discrete_distribution<int>({55, 12, 5, 8, 6, 3, 3, 3, 3, 2})(rng)) {
    case 0: return command;
    case 1: return "please " + command;
    case 2: return command + ", please";
    case 3: return pick(rng, Words{"could you ", "can you ", "would you "}) + command;
    case 4: return "now " + command;
    case 5: return "I want you to " + command;
    case 6: return "I would like you to " + command;
    case 7: return "go ahead and " + command;
    case 8: return pick(rng, Words{"okay, ", "ok, ", "robot, "}) + command;
    default: return "please could you " + command;
  }
}

// Clause `c` of `full` as a command in `form`, as its meaning needs (phrase_in_meaning).
Phrase command_in_meaning(const Meaning& full, std::size_t c, Form form, ActionSet actions,
                          Rng& rng) {
  return phrase_in_meaning(full, c, form, actions, rng,
                           [&](const Clause& clause) { return command_clause(clause, form, rng); });
}

std::string two_in_order(const Meaning& full, ActionSet actions, Description& description,
                         Rng& rng) {
  const int order = std::discrete_distribution<int>({22, 14, 10, 8, 8, 7, 7, 6, 6, 6, 6})(rng);
  // Which clause is worded in -ing ("followed by waving", "before turning", "after waving").
  const Form first_form = order == 9 ? Form::kIng : Form::kImperative;
  const Form second_form = order == 6 || order == 7 ? Form::kIng : Form::kImperative;
  const auto [a, a_stated] = command_in_meaning(full, 0, first_form, actions, rng);
  const auto [b, b_stated] = command_in_meaning(full, 1, second_form, actions, rng);
  description.stated.clauses = {a_stated, b_stated};
  switch (order) {
    case 0: return politely(a, rng) + pick(rng, Words{", then ", " then ", ", and then "}) + b;
    case 1: return politely(a, rng) + " and then " + b;
    case 2: return politely(a, rng) + " and " + b;
    case 3:
      return politely(a, rng) + pick(rng, Words{", after that ", ". After that, ", ". Then "}) + b;
    case 4:
      return pick(rng, Words{"first ", "first, "}) + a + pick(rng, Words{", then ", " and then "}) +
             b;
    case 5: return "before you " + b + ", " + a;
    case 6: return politely(a, rng) + pick(rng, Words{", followed by ", " followed by "}) + b;
    case 7: return politely(a, rng) + " before " + b;
    case 8: return "after you " + a + ", " + b;
    case 9: return "after " + a + ", " + b;
    default: return politely(a, rng) + pick(rng, Words{", next ", ". Next, ", ", and next "}) + b;
  }
}

}  // namespace

Description describe_meaning_as_command(const Meaning& full, Rng& rng, ActionSet actions) {
  Description description;
  std::string sentence;
  if (full.clauses.size() == 1) {
    const auto [phrase, stated] = command_in_meaning(full, 0, Form::kImperative, actions, rng);
    description.stated.clauses = {stated};
    sentence = politely(phrase, rng);
  } else if (full.clauses.size() == 2) {
    sentence = two_in_order(full, actions, description, rng);
  } else {
    std::vector<std::string> phrases;
    for (std::size_t c = 0; c < full.clauses.size(); ++c) {
      const auto [phrase, stated] = command_in_meaning(full, c, Form::kImperative, actions, rng);
      phrases.push_back(phrase);
      description.stated.clauses.push_back(stated);
    }
    sentence = politely(three_in_order(phrases[0], phrases[1], phrases[2], rng), rng);
  }
  if (chance(rng, 0.6)) sentence = capitalised(sentence);
  const int ending = std::discrete_distribution<int>({50, 40, 10})(rng);
  if (ending == 0) sentence += ".";
  if (ending == 2) sentence += "!";
  if (sentence.starts_with("could you ") || sentence.starts_with("Could you ") ||
      sentence.starts_with("can you ") || sentence.starts_with("Can you ")) {
    if (ending == 0) sentence.back() = '?';
  }
  description.sentence = sentence;
  return description;
}

}  // namespace jl2p
