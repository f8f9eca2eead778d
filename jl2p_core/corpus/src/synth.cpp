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
#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/util/csv.hpp"
#include "phrasing.hpp"

namespace jl2p {
namespace phrasing {

namespace {

struct VerbForms {
  std::string ing, base;
};

// Every verb the templates use: its third-person, -ing and base forms.
struct VerbRow {
  const char *third, *ing, *base;
};
constexpr std::array<VerbRow, 58> kVerbRows = {{
    {"applauds", "applauding", "applaud"},
    {"bends", "bending", "bend"},
    {"bows", "bowing", "bow"},
    {"boxes", "boxing", "box"},
    {"claps", "clapping", "clap"},
    {"comes", "coming", "come"},
    {"crouches", "crouching", "crouch"},
    {"does", "doing", "do"},
    {"gets", "getting", "get"},
    {"gives", "giving", "give"},
    {"glances", "glancing", "glance"},
    {"goes", "going", "go"},
    {"holds", "holding", "hold"},
    {"hops", "hopping", "hop"},
    {"jogs", "jogging", "jog"},
    {"jumps", "jumping", "jump"},
    {"kicks", "kicking", "kick"},
    {"kneels", "kneeling", "kneel"},
    {"leaps", "leaping", "leap"},
    {"lies", "lying", "lie"},
    {"lifts", "lifting", "lift"},
    {"looks", "looking", "look"},
    {"lowers", "lowering", "lower"},
    {"makes", "making", "make"},
    {"moves", "moving", "move"},
    {"nods", "nodding", "nod"},
    {"performs", "performing", "perform"},
    {"picks", "picking", "pick"},
    {"points", "pointing", "point"},
    {"punches", "punching", "punch"},
    {"puts", "putting", "put"},
    {"raises", "raising", "raise"},
    {"reaches", "reaching", "reach"},
    {"remains", "remaining", "remain"},
    {"rises", "rising", "rise"},
    {"rotates", "rotating", "rotate"},
    {"runs", "running", "run"},
    {"side-steps", "side-stepping", "side-step"},
    {"sits", "sitting", "sit"},
    {"spreads", "spreading", "spread"},
    {"sprints", "sprinting", "sprint"},
    {"squats", "squatting", "squat"},
    {"stands", "standing", "stand"},
    {"starts", "starting", "start"},
    {"stays", "staying", "stay"},
    {"steps", "stepping", "step"},
    {"straightens", "straightening", "straighten"},
    {"stretches", "stretching", "stretch"},
    {"strolls", "strolling", "stroll"},
    {"takes", "taking", "take"},
    {"throws", "throwing", "throw"},
    {"tilts", "tilting", "tilt"},
    {"tosses", "tossing", "toss"},
    {"trots", "trotting", "trot"},
    {"turns", "turning", "turn"},
    {"walks", "walking", "walk"},
    {"waves", "waving", "wave"},
    {"wipes", "wiping", "wipe"},
}};

// The -ing and base forms of those verbs, by the third-person form.
const std::map<std::string, VerbForms>& verb_forms() {
  static const std::map<std::string, VerbForms> forms = [] {
    std::map<std::string, VerbForms> by_third;
    for (const VerbRow& row : kVerbRows) by_third[row.third] = {row.ing, row.base};
    return by_third;
  }();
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

Phrase rising_again(Form form, Rng& rng) {
  static const std::vector<std::string> kWords = {
      "stands up",    "stands up again", "gets up",    "gets up again",
      "gets back up", "stands back up",  "rises again"};
  return {in_form(pick(rng, kWords), form), Clause{.action = Action::kStandUp}};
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

std::string with_hand(Side side, const std::vector<std::string>& owners,
                      const std::vector<std::string>& limbs, Rng& rng) {
  const std::string with = pick(rng, std::vector<std::string>{"with", "with", "using"});
  if (side == Side::kBoth) return with + " both " + limbs[0] + "s";
  return with + " " + pick(rng, owners) + (side == Side::kLeft ? " left " : " right ") +
         pick(rng, limbs);
}

std::string said_direction(const Clause& full, double share, Rng& rng, Clause& stated,
                           const std::function<std::string()>& words) {
  const bool as_if_unsaid =
      completed_clause(Clause{.action = full.action}).direction == full.direction;
  if (as_if_unsaid && !chance(rng, share)) return "";
  stated.direction = full.direction;
  return words();
}

std::string said_side(const Clause& full, double share, Rng& rng, Clause& stated,
                      const std::function<std::string()>& words) {
  if (!chance(rng, share)) return "";
  stated.side = full.side;
  return words();
}

std::string said_times(const Clause& full, double share, Rng& rng, Clause& stated) {
  if (full.count <= 0 || !chance(rng, share)) return "";  // 0: a duration says how long
  stated.count = full.count;
  return times_phrase(full.count, rng);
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
  if (phrase.second.duration_s > 0) return;  // the words said it ("and holds it for 3 s")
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

std::string object_pronoun(const std::string& his) {
  if (his == "his") return "him";
  if (his == "their") return "them";
  if (his == "its") return "it";
  if (his == "your") return "you";
  return his;  // "her"
}

std::string reflexive_pronoun(const std::string& his) {
  if (his == "her") return "herself";
  if (his == "their") return "themselves";
  if (his == "its") return "itself";
  if (his == "your") return "yourself";
  return "himself";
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

using ActionWeights = std::vector<std::pair<Action, double>>;

// The whole-body actions in rough shares of what KIT-ML's sentences describe (walking
// dominates); they sum to 98.
const ActionWeights& whole_body_weights() {
  static const ActionWeights kWeights = {
      {Action::kWalk, 28},     {Action::kJog, 7},  {Action::kRun, 6},   {Action::kTurn, 8},
      {Action::kCircle, 6},    {Action::kJump, 7}, {Action::kHop, 5},   {Action::kWave, 7},
      {Action::kRaiseArms, 5}, {Action::kKick, 6}, {Action::kSquat, 4}, {Action::kKneel, 3},
      {Action::kBow, 3},       {Action::kStand, 3}};
  return kWeights;
}

// Every action: the whole-body ones as above, and the arm, trunk and head ones summing to 52.5,
// about 35% of the draws. Their clause shares in a corpus differ a little from the draws' (a
// stand_up after three sits in four and half the kneels, none drawn after the first clause
// otherwise).
const ActionWeights& all_weights() {
  static const ActionWeights kWeights = [] {
    ActionWeights weights = whole_body_weights();
    weights.insert(weights.end(), {{Action::kPoint, 4},
                                   {Action::kReach, 3.5},
                                   {Action::kPickUp, 4},
                                   {Action::kLift, 3.5},
                                   {Action::kWipe, 3.5},
                                   {Action::kThrow, 4},
                                   {Action::kPunch, 3.5},
                                   {Action::kClap, 4},
                                   {Action::kStretch, 3.5},
                                   {Action::kBend, 3.5},
                                   {Action::kSit, 4},
                                   {Action::kStandUp, 4},
                                   {Action::kNod, 3.5},
                                   {Action::kLook, 4}});
    return weights;
  }();
  return kWeights;
}

Action sample_action(std::mt19937_64& rng, ActionSet actions) {
  const ActionWeights& table =
      actions == ActionSet::kWholeBody ? whole_body_weights() : all_weights();
  std::vector<double> weights;
  for (const auto& [action, weight] : table) weights.push_back(weight);
  return table[std::discrete_distribution<std::size_t>(weights.begin(), weights.end())(rng)].first;
}

// The attributes of an arm, trunk or head action (none drawn for another action). Counts in
// ranges a person does: 2-6 wipe strokes, 1-6 punches (2-6 with both fists, one each at least),
// 2-8 claps, 1-4 nods.
void sample_arm_trunk_or_head_attributes(Clause& clause, std::mt19937_64& rng) {
  const auto side = [&](bool both) {
    return both ? pick(rng, std::vector<Side>{Side::kLeft, Side::kRight, Side::kBoth})
                : pick(rng, std::vector<Side>{Side::kLeft, Side::kRight});
  };
  const auto either = [&](Manner a, Manner b) { return chance(rng, 0.5) ? a : b; };
  switch (clause.action) {
    case Action::kPoint:
      clause.side = side(false);
      clause.direction = pick(
          rng, std::vector<Direction>{Direction::kForward, Direction::kForward, Direction::kLeft,
                                      Direction::kRight, Direction::kUp, Direction::kDown});
      break;
    case Action::kReach:
      clause.side = side(true);
      clause.direction =
          pick(rng, std::vector<Direction>{Direction::kForward, Direction::kUp, Direction::kDown});
      break;
    case Action::kPickUp:
    case Action::kLift: clause.manner = either(Manner::kFloor, Manner::kTable); break;
    case Action::kWipe:
      clause.side = side(false);
      clause.manner = either(Manner::kBackAndForth, Manner::kCircles);
      clause.count = uniform_int(rng, 2, 6);
      break;
    case Action::kThrow:
      clause.side = side(false);
      clause.manner = either(Manner::kOverarm, Manner::kUnderarm);
      break;
    case Action::kPunch:
      clause.side = side(true);
      clause.count = uniform_int(rng, clause.side == Side::kBoth ? 2 : 1, 6);  // both: alternating
      break;
    case Action::kClap: clause.count = uniform_int(rng, 2, 8); break;
    case Action::kStretch:
      clause.direction = chance(rng, 0.5) ? Direction::kUp : Direction::kOut;
      break;
    case Action::kNod: clause.count = uniform_int(rng, 1, 4); break;
    case Action::kLook:
      clause.direction = pick(rng, std::vector<Direction>{Direction::kLeft, Direction::kRight,
                                                          Direction::kUp, Direction::kDown});
      break;
    case Action::kStandUp: {  // only a first clause draws it (next_clause)
      // A seat 40%, the knees 35%, the floor 25%.
      const double from = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      clause.manner = from < 0.35 ? Manner::kKnees : from < 0.6 ? Manner::kFloor : Manner::kNone;
      break;
    }
    default: break;  // bend, sit: nothing; the whole-body actions: sample_clause
  }
}

// A random clause: an action, then the details it takes (direction, speed, count, side, angle,
// manner).
Clause sample_clause(std::mt19937_64& rng, ActionSet actions) {
  Clause clause;
  clause.action = sample_action(rng, actions);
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
    default: sample_arm_trunk_or_head_attributes(clause, rng); break;
  }
  return clause;
}

// Whether a meaning whose clauses so far are `before` ends seated (a sit not yet stood up from).
bool ends_seated(const std::vector<Clause>& before) {
  bool seated = false;
  for (const Clause& clause : before) {
    if (clause.action == Action::kSit) seated = true;
    if (clause.action == Action::kStandUp) seated = false;
  }
  return seated;
}

// The clause after `before`, drawn by `draw` (a clause of the meaning set) under the sequencing
// rules: while seated, stand_up three times in four, else an action done seated; after a kneel,
// with every action, stand_up (from the knees) half the time; standing, anything but stand_up,
// which only the first clause may be (its motion starts seated, kneeling or lying). A whole-body
// draw never sits nor stands up, so it takes the draw's first clause as before.
template <typename Draw>
Clause next_clause(const std::vector<Clause>& before, Draw draw, ActionSet actions,
                   std::mt19937_64& rng) {
  if (actions == ActionSet::kAll && !before.empty() && before.back().action == Action::kKneel &&
      chance(rng, 0.5))
    return Clause{.action = Action::kStandUp, .manner = Manner::kKnees};
  if (ends_seated(before)) {
    if (chance(rng, 0.75)) return Clause{.action = Action::kStandUp};
    for (;;) {
      const Clause clause = draw();
      if (can_be_done_seated(clause.action)) return clause;
    }
  }
  for (;;) {
    const Clause clause = draw();
    if (clause.action != Action::kStandUp || before.empty()) return clause;
  }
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

// ---- the arm, trunk and head actions ----

using Words = std::vector<std::string>;

// Where an arm points or reaches, the arms stretch or the head looks: "to the left", "up at the
// ceiling", "down at the floor", "out to the sides".
std::string where_words(Action action, Direction direction, const std::string& his, Rng& rng) {
  const std::string him = object_pronoun(his);
  switch (direction) {
    case Direction::kForward:
      return action == Action::kReach ? pick(rng, Words{"forward", "forwards",
                                                        "out in front of " + him, "straight ahead"})
                                      : pick(rng, Words{"forward", "straight ahead", "ahead",
                                                        "to the front", "in front of " + him});
    case Direction::kLeft:
    case Direction::kRight: {
      const std::string side = direction == Direction::kLeft ? "left" : "right";
      return pick(rng, Words{"to the " + side, "to " + his + " " + side, "to the " + side + " side",
                             action == Action::kLook ? side : "to the " + side});
    }
    case Direction::kUp:
      if (action == Action::kStretch)
        return pick(rng, Words{"up", "upwards", "up high", "above " + his + " head",
                               "over " + his + " head"});
      if (action == Action::kReach)
        return pick(rng, Words{"up", "upwards", "up high", "up towards the ceiling"});
      return pick(rng, Words{"up", "upwards", "up at the ceiling", "up at the sky", "straight up"});
    case Direction::kDown:
      if (action == Action::kReach)
        return pick(rng,
                    Words{"down", "down to the floor", "down towards the ground", "downwards"});
      return pick(rng, Words{"down", "downwards", "down at the floor", "at the ground",
                             "down at the ground"});
    case Direction::kOut:
      return pick(rng, Words{"out to the sides", "out sideways", "out wide", "out to the side"});
    default: return "";
  }
}

// The direction, hand or count said (recorded) or left unsaid ("").
std::string stated_where(const Clause& full, const std::string& his, double share, Rng& rng,
                         Clause& stated) {
  return said_direction(full, share, rng, stated,
                        [&] { return where_words(full.action, full.direction, his, rng); });
}
std::string stated_hand(const Clause& full, const std::string& his, double share, Rng& rng,
                        Clause& stated, const Words& limbs = {"hand", "hand", "arm"}) {
  return said_side(full, share, rng, stated, [&] {
    return with_hand(full.side, {"the", his}, limbs, rng);
  });
}

// "points to the left with the right hand", "points his left arm straight ahead"
std::vector<std::string> point_words(const Clause& full, Form form, const std::string& his,
                                     Rng& rng, Clause& stated) {
  std::string where = stated_where(full, his, 0.7, rng, stated);
  if (where.empty()) where = pick(rng, Words{"", "at something", "somewhere"});
  if (chance(rng, 0.2)) {
    stated.side = full.side;
    return {verb({"points", "pointing"}, form),
            side_name_words(full.side, his, rng) + pick(rng, Words{" arm", " index finger"}),
            where};
  }
  const std::string hand = stated_hand(full, his, 0.7, rng, stated);
  if (chance(rng, 0.5)) return {verb({"points", "pointing"}, form), where, hand};
  return {verb({"points", "pointing"}, form), hand, where};
}

// "reaches up with both hands", "reaches for something with the left hand"
std::vector<std::string> reach_words(const Clause& full, Form form, const std::string& his,
                                     Rng& rng, Clause& stated) {
  std::string where = stated_where(full, his, 0.85, rng, stated);
  if (where.empty()) where = pick(rng, Words{"for something", "for an object"});
  const std::string hand = stated_hand(full, his, 0.7, rng, stated);
  const std::string v = verb({"reaches", "reaching"}, form);
  // The hand first only before a phrase ("with the left hand down to the floor", not "... down").
  if (where.find(' ') != std::string::npos && chance(rng, 0.4)) return {v, hand, where};
  return {v, where, hand};
}

// "from the floor", "off the table"
std::string from_words(Manner manner, Rng& rng) {
  return manner == Manner::kFloor
             ? pick(rng,
                    Words{"from the floor", "off the floor", "from the ground", "off the ground"})
             : pick(rng, Words{"from the table", "off the table", "from a table", "off a table"});
}

// "picks something up from the floor", "bends down and picks up a box"
std::vector<std::string> pick_up_words(const Clause& full, Form form, Rng& rng, Clause& stated) {
  const bool say_from = chance(rng, 0.8);
  if (say_from) stated.manner = full.manner;
  const std::string from = say_from ? from_words(full.manner, rng) : "";
  const std::string thing =
      pick(rng, Words{"something", "something", "an object", "a box", "a small object"});
  if (full.manner == Manner::kFloor && chance(rng, 0.2))
    return {verb({"bends down and picks up", "bending down and picking up"}, form), thing, from};
  if (chance(rng, 0.5)) return {verb({"picks up", "picking up"}, form), thing, from};
  return {verb({"picks", "picking"}, form), thing, "up", from};
}

// "lifts a box from the table with both hands", "lifts something heavy off the floor"
std::vector<std::string> lift_words(const Clause& full, Form form, Rng& rng, Clause& stated) {
  const bool say_from = chance(rng, 0.8);
  if (say_from) stated.manner = full.manner;
  const std::string from = say_from ? from_words(full.manner, rng) : "";
  const std::string thing =
      pick(rng, Words{"a box", "a heavy box", "something heavy", "an object", "a crate"});
  const std::string hands = pick(rng, Words{"", "", "with both hands", "using both hands"});
  switch (uniform_int(rng, 0, 3)) {
    case 0: return {verb({"lifts", "lifting"}, form), thing, from, hands};
    case 1: return {verb({"lifts", "lifting"}, form), thing, hands, from};
    case 2: return {verb({"lifts up", "lifting up"}, form), thing, from};
    default:
      return {verb({"lifts", "lifting"}, form), thing, from,
              "and " + in_form("puts it back down", form)};
  }
}

// "wipes the table in circles four times with the left hand"
std::vector<std::string> wipe_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                    Clause& stated) {
  std::string pattern;
  if (chance(rng, 0.7)) {
    stated.manner = full.manner;
    pattern = full.manner == Manner::kCircles
                  ? pick(rng, Words{"in circles", "in small circles", "in a circular motion",
                                    "with circular strokes"})
                  : pick(rng, Words{"back and forth", "from side to side", "side to side",
                                    "to and fro", "with back and forth strokes"});
  }
  const std::string times = said_times(full, 0.35, rng, stated);
  const std::string hand = stated_hand(full, his, 0.7, rng, stated);
  const std::string surface =
      pick(rng, Words{"a surface", "the surface", "something", "the table", "a table", ""});
  const std::string v = verb({"wipes", "wiping"}, form);
  return chance(rng, 0.5) ? Words{v, surface, pattern, times, hand}
                          : Words{v, surface, hand, pattern, times};
}

// "throws a ball overarm with the right hand", "tosses something underarm"
std::vector<std::string> throw_words(const Clause& full, Form form, const std::string& his,
                                     Rng& rng, Clause& stated) {
  std::string style;
  if (chance(rng, 0.7)) {
    stated.manner = full.manner;
    style = full.manner == Manner::kOverarm ? pick(rng, Words{"overarm", "overarm", "overhand"})
                                            : pick(rng, Words{"underarm", "underarm", "underhand"});
  }
  std::string thing = pick(rng, Words{"a ball", "something", "an object", "a small ball", ""});
  const std::string hand = stated_hand(full, his, 0.75, rng, stated);
  Verb v{"throws", "throwing"};
  if (full.manner == Manner::kUnderarm && !style.empty() && chance(rng, 0.3))
    v = Verb{"tosses", "tossing"};
  if (!style.empty() && chance(rng, 0.2))
    return {verb({"makes", "making"}, form), "an", style, "throw", hand};  // over-, under-
  return chance(rng, 0.6) ? Words{verb(v, form), thing, style, hand}
                          : Words{verb(v, form), thing, hand, style};
}

// "punches three times with the right fist", "throws four punches with both fists"
std::vector<std::string> punch_words(const Clause& full, Form form, const std::string& his,
                                     Rng& rng, Clause& stated) {
  const std::string hand = stated_hand(full, his, 0.8, rng, stated, {"fist", "fist", "hand"});
  if (full.count > 0 && chance(rng, 0.2)) {
    stated.count = full.count;
    const std::string n = number_word(full.count, rng);
    return {verb(pick(rng, std::vector<Verb>{{"throws", "throwing"}, {"does", "doing"}}), form), n,
            full.count == 1 ? "punch" : "punches", hand};
  }
  const std::string times = said_times(full, 0.4, rng, stated);
  if (times.empty() && full.count == 1 && chance(rng, 0.3)) {
    stated.count = 1;  // "a punch" says one
    return {verb({"throws a punch", "throwing a punch"}, form), hand};
  }
  const Verb v = pick(rng, std::vector<Verb>{{"punches", "punching"},
                                             {"punches", "punching"},
                                             {"punches forward", "punching forward"},
                                             {"punches the air", "punching the air"}});
  return chance(rng, 0.5) ? Words{verb(v, form), times, hand} : Words{verb(v, form), hand, times};
}

// "claps his hands five times", "claps twice"
std::vector<std::string> clap_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                    Clause& stated) {
  const std::string times = said_times(full, 0.55, rng, stated);
  if (times.empty() && chance(rng, 0.1)) return {verb({"applauds", "applauding"}, form)};
  return {verb({"claps", "clapping"}, form), pick(rng, Words{"", "", his + " hands", "the hands"}),
          times};
}

// "stretches both arms out to the sides", "stretches up"
std::vector<std::string> stretch_words(const Clause& full, Form form, const std::string& his,
                                       Rng& rng, Clause& stated) {
  const std::string where = stated_where(full, his, 0.8, rng, stated);
  if (where.empty())
    return {pick(rng, Words{verb({"stretches", "stretching"}, form),
                            verb({"stretches", "stretching"}, form) + " " + his + " arms",
                            verb({"does a stretch", "doing a stretch"}, form)})};
  const std::string arms = pick(rng, Words{"", "both arms", his + " arms", "the arms"});
  if (full.direction == Direction::kOut && chance(rng, 0.2))
    return {verb({"spreads", "spreading"}, form), arms.empty() ? his + " arms" : arms, where};
  return {verb({"stretches", "stretching"}, form), arms, where};
}

// "... and holds it for three seconds": the duration the words of a held posture state.
std::string held_for(const Clause& full, Form form, const Words& holds, Rng& rng, Clause& stated) {
  if (full.duration_s <= 0 || !chance(rng, 0.35)) return "";
  stated.duration_s = full.duration_s;
  return "and " + in_form(pick(rng, holds), form) + " for " + seconds_phrase(full.duration_s, rng);
}

// "bends forward and holds it for three seconds", "bends over at the waist"
std::vector<std::string> bend_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                    Clause& stated) {
  const std::string bend = verb(
      pick(rng,
           std::vector<Verb>{
               {"bends forward", "bending forward"},
               {"bends over", "bending over"},
               {"bends down", "bending down"},
               {"bends forward at the waist", "bending forward at the waist"},
               {"bends " + his + " upper body forward", "bending " + his + " upper body forward"},
               {"bends down towards " + his + " toes", "bending down towards " + his + " toes"}}),
      form);
  const std::string held =
      held_for(full, form, {"holds it", "stays there", "stays bent over"}, rng, stated);
  if (held.empty() && chance(rng, 0.15)) return {bend, "and " + in_form("comes back up", form)};
  return {bend, held};
}

// "sits down on a chair", "takes a seat and remains seated for 5 seconds"
std::vector<std::string> sit_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                   Clause& stated) {
  const std::string sit = pick(
      rng,
      Words{verb({"sits down", "sitting down"}, form), verb({"sits down", "sitting down"}, form),
            verb({"sits", "sitting"}, form), verb({"takes a seat", "taking a seat"}, form),
            verb({"sits down on a chair", "sitting down on a chair"}, form),
            verb({"sits on a chair", "sitting on a chair"}, form),
            verb({"sits down on the chair behind", "sitting down on the chair behind"}, form) +
                " " + object_pronoun(his)});
  return {sit,
          held_for(full, form, {"stays seated", "remains seated", "stays there"}, rng, stated)};
}

// "stands up from the chair", "gets up"
std::vector<std::string> stand_up_words(const Clause& full, Form form, const std::string& his,
                                        Rng& rng, Clause& stated) {
  if (full.manner == Manner::kKnees) {
    stated.manner = Manner::kKnees;
    return {pick(rng, std::vector<std::string>{
                          verb({"stands up from a kneeling position",
                                "standing up from a kneeling position"},
                               form),
                          verb({"gets up from", "getting up from"}, form) + " " + his + " knees",
                          verb({"stands up from kneeling", "standing up from kneeling"}, form),
                          verb({"rises from", "rising from"}, form) + " " + his + " knees"})};
  }
  if (full.manner == Manner::kFloor) {
    stated.manner = Manner::kFloor;
    return {pick(
        rng,
        std::vector<std::string>{
            verb({"stands up from lying on the floor", "standing up from lying on the floor"},
                 form),
            verb({"gets up from lying on the ground", "getting up from lying on the ground"}, form),
            verb({"gets up off the floor", "getting up off the floor"}, form),
            verb({"gets up from the ground", "getting up from the ground"}, form)})};
  }
  return {
      pick(rng, std::vector<std::string>{
                    verb({"stands up", "standing up"}, form),
                    verb({"stands up", "standing up"}, form), verb({"gets up", "getting up"}, form),
                    verb({"stands up from the chair", "standing up from the chair"}, form),
                    verb({"gets up from the chair", "getting up from the chair"}, form),
                    verb({"rises from the chair", "rising from the chair"}, form),
                    verb({"stands back up", "standing back up"}, form),
                    verb({"gets back on", "getting back on"}, form) + " " + his + " feet"})};
}

// "nods twice", "nods his head three times"
std::vector<std::string> nod_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                   Clause& stated) {
  const std::string times = said_times(full, 0.5, rng, stated);
  if (times.empty() && full.count == 1 && chance(rng, 0.3)) {
    stated.count = 1;  // "a nod" says one
    return {verb({"gives a nod", "giving a nod"}, form)};
  }
  if (times.empty() && chance(rng, 0.15))
    return {verb(pick(rng, std::vector<Verb>{{"nods yes", "nodding yes"},
                                             {"nods in agreement", "nodding in agreement"}}),
                 form)};
  return {verb({"nods", "nodding"}, form), pick(rng, Words{"", "", his + " head", "the head"}),
          times};
}

// "looks to the right", "tilts his head back and looks up"
std::vector<std::string> look_words(const Clause& full, Form form, const std::string& his, Rng& rng,
                                    Clause& stated) {
  const std::string where = stated_where(full, his, 1, rng, stated);
  if (full.direction == Direction::kUp && chance(rng, 0.15))
    return {verb({"tilts", "tilting"}, form), his, "head back and", in_form("looks", form), where};
  if ((full.direction == Direction::kLeft || full.direction == Direction::kRight) &&
      chance(rng, 0.15))
    return {verb({"glances", "glancing"}, form), where};
  return {verb({"looks", "looking"}, form), where};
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
    case Action::kPoint: words = point_words(full, form, his, rng, stated); break;
    case Action::kReach: words = reach_words(full, form, his, rng, stated); break;
    case Action::kPickUp: words = pick_up_words(full, form, rng, stated); break;
    case Action::kLift: words = lift_words(full, form, rng, stated); break;
    case Action::kWipe: words = wipe_words(full, form, his, rng, stated); break;
    case Action::kThrow: words = throw_words(full, form, his, rng, stated); break;
    case Action::kPunch: words = punch_words(full, form, his, rng, stated); break;
    case Action::kClap: words = clap_words(full, form, his, rng, stated); break;
    case Action::kStretch: words = stretch_words(full, form, his, rng, stated); break;
    case Action::kBend: words = bend_words(full, form, his, rng, stated); break;
    case Action::kSit: words = sit_words(full, form, his, rng, stated); break;
    case Action::kStandUp: words = stand_up_words(full, form, his, rng, stated); break;
    case Action::kNod: words = nod_words(full, form, his, rng, stated); break;
    case Action::kLook: words = look_words(full, form, his, rng, stated); break;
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
                         : action == Action::kSit                            ? 8
                         : action == Action::kWipe                           ? 6
                         : action == Action::kStretch                        ? 5
                                                                             : 4;
  // From 1.5 s; locomotion from 2.5 s (a pace needs a few steps).
  const bool gait = action == Action::kWalk || action == Action::kJog || action == Action::kRun;
  const int halves = uniform_int(rng, gait ? 5 : 3, static_cast<int>(2 * longest));
  const double seconds = halves / 2.0;
  return chance(rng, 0.7) ? std::max(2.0, std::round(seconds)) : seconds;
}

// A clause of the commands corpus: the classic clause with in-place gaits, counts from one,
// longer runs and, for the actions that take one, sometimes a duration instead of a count.
Clause sample_command_clause(std::mt19937_64& rng, ActionSet actions) {
  Clause clause = sample_clause(rng, actions);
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
    // A locomotion clause, a wave or a wipe of a stated length makes as many steps, waves or
    // strokes as fit.
    clause.count = 0;
  }
  return clause;
}

}  // namespace

const std::map<std::string, ActionSet>& action_set_names() {
  static const std::map<std::string, ActionSet> names = {{"whole-body", ActionSet::kWholeBody},
                                                         {"all", ActionSet::kAll}};
  return names;
}

Meaning sample_command_meaning(std::mt19937_64& rng, ActionSet actions) {
  const int clauses = std::discrete_distribution<int>({0, 60, 28, 12})(rng);
  Meaning meaning;
  const auto draw = [&] { return sample_command_clause(rng, actions); };
  while (static_cast<int>(meaning.clauses.size()) < clauses) {
    Clause clause = next_clause(meaning.clauses, draw, actions, rng);
    // No two standing clauses in a row: they would be one.
    if (!meaning.clauses.empty() && clause.action == Action::kStand &&
        meaning.clauses.back().action == Action::kStand)
      continue;
    meaning.clauses.push_back(clause);
  }
  return meaning;
}

Meaning sample_full_meaning(std::mt19937_64& rng, double two_clause_share, ActionSet actions) {
  Meaning meaning;
  const auto draw = [&] { return sample_clause(rng, actions); };
  meaning.clauses.push_back(next_clause(meaning.clauses, draw, actions, rng));
  if (chance(rng, two_clause_share)) {
    Clause second = next_clause(meaning.clauses, draw, actions, rng);
    while (second.action == Action::kStand && meaning.clauses[0].action == Action::kStand)
      second = next_clause(meaning.clauses, draw, actions, rng);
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

Description describe_meaning(const Meaning& full, std::mt19937_64& rng, Phrasing phrasing,
                             ActionSet actions) {
  if (phrasing == Phrasing::kMixed) {
    phrasing = pick(rng, std::vector<Phrasing>{Phrasing::kProcedural, Phrasing::kKit,
                                               Phrasing::kCommand, Phrasing::kCommand});
  }
  if (phrasing == Phrasing::kKit) return describe_meaning_kit_style(full, rng, actions);
  if (phrasing == Phrasing::kCommand) return describe_meaning_as_command(full, rng, actions);
  const Subject subject = pick_subject(rng);
  Description description;
  const bool fragment = chance(rng, 0.12);                  // "Walking forward."
  const bool progressive = !fragment && chance(rng, 0.25);  // "A man is walking forward."
  const Form form = fragment || progressive ? Form::kIng : Form::kThird;
  std::vector<std::string> phrases;
  for (std::size_t c = 0; c < full.clauses.size(); ++c) {
    const Clause& clause = full.clauses[c];
    Phrase phrase = phrase_in_meaning(full, c, form, actions, rng, [&](const Clause& said) {
      return procedural_clause_phrase(said, form, subject.his, rng);
    });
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
                    ? sample_command_meaning(rng, options.actions)
                    : sample_full_meaning(rng, options.two_clause_share, options.actions);
  // The main stream's sentence is worded as the whole-body corpora word it, whatever the
  // corpus's actions, so that the body and motion drawn after it stay those of earlier versions.
  sample.text = describe_meaning(sample.full, rng, Phrasing::kProcedural, ActionSet::kWholeBody);
  sample.height_mm = std::uniform_real_distribution<double>(1550, 1950)(rng);
  const BodyShape body = make_body(sample.height_mm, rng);
  sample.motion = animate(sample.full, body, fps, rng, options.variation);
  if (options.phrasing != Phrasing::kProcedural || options.actions == ActionSet::kAll) {
    // From a stream of its own, so that the meaning, subject and motion stay those of the
    // procedural whole-body wording.
    std::mt19937_64 text_rng(state ^ 0x4B49544D4C2D3132ull);  // "KITML-12"
    sample.text = describe_meaning(sample.full, text_rng, options.phrasing, options.actions);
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
      case Action::kWave:
      case Action::kWipe:
      case Action::kPunch:
      case Action::kClap:
      case Action::kNod: clause.count = realised.repetitions; break;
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
