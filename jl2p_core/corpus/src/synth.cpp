#include "jl2p/corpus/synth.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <vector>

#include "jl2p/checker/checker.hpp"
#include "jl2p/util/csv.hpp"
#include "phrasing.hpp"

namespace jl2p {
namespace phrasing {

namespace {

struct VerbForms {
  std::string ing, base;
};

// The -ing and base forms of every verb the templates use, by its third-person form.
const std::map<std::string, VerbForms>& verb_forms() {
  static const std::map<std::string, VerbForms> forms = {
      {"bends", {"bending", "bend"}},
      {"bows", {"bowing", "bow"}},
      {"comes", {"coming", "come"}},
      {"crouches", {"crouching", "crouch"}},
      {"does", {"doing", "do"}},
      {"gets", {"getting", "get"}},
      {"goes", {"going", "go"}},
      {"hops", {"hopping", "hop"}},
      {"jogs", {"jogging", "jog"}},
      {"jumps", {"jumping", "jump"}},
      {"kicks", {"kicking", "kick"}},
      {"kneels", {"kneeling", "kneel"}},
      {"leaps", {"leaping", "leap"}},
      {"lifts", {"lifting", "lift"}},
      {"makes", {"making", "make"}},
      {"moves", {"moving", "move"}},
      {"performs", {"performing", "perform"}},
      {"puts", {"putting", "put"}},
      {"raises", {"raising", "raise"}},
      {"remains", {"remaining", "remain"}},
      {"rotates", {"rotating", "rotate"}},
      {"runs", {"running", "run"}},
      {"side-steps", {"side-stepping", "side-step"}},
      {"sprints", {"sprinting", "sprint"}},
      {"squats", {"squatting", "squat"}},
      {"stands", {"standing", "stand"}},
      {"steps", {"stepping", "step"}},
      {"straightens", {"straightening", "straighten"}},
      {"stretches", {"stretching", "stretch"}},
      {"strolls", {"strolling", "stroll"}},
      {"takes", {"taking", "take"}},
      {"trots", {"trotting", "trot"}},
      {"turns", {"turning", "turn"}},
      {"walks", {"walking", "walk"}},
      {"waves", {"waving", "wave"}}};
  return forms;
}

}  // namespace

std::string in_form(const std::string& third, Form form) {
  if (form == Form::kThird) return third;
  std::vector<std::string> words;
  for (std::size_t start = 0; start < third.size();) {
    const std::size_t end = std::min(third.find(' ', start), third.size());
    words.push_back(third.substr(start, end - start));
    start = end + 1;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    const auto adverb = [](const std::string& word) {
      return word.size() > 2 && word.ends_with("ly");
    };
    const bool verb_position = i == 0 || words[i - 1] == "and" || adverb(words[i - 1]);
    if (!verb_position) continue;
    const auto found = verb_forms().find(words[i]);
    if (found != verb_forms().end()) {
      words[i] = form == Form::kIng ? found->second.ing : found->second.base;
    } else if (i == 0 && !adverb(words[i])) {
      throw std::logic_error("phrasing: no " + std::string(form == Form::kIng ? "-ing" : "base") +
                             " form of '" + words[i] + "' in '" + third + "'");
    }
  }
  return join(words);
}

std::string number_word(int n, Rng& rng) {
  static const std::array<const char*, 11> kWords = {
      "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"};
  if (n >= 0 && n <= 10 && chance(rng, 0.5)) return kWords[static_cast<std::size_t>(n)];
  return std::to_string(n);
}

std::string times_phrase(int n, Rng& rng) {
  if (n == 1) return "once";
  if (n == 2 && chance(rng, 0.5)) return "twice";
  return number_word(n, rng) + " times";
}

std::string seconds_phrase(double seconds, Rng& rng) {
  static const std::array<const char*, 21> kWords = {
      "zero",     "one",     "two",     "three",     "four",     "five",     "six",
      "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
      "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
  const double whole = std::floor(seconds);
  const bool half = seconds - whole == 0.5;
  std::string number;
  if (seconds == whole && whole <= 20 && chance(rng, 0.45)) {
    number = kWords[static_cast<std::size_t>(whole)];
  } else if (half && whole >= 1 && whole <= 10 && chance(rng, 0.3)) {
    number = std::string(kWords[static_cast<std::size_t>(whole)]) + " and a half";
  } else {
    number = format_number(seconds);
  }
  const bool one = seconds == 1;
  const std::string unit = pick(
      rng, one ? std::vector<std::string>{"second", "second", "sec", "s"}
               : std::vector<std::string>{"seconds", "seconds", "seconds", "secs", "s", "sec"});
  return number + " " + unit;
}

void add_duration(Phrase& phrase, const Clause& full, Rng& rng) {
  if (full.duration_s <= 0 || chance(rng, 0.04)) return;
  phrase.first += " for " + seconds_phrase(full.duration_s, rng);
  phrase.second.duration_s = full.duration_s;
}

std::string three_in_order(const std::string& a, const std::string& b, const std::string& c,
                           Rng& rng) {
  switch (uniform_int(rng, 0, 5)) {
    case 0: return a + ", " + b + " and then " + c;
    case 1: return a + ", then " + b + ", then " + c;
    case 2: return "first " + a + ", then " + b + ", and finally " + c;
    case 3: return a + ", " + b + ", and then " + c;
    case 4: return a + " and then " + b + ", after that " + c;
    default: return a + ", then " + b + " and " + c;
  }
}

std::string join(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& w : words) {
    if (w.empty()) continue;
    if (!text.empty()) text += ' ';
    text += w;
  }
  return text;
}

std::string subject_pronoun(const Subject& subject) {
  if (subject.his == "his") return "he";
  if (subject.his == "her") return "she";
  if (subject.his == "its") return "it";
  return "the person";
}

std::string capitalised(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z')
    text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text;
}

}  // namespace phrasing

namespace {

using namespace phrasing;

// An action drawn in rough shares of what KIT-ML's sentences describe (walking dominates).
Action sample_action(std::mt19937_64& rng) {
  static const std::vector<std::pair<Action, double>> kWeights = {
      {Action::kWalk, 28},     {Action::kJog, 7},  {Action::kRun, 6},   {Action::kTurn, 8},
      {Action::kCircle, 6},    {Action::kJump, 7}, {Action::kHop, 5},   {Action::kWave, 7},
      {Action::kRaiseArms, 5}, {Action::kKick, 6}, {Action::kSquat, 4}, {Action::kKneel, 3},
      {Action::kBow, 3},       {Action::kStand, 3}};
  std::vector<double> weights;
  for (const auto& [action, weight] : kWeights) weights.push_back(weight);
  return kWeights[std::discrete_distribution<std::size_t>(weights.begin(), weights.end())(rng)]
      .first;
}

// A random clause: an action, then the details it takes (direction, speed, count, side, angle).
Clause sample_clause(std::mt19937_64& rng) {
  Clause clause;
  clause.action = sample_action(rng);
  const auto speed = [&] {
    return pick(rng,
                std::vector<Speed>{Speed::kSlow, Speed::kNormal, Speed::kNormal, Speed::kFast});
  };
  const auto side = [&](bool both) {
    return both ? pick(rng, std::vector<Side>{Side::kLeft, Side::kRight, Side::kBoth})
                : pick(rng, std::vector<Side>{Side::kLeft, Side::kRight});
  };
  switch (clause.action) {
    case Action::kWalk:
      clause.direction = pick(
          rng, std::vector<Direction>{Direction::kForward, Direction::kForward, Direction::kForward,
                                      Direction::kBackward, Direction::kLeft, Direction::kRight});
      clause.speed = speed();
      clause.count = clause.direction == Direction::kLeft || clause.direction == Direction::kRight
                         ? 2 * uniform_int(rng, 1, 4)
                         : uniform_int(rng, 4, 8);
      break;
    case Action::kJog:
    case Action::kRun:
      clause.direction = chance(rng, 0.75) ? Direction::kForward : Direction::kBackward;
      clause.speed = clause.direction == Direction::kBackward
                         ? pick(rng, std::vector<Speed>{Speed::kSlow, Speed::kNormal})
                         : speed();
      clause.count = uniform_int(rng, 6, 12);
      break;
    case Action::kTurn:
      clause.direction = chance(rng, 0.5) ? Direction::kLeft : Direction::kRight;
      clause.angle_deg = chance(rng, 0.5) ? 90 : 180;
      break;
    case Action::kCircle:
      clause.rotation = chance(rng, 0.5) ? Rotation::kClockwise : Rotation::kCounterClockwise;
      clause.angle_deg = pick(rng, std::vector<double>{90, 180, 360, 360});
      break;
    case Action::kJump:
      clause.direction = chance(rng, 0.5) ? Direction::kInPlace : Direction::kForward;
      clause.count = uniform_int(rng, 1, 3);
      break;
    case Action::kHop:
      clause.side = side(false);
      clause.count = uniform_int(rng, 2, 5);
      break;
    case Action::kWave:
      clause.side = side(true);
      clause.count = uniform_int(rng, 2, 4);
      break;
    case Action::kRaiseArms: clause.side = side(true); break;
    case Action::kKick: clause.side = side(false); break;
    default: break;
  }
  return clause;
}

// ---- sentences ----

Subject pick_subject(std::mt19937_64& rng) {
  static const std::vector<Subject> kSubjects = {
      {"A person", "his"}, {"A person", "their"}, {"A person", "her"},  {"A man", "his"},
      {"A woman", "her"},  {"Someone", "his"},    {"Someone", "their"}, {"The person", "his"},
      {"A human", "his"},  {"A subject", "his"},  {"He", "his"},        {"She", "her"},
      {"The man", "his"},  {"The woman", "her"},  {"A figure", "its"},  {"The subject", "his"}};
  return pick(rng, kSubjects);
}

// Verb forms: {third person, -ing}.
struct Verb {
  std::string third, ing;
};
std::string verb(const Verb& v, Form form) {
  return form == Form::kIng ? v.ing : in_form(v.third, form);
}

std::string speed_word(Speed speed, Action action, std::mt19937_64& rng) {
  switch (speed) {
    case Speed::kSlow:
      return action == Action::kWalk
                 ? pick(rng,
                        std::vector<std::string>{"slowly", "slowly", "at a slow pace", "leisurely"})
                 : pick(rng, std::vector<std::string>{"slowly", "at a slow pace"});
    case Speed::kFast:
      return action == Action::kWalk
                 ? pick(rng, std::vector<std::string>{"quickly", "fast", "briskly",
                                                      "at a fast pace", "rapidly"})
                 : pick(rng,
                        std::vector<std::string>{"quickly", "fast", "at a fast pace", "rapidly"});
    case Speed::kNormal:
      return pick(rng, std::vector<std::string>{"at a normal pace", "at a moderate pace",
                                                "at a normal speed"});
    default: return "";
  }
}

std::string direction_words(Direction direction, const std::string& his, std::mt19937_64& rng) {
  switch (direction) {
    case Direction::kForward:
      return pick(rng, std::vector<std::string>{"forward", "forward", "forwards", "straight ahead",
                                                "ahead", "straight forward"});
    case Direction::kBackward:
      return pick(rng, std::vector<std::string>{"backward", "backward", "backwards", "in reverse"});
    case Direction::kLeft:
      return pick(rng,
                  std::vector<std::string>{"sideways to the left", "to the left sideways",
                                           "sideways to " + his + " left", "to the left side"});
    case Direction::kRight:
      return pick(rng,
                  std::vector<std::string>{"sideways to the right", "to the right sideways",
                                           "sideways to " + his + " right", "to the right side"});
    case Direction::kInPlace:
      return pick(rng, std::vector<std::string>{"in place", "on the spot", "in one place"});
    default: return "";
  }
}

std::string side_name_words(Side side, const std::string& his, std::mt19937_64& rng) {
  const std::string owner = chance(rng, 0.5) ? "the" : his;
  return owner + (side == Side::kLeft ? " left" : " right");
}

}  // namespace

namespace {

// The words of one clause of each action (procedural_clause_phrase); each records in `stated`
// what its words say.

// "walks forward slowly", "takes four steps to the left", "jogs backwards"
std::vector<std::string> locomotion_words(const Clause& full, Form form, const std::string& his,
                                          Rng& rng, Clause& stated) {
  std::vector<std::string> words;
  const bool sideways = full.direction == Direction::kLeft || full.direction == Direction::kRight;
  Verb v{"walks", "walking"};
  if (full.action == Action::kJog)
    v = pick(rng,
             std::vector<Verb>{{"jogs", "jogging"}, {"jogs", "jogging"}, {"trots", "trotting"}});
  if (full.action == Action::kRun) v = pick(rng, std::vector<Verb>{{"runs", "running"}});
  if (sideways && chance(rng, 0.35)) v = Verb{"side-steps", "side-stepping"};
  if (full.action == Action::kWalk && full.speed == Speed::kSlow && chance(rng, 0.2)) {
    v = Verb{"strolls", "strolling"};
    stated.speed = Speed::kSlow;
  }
  if (full.action == Action::kRun && full.speed == Speed::kFast && chance(rng, 0.3)) {
    v = Verb{"sprints", "sprinting"};
    stated.speed = Speed::kFast;
  }
  stated.direction = full.direction;
  const bool say_direction = full.direction != Direction::kForward || chance(rng, 0.8);
  if (!say_direction) stated.direction = Direction::kNone;
  std::string direction = say_direction ? direction_words(full.direction, his, rng) : "";
  if (v.third == "side-steps")
    direction = full.direction == Direction::kLeft ? "to the left" : "to the right";
  // Speed: always when not normal and no verb implies it; sometimes when normal.
  std::string speed;
  if (stated.speed == Speed::kNone &&
      (full.speed != Speed::kNormal ? chance(rng, 0.85) : chance(rng, 0.15))) {
    stated.speed = full.speed;
    speed = speed_word(full.speed, full.action, rng);
  }
  const bool say_count = chance(rng, 0.4) && full.count > 0;  // 0: a duration says it
  if (say_count) stated.count = full.count;
  const std::string count = say_count ? number_word(full.count, rng) + " steps" : "";
  if (say_count && chance(rng, 0.4) && full.action == Action::kWalk) {
    words = {in_form("takes", form), count, direction, speed};
    if (speed.empty()) stated.speed = Speed::kNone;  // a "strolls" it replaced is not said
  } else if (chance(rng, 0.3) && !speed.empty() && speed.find(' ') == std::string::npos) {
    words = {speed, verb(v, form), count, direction};
  } else if (chance(rng, 0.5)) {
    words = {verb(v, form), direction, count, speed};
  } else {
    words = {verb(v, form), count, direction, speed};
  }
  return words;
}

// "turns left", "rotates 90 degrees to the right", "turns around"
std::vector<std::string> turn_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                    Clause& stated) {
  std::vector<std::string> words;
  const Verb v = pick(
      rng, std::vector<Verb>{{"turns", "turning"}, {"turns", "turning"}, {"rotates", "rotating"}});
  const std::string dir = full.direction == Direction::kLeft ? "left" : "right";
  if (full.angle_deg == 180 && chance(rng, 0.5)) {
    stated.angle_deg = 180;
    words = {pick(
        rng, std::vector<std::string>{verb({"turns around", "turning around"}, form),
                                      verb({"turns back", "turning back"}, form),
                                      verb({"does a half turn", "doing a half turn"}, form),
                                      verb({"turns 180 degrees", "turning 180 degrees"}, form)})};
    return words;
  }
  stated.direction = full.direction;
  const bool say_angle = chance(rng, 0.6);
  if (say_angle) stated.angle_deg = full.angle_deg;
  const std::string angle =
      !say_angle ? ""
      : full.angle_deg == 90
          ? pick(rng, std::vector<std::string>{"90 degrees", "ninety degrees", "by 90 degrees"})
          : pick(rng, std::vector<std::string>{"180 degrees", "a hundred and eighty degrees",
                                               "by 180 degrees"});
  if (chance(rng, 0.2) && full.angle_deg == 90 && say_angle) {
    words = {in_form("makes", form), "a quarter turn to the", dir};
  } else {
    words = {verb(v, form), angle,
             pick(rng, std::vector<std::string>{dir, "to the " + dir, "to " + his + " " + dir})};
  }
  return words;
}

// "walks a half circle clockwise"
std::vector<std::string> circle_words(const Clause& full, Form form, Rng& rng, Clause& stated) {
  std::vector<std::string> words;
  stated.rotation = full.rotation;
  const bool say_part = full.angle_deg != 360 || chance(rng, 0.5);
  if (say_part) stated.angle_deg = full.angle_deg;
  const std::string part =
      full.angle_deg == 90    ? "a quarter circle"
      : full.angle_deg == 180 ? pick(rng, std::vector<std::string>{"a half circle", "a semicircle"})
      : say_part ? pick(rng, std::vector<std::string>{"a full circle", "a complete circle"})
                 : "in a circle";
  const std::string turning =
      full.rotation == Rotation::kClockwise
          ? pick(rng, std::vector<std::string>{"clockwise", "clockwise", "to the right"})
          : pick(rng, std::vector<std::string>{"counterclockwise", "counter-clockwise",
                                               "anticlockwise", "to the left"});
  words = {verb({"walks", "walking"}, form), part, turning};
  return words;
}

// "jumps forward twice", "leaps on the spot"
std::vector<std::string> jump_words(const Clause& full, Form form, Rng& rng, Clause& stated) {
  std::vector<std::string> words;
  const Verb v = pick(
      rng, std::vector<Verb>{{"jumps", "jumping"}, {"jumps", "jumping"}, {"leaps", "leaping"}});
  const bool say_count = chance(rng, 0.5) && full.count > 0;  // 0: a duration says it
  if (say_count) stated.count = full.count;
  std::string where;
  if (full.direction == Direction::kForward) {
    stated.direction = Direction::kForward;
    where = pick(rng, std::vector<std::string>{"forward", "forwards", "ahead"});
  } else if (chance(rng, 0.7)) {
    stated.direction = Direction::kInPlace;
    where = pick(rng, std::vector<std::string>{"in place", "on the spot", "up and down",
                                               "in the same spot"});
  }
  words = {verb(v, form), where, say_count ? times_phrase(full.count, rng) : ""};
  return words;
}

// "hops on his left leg three times"
std::vector<std::string> hop_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                   Clause& stated) {
  std::vector<std::string> words;
  const bool say_side = chance(rng, 0.85);
  if (say_side) stated.side = full.side;
  const bool say_count = chance(rng, 0.4) && full.count > 0;  // 0: a duration says it
  if (say_count) stated.count = full.count;
  const std::string leg = say_side ? "on " + side_name_words(full.side, his, rng) + " " +
                                         pick(rng, std::vector<std::string>{"leg", "foot"})
                                   : "on one " + pick(rng, std::vector<std::string>{"leg", "foot"});
  words = {verb(pick(rng, std::vector<Verb>{{"hops", "hopping"}, {"jumps", "jumping"}}), form), leg,
           say_count ? times_phrase(full.count, rng) : ""};
  return words;
}

// "waves with the right hand", "waves goodbye"
std::vector<std::string> wave_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                    Clause& stated) {
  std::vector<std::string> words;
  const bool say_side = chance(rng, 0.85);
  if (say_side) stated.side = full.side;
  const bool say_count = chance(rng, 0.25) && full.count > 0;  // 0: a duration says it
  if (say_count) stated.count = full.count;
  std::string hand;
  if (say_side) {
    hand =
        full.side == Side::kBoth
            ? pick(rng, std::vector<std::string>{"with both hands", "with both arms", "both hands"})
            : pick(rng, std::vector<std::string>{
                            "with " + side_name_words(full.side, his, rng) + " hand",
                            side_name_words(full.side, his, rng) + " hand",
                            "with " + side_name_words(full.side, his, rng) + " arm"});
  } else {
    hand = pick(rng, std::vector<std::string>{"", "hello", "goodbye"});
  }
  words = {verb({"waves", "waving"}, form), hand, say_count ? times_phrase(full.count, rng) : ""};
  return words;
}

// "raises both arms above his head"
std::vector<std::string> raise_arms_words(const Clause& full, Form form, const std::string& his,
                                          Rng& rng, Clause& stated) {
  std::vector<std::string> words;
  stated.side = full.side;
  const Verb v = pick(
      rng,
      std::vector<Verb>{{"raises", "raising"}, {"lifts", "lifting"}, {"puts up", "putting up"}});
  std::string limbs;
  if (full.side == Side::kBoth) {
    limbs = pick(rng, std::vector<std::string>{"both arms", "both hands", his + " arms",
                                               his + " hands", "the arms"});
  } else {
    limbs = side_name_words(full.side, his, rng) + " " +
            pick(rng, std::vector<std::string>{"arm", "hand"});
  }
  words = {verb(v, form), limbs,
           pick(rng, std::vector<std::string>{"", "", "up", "above " + his + " head",
                                              "over " + his + " head"})};
  return words;
}

// "kicks with the left foot"
std::vector<std::string> kick_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                    Clause& stated) {
  std::vector<std::string> words;
  const bool say_side = chance(rng, 0.85);
  if (say_side) stated.side = full.side;
  const std::string limb = say_side ? "with " + side_name_words(full.side, his, rng) + " " +
                                          pick(rng, std::vector<std::string>{"foot", "leg"})
                                    : "";
  words = {verb(pick(rng, std::vector<Verb>{{"kicks", "kicking"},
                                            {"kicks", "kicking"},
                                            {"kicks forward", "kicking forward"},
                                            {"kicks something", "kicking something"}}),
                form),
           limb};
  return words;
}

// "squats down"
std::vector<std::string> squat_words(Form form, Rng& rng) {
  std::vector<std::string> words;
  words = {pick(
      rng, std::vector<std::string>{
               verb({"squats", "squatting"}, form), verb({"squats down", "squatting down"}, form),
               verb({"does a squat", "doing a squat"}, form),
               verb({"crouches down", "crouching down"}, form),
               verb({"squats down and stands up again", "squatting down and standing up again"},
                    form)})};
  return words;
}

// "kneels on the floor"
std::vector<std::string> kneel_words(Form form, Rng& rng) {
  std::vector<std::string> words;
  words = {pick(
      rng, std::vector<std::string>{
               verb({"kneels down", "kneeling down"}, form), verb({"kneels", "kneeling"}, form),
               verb({"goes down on one knee", "going down on one knee"}, form),
               verb({"kneels on the floor", "kneeling on the floor"}, form),
               verb({"kneels down and gets back up", "kneeling down and getting back up"}, form)})};
  return words;
}

// "takes a bow"
std::vector<std::string> bow_words(Form form, Rng& rng) {
  std::vector<std::string> words;
  words = {pick(rng, std::vector<std::string>{verb({"bows", "bowing"}, form),
                                              verb({"bows down", "bowing down"}, form),
                                              verb({"takes a bow", "taking a bow"}, form),
                                              verb({"makes a bow", "making a bow"}, form),
                                              verb({"bends forward and straightens up again",
                                                    "bending forward and straightening up again"},
                                                   form)})};
  return words;
}

// "stands still"
std::vector<std::string> stand_words(Form form, Rng& rng) {
  std::vector<std::string> words;
  words = {pick(rng, std::vector<std::string>{
                         verb({"stands still", "standing still"}, form),
                         verb({"stands in place", "standing in place"}, form),
                         verb({"stands without moving", "standing without moving"}, form),
                         verb({"remains standing", "remaining standing"}, form)})};
  return words;
}

}  // namespace

// A verb phrase (without subject) for one clause, and the meaning it states.
Phrase phrasing::procedural_clause_phrase(const Clause& full, Form form, const std::string& his,
                                          Rng& rng) {
  Clause stated;  // what the words say: fills in as each part is said
  stated.action = full.action;
  std::vector<std::string> words;
  switch (full.action) {
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun: words = locomotion_words(full, form, his, rng, stated); break;
    case Action::kTurn: words = turn_words(full, form, his, rng, stated); break;
    case Action::kCircle: words = circle_words(full, form, rng, stated); break;
    case Action::kJump: words = jump_words(full, form, rng, stated); break;
    case Action::kHop: words = hop_words(full, form, his, rng, stated); break;
    case Action::kWave: words = wave_words(full, form, his, rng, stated); break;
    case Action::kRaiseArms: words = raise_arms_words(full, form, his, rng, stated); break;
    case Action::kKick: words = kick_words(full, form, his, rng, stated); break;
    case Action::kSquat: words = squat_words(form, rng); break;
    case Action::kKneel: words = kneel_words(form, rng); break;
    case Action::kBow: words = bow_words(form, rng); break;
    case Action::kStand: words = stand_words(form, rng); break;
  }
  return {join(words), stated};
}

namespace {

// A duration for a clause of `action` (which takes one), s: whole seconds mostly, else halves.
double sample_duration(Action action, std::mt19937_64& rng) {
  const double longest = action == Action::kStand                            ? 8
                         : action == Action::kWalk || action == Action::kJog ? 8
                         : action == Action::kRun                            ? 5
                         : action == Action::kWave                           ? 6
                                                                             : 4;
  // From 1.5 s; locomotion from 2.5 s (a pace needs a few steps).
  const bool gait = action == Action::kWalk || action == Action::kJog || action == Action::kRun;
  const int halves = uniform_int(rng, gait ? 5 : 3, static_cast<int>(2 * longest));
  const double seconds = halves / 2.0;
  return chance(rng, 0.7) ? std::max(2.0, std::round(seconds)) : seconds;
}

// A clause of the commands corpus: the classic clause with in-place gaits, counts from one,
// longer runs and, for the actions that take one, sometimes a duration instead of a count.
Clause sample_command_clause(std::mt19937_64& rng) {
  Clause clause = sample_clause(rng);
  switch (clause.action) {
    case Action::kWalk:
      if (chance(rng, 0.08)) {
        clause.direction = Direction::kInPlace;
        clause.speed = Speed::kNone;  // the checker sees no speed in stepping on the spot
        clause.count = uniform_int(rng, 4, 12);
      } else if (clause.direction == Direction::kForward ||
                 clause.direction == Direction::kBackward) {
        clause.count = uniform_int(rng, 2, 10);
        // Two or three steps are too short for a pace (the checker's speed window is half a
        // second and the first and last steps are slower).
        if (clause.count <= 3) clause.speed = Speed::kNone;
      }
      break;
    case Action::kJog:
      if (chance(rng, 0.15)) {
        clause.direction = Direction::kInPlace;
        clause.count = uniform_int(rng, 6, 16);
        clause.speed = Speed::kNone;
      }
      break;
    case Action::kJump: clause.count = uniform_int(rng, 1, 5); break;
    case Action::kHop: clause.count = uniform_int(rng, 1, 6); break;
    case Action::kWave: clause.count = uniform_int(rng, 1, 6); break;
    default: break;
  }
  const double duration_share = clause.action == Action::kStand ? 0.5 : 0.25;
  if (takes_duration(clause.action) && chance(rng, duration_share)) {
    clause.duration_s = sample_duration(clause.action, rng);
    // A locomotion clause or a wave of a stated length makes as many steps or waves as fit.
    clause.count = 0;
  }
  return clause;
}

}  // namespace

Meaning sample_command_meaning(std::mt19937_64& rng) {
  const int clauses = std::discrete_distribution<int>({0, 60, 28, 12})(rng);
  Meaning meaning;
  while (static_cast<int>(meaning.clauses.size()) < clauses) {
    Clause clause = sample_command_clause(rng);
    // No two standing clauses in a row: they would be one.
    if (!meaning.clauses.empty() && clause.action == Action::kStand &&
        meaning.clauses.back().action == Action::kStand)
      continue;
    meaning.clauses.push_back(clause);
  }
  return meaning;
}

Meaning sample_full_meaning(std::mt19937_64& rng, double two_clause_share) {
  Meaning meaning;
  meaning.clauses.push_back(sample_clause(rng));
  if (chance(rng, two_clause_share)) {
    Clause second = sample_clause(rng);
    while (second.action == Action::kStand && meaning.clauses[0].action == Action::kStand)
      second = sample_clause(rng);
    meaning.clauses.push_back(second);
  }
  return meaning;
}

const std::map<std::string, Phrasing>& phrasing_names() {
  static const std::map<std::string, Phrasing> names = {{"procedural", Phrasing::kProcedural},
                                                        {"kit", Phrasing::kKit},
                                                        {"command", Phrasing::kCommand},
                                                        {"mixed", Phrasing::kMixed}};
  return names;
}

const std::map<std::string, MeaningSet>& meaning_set_names() {
  static const std::map<std::string, MeaningSet> names = {{"classic", MeaningSet::kClassic},
                                                          {"commands", MeaningSet::kCommands}};
  return names;
}

Description describe_meaning(const Meaning& full, std::mt19937_64& rng, Phrasing phrasing) {
  if (phrasing == Phrasing::kMixed) {
    phrasing = pick(rng, std::vector<Phrasing>{Phrasing::kProcedural, Phrasing::kKit,
                                               Phrasing::kCommand, Phrasing::kCommand});
  }
  if (phrasing == Phrasing::kKit) return describe_meaning_kit_style(full, rng);
  if (phrasing == Phrasing::kCommand) return describe_meaning_as_command(full, rng);
  const Subject subject = pick_subject(rng);
  Description description;
  const bool fragment = chance(rng, 0.12);                  // "Walking forward."
  const bool progressive = !fragment && chance(rng, 0.25);  // "A man is walking forward."
  const Form form = fragment || progressive ? Form::kIng : Form::kThird;
  std::vector<std::string> phrases;
  for (const Clause& clause : full.clauses) {
    Phrase phrase = procedural_clause_phrase(clause, form, subject.his, rng);
    add_duration(phrase, clause, rng);
    phrases.push_back(phrase.first);
    description.stated.clauses.push_back(phrase.second);
  }
  std::string head = fragment ? "" : subject.text + (progressive ? " is" : "");
  if (phrases.size() == 1) {
    description.sentence = capitalised(join({head, phrases[0]})) + ".";
  } else if (phrases.size() == 3) {
    description.sentence =
        capitalised(join({head, three_in_order(phrases[0], phrases[1], phrases[2], rng)})) + ".";
  } else {
    const int style = fragment ? 0 : uniform_int(rng, 0, 3);
    if (style == 0) {
      description.sentence =
          capitalised(join({head, phrases[0]})) +
          pick(rng, std::vector<std::string>{", then ", " and then ", ", and then "}) + phrases[1] +
          ".";
    } else if (style == 1) {
      std::string lowered = subject.text;
      lowered[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(lowered[0])));
      description.sentence = "First " + join({lowered, progressive ? "is" : "", phrases[0]}) +
                             ", then " + phrases[1] + ".";
    } else if (style == 2) {
      const std::string again = subject_pronoun(subject);
      description.sentence =
          capitalised(join({head, phrases[0]})) + ". " +
          join({pick(rng, std::vector<std::string>{"Then", "After that", "Afterwards"}), again,
                progressive ? "is" : "", phrases[1]}) +
          ".";
    } else {
      description.sentence = capitalised(join({head, phrases[0]})) + " and " + phrases[1] + ".";
    }
  }
  return description;
}

SynthSample synth_sample(std::uint64_t seed, std::uint64_t index, double fps,
                         const SynthOptions& options) {
  // One generator per sample, seeded from (seed, index) through SplitMix64-like mixing.
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull ^ (index + 0x632BE59BD9B4E019ull);
  state = (state ^ (state >> 30)) * 0xBF58476D1CE4E5B9ull;
  state = (state ^ (state >> 27)) * 0x94D049BB133111EBull;
  std::mt19937_64 rng(state ^ (state >> 31));
  SynthSample sample;
  char id[32];
  std::snprintf(id, sizeof id, "s%06llu", static_cast<unsigned long long>(index));
  sample.id = id;
  sample.full = options.meanings == MeaningSet::kCommands
                    ? sample_command_meaning(rng)
                    : sample_full_meaning(rng, options.two_clause_share);
  sample.text = describe_meaning(sample.full, rng);
  sample.height_mm = std::uniform_real_distribution<double>(1550, 1950)(rng);
  const BodyShape body = make_body(sample.height_mm, rng);
  sample.motion = animate(sample.full, body, fps, rng, options.variation);
  if (options.phrasing != Phrasing::kProcedural) {
    // From a stream of its own, so that the meaning, subject and motion stay those of the
    // procedural sample.
    std::mt19937_64 text_rng(state ^ 0x4B49544D4C2D3132ull);  // "KITML-12"
    sample.text = describe_meaning(sample.full, text_rng, options.phrasing);
  }
  return sample;
}

Performance performance_of(const SynthSample& sample) {
  Performance performance;
  performance.meaning = sample.full;
  const Motion& motion = sample.motion.motion;
  const MotionMeasurer measurer(motion);
  for (std::size_t c = 0; c < sample.full.clauses.size(); ++c) {
    const ClauseRealisation& realised = sample.motion.clauses.at(c);
    Clause& clause = performance.meaning.clauses[c];
    switch (clause.action) {
      case Action::kWalk:
      case Action::kJog:
      case Action::kRun:
      case Action::kJump:
      case Action::kHop:
      case Action::kWave: clause.count = realised.repetitions; break;
      default: break;
    }
    if (takes_duration(clause.action)) {
      clause.duration_s = clause_duration_s(
          measurer.measure(realised.first_frame, realised.end_frame), clause.action);
    }
    performance.frames.push_back({realised.first_frame, realised.end_frame});
  }
  return performance;
}

}  // namespace jl2p
