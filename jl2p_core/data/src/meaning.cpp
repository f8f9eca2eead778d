#include "jl2p/data/meaning.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <vector>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

constexpr std::array<std::string_view, kActionCount> kActionNames = {
    "stand", "walk",    "jog",        "run",  "turn",     "circle", "jump",
    "hop",   "wave",    "raise_arms", "kick", "squat",    "kneel",  "bow",
    "point", "reach",   "pick_up",    "lift", "wipe",     "throw",  "punch",
    "clap",  "stretch", "bend",       "sit",  "stand_up", "nod",    "look"};
constexpr std::array<std::string_view, kDirectionCount> kDirectionNames = {
    "none", "forward", "backward", "left", "right", "in_place", "up", "down", "out"};
constexpr std::array<std::string_view, 4> kSpeedNames = {"none", "slow", "normal", "fast"};
constexpr std::array<std::string_view, 4> kSideNames = {"none", "left", "right", "both"};
constexpr std::array<std::string_view, 3> kRotationNames = {"none", "clockwise",
                                                            "counterclockwise"};
constexpr std::array<std::string_view, kMannerCount> kMannerNames = {
    "none", "floor", "table", "back_and_forth", "circles", "overarm", "underarm", "knees"};
constexpr std::array<std::string_view, kMannerCount> kMannerKeys = {
    "", "from", "from", "pattern", "pattern", "style", "style", "from"};

template <typename Enum, std::size_t N>
std::optional<Enum> find_name(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

}  // namespace

std::string_view action_name(Action action) {
  return kActionNames[static_cast<std::size_t>(action)];
}
std::string_view direction_name(Direction direction) {
  return kDirectionNames[static_cast<std::size_t>(direction)];
}
std::string_view speed_name(Speed speed) {
  return kSpeedNames[static_cast<std::size_t>(speed)];
}
std::string_view side_name(Side side) {
  return kSideNames[static_cast<std::size_t>(side)];
}
std::string_view rotation_name(Rotation rotation) {
  return kRotationNames[static_cast<std::size_t>(rotation)];
}
std::string_view manner_name(Manner manner) {
  return kMannerNames[static_cast<std::size_t>(manner)];
}
std::string_view manner_key(Manner manner) {
  return kMannerKeys[static_cast<std::size_t>(manner)];
}

std::optional<Action> parse_action(std::string_view name) {
  return find_name<Action>(kActionNames, name);
}
std::optional<Direction> parse_direction(std::string_view name) {
  return find_name<Direction>(kDirectionNames, name);
}
std::optional<Speed> parse_speed(std::string_view name) {
  return find_name<Speed>(kSpeedNames, name);
}
std::optional<Side> parse_side(std::string_view name) {
  return find_name<Side>(kSideNames, name);
}
std::optional<Rotation> parse_rotation(std::string_view name) {
  return find_name<Rotation>(kRotationNames, name);
}
std::optional<Manner> parse_manner(std::string_view name) {
  return find_name<Manner>(kMannerNames, name);
}

Meaning mirrored(const Meaning& meaning) {
  Meaning out = meaning;
  for (Clause& clause : out.clauses) {
    if (clause.direction == Direction::kLeft) {
      clause.direction = Direction::kRight;
    } else if (clause.direction == Direction::kRight) {
      clause.direction = Direction::kLeft;
    }
    if (clause.side == Side::kLeft) {
      clause.side = Side::kRight;
    } else if (clause.side == Side::kRight) {
      clause.side = Side::kLeft;
    }
    if (clause.rotation == Rotation::kClockwise) {
      clause.rotation = Rotation::kCounterClockwise;
    } else if (clause.rotation == Rotation::kCounterClockwise) {
      clause.rotation = Rotation::kClockwise;
    }
  }
  return out;
}

Performance mirrored(const Performance& performance) {
  return {mirrored(performance.meaning), performance.frames};
}

namespace {

// A word sequence (joined by one space or hyphen) and what it becomes in the mirrored sentence.
struct Swap {
  std::vector<std::string_view> words;
  std::string_view becomes;
};

// Every swap of mirrored_sentence, longest first so that the longest match wins.
const std::vector<Swap>& mirror_swaps() {
  static const std::vector<Swap> kSwaps = {
      {{"counter", "clock", "wise"}, "clockwise"},
      {{"anti", "clock", "wise"}, "clockwise"},
      {{"counter", "clockwise"}, "clockwise"},
      {{"anti", "clockwise"}, "clockwise"},
      {{"clock", "wise"}, "counterclockwise"},
      {{"counterclockwise"}, "clockwise"},
      {{"anticlockwise"}, "clockwise"},
      {{"clockwise"}, "counterclockwise"},
      {{"left"}, "right"},
      {{"right"}, "left"},
      {{"leftward"}, "rightward"},
      {{"rightward"}, "leftward"},
      {{"leftwards"}, "rightwards"},
      {{"rightwards"}, "leftwards"},
  };
  return kSwaps;
}

bool is_letter(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0;
}
bool is_upper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}

// The end of the word `word` if it starts at `at` in `sentence` (letters, any case), else npos.
std::size_t match_word(std::string_view sentence, std::size_t at, std::string_view word) {
  if (at + word.size() > sentence.size()) return std::string_view::npos;
  for (std::size_t k = 0; k < word.size(); ++k) {
    if (std::tolower(static_cast<unsigned char>(sentence[at + k])) != word[k])
      return std::string_view::npos;
  }
  const std::size_t end = at + word.size();
  return end < sentence.size() && is_letter(sentence[end]) ? std::string_view::npos : end;
}

// The end of `swap`'s words if they start at `at` in `sentence`, else npos.
std::size_t match_swap(std::string_view sentence, std::size_t at, const Swap& swap) {
  for (std::size_t w = 0; w < swap.words.size() && at != std::string_view::npos; ++w) {
    if (w > 0) {
      if (at >= sentence.size() || (sentence[at] != ' ' && sentence[at] != '-')) {
        at = std::string_view::npos;
        break;
      }
      ++at;
    }
    at = match_word(sentence, at, swap.words[w]);
  }
  return at;
}

// `becomes` in the case of the word `first` it replaces: all capitals, a capital first letter,
// or none.
std::string in_case_of(std::string_view first, std::string_view becomes) {
  const bool all_upper = first.size() > 1 && std::all_of(first.begin(), first.end(), is_upper);
  std::string replaced(becomes);
  for (std::size_t k = 0; k < replaced.size(); ++k) {
    if (all_upper || (k == 0 && is_upper(first[0])))
      replaced[k] = static_cast<char>(std::toupper(static_cast<unsigned char>(replaced[k])));
  }
  return replaced;
}

}  // namespace

std::string mirrored_sentence(std::string_view sentence) {
  std::string out;
  std::size_t i = 0;
  while (i < sentence.size()) {
    if (!is_letter(sentence[i])) {
      out += sentence[i++];
      continue;
    }
    std::size_t end = std::string_view::npos;
    const Swap* swap = nullptr;
    for (const Swap& candidate : mirror_swaps()) {
      const std::size_t at = match_swap(sentence, i, candidate);
      if (at != std::string_view::npos) {
        end = at;
        swap = &candidate;
        break;
      }
    }
    if (swap == nullptr) {  // another word: copied
      while (i < sentence.size() && is_letter(sentence[i])) out += sentence[i++];
      continue;
    }
    out += in_case_of(sentence.substr(i, swap->words.front().size()), swap->becomes);
    i = end;
  }
  return out;
}

std::string describe(const Meaning& meaning) {
  std::string text;
  for (const Clause& clause : meaning.clauses) {
    if (!text.empty()) text += "; ";
    text += action_name(clause.action);
    if (clause.direction != Direction::kNone)
      text += " dir=" + std::string(direction_name(clause.direction));
    if (clause.speed != Speed::kNone) text += " speed=" + std::string(speed_name(clause.speed));
    if (clause.count != 0) text += " count=" + std::to_string(clause.count);
    if (clause.side != Side::kNone) text += " side=" + std::string(side_name(clause.side));
    if (clause.angle_deg != 0) text += " angle=" + format_number(clause.angle_deg);
    if (clause.rotation != Rotation::kNone)
      text += " rot=" + std::string(rotation_name(clause.rotation));
    if (clause.manner != Manner::kNone) {
      text += " " + std::string(manner_key(clause.manner)) + "=" +
              std::string(manner_name(clause.manner));
    }
    if (clause.duration_s != 0) text += " seconds=" + format_number(clause.duration_s);
  }
  return text;
}

bool is_arm_or_head_action(Action action) {
  switch (action) {
    case Action::kPoint:
    case Action::kReach:
    case Action::kWipe:
    case Action::kThrow:
    case Action::kPunch:
    case Action::kClap:
    case Action::kStretch:
    case Action::kNod:
    case Action::kLook: return true;
    default: return false;
  }
}

bool is_trunk_action(Action action) {
  switch (action) {
    case Action::kPickUp:
    case Action::kLift:
    case Action::kBend:
    case Action::kSit:
    case Action::kStandUp: return true;
    default: return false;
  }
}

bool manner_fits(Action action, Manner manner) {
  switch (manner) {
    case Manner::kNone: return true;
    case Manner::kFloor:
      return action == Action::kPickUp || action == Action::kLift || action == Action::kStandUp;
    case Manner::kTable: return action == Action::kPickUp || action == Action::kLift;
    case Manner::kBackAndForth:
    case Manner::kCircles: return action == Action::kWipe;
    case Manner::kOverarm:
    case Manner::kUnderarm: return action == Action::kThrow;
    case Manner::kKnees: return action == Action::kStandUp;
  }
  return false;
}

bool takes_duration(Action action) {
  switch (action) {
    case Action::kStand:
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun:
    case Action::kWave:
    case Action::kRaiseArms:
    case Action::kSquat:
    case Action::kKneel:
    case Action::kBow:
    case Action::kWipe:
    case Action::kStretch:
    case Action::kBend:
    case Action::kSit: return true;
    default: return false;
  }
}

namespace {

// The words of `text` separated by any of `separators`, empty ones dropped.
std::vector<std::string_view> split_words(std::string_view text, std::string_view separators) {
  std::vector<std::string_view> words;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find_first_of(separators, begin), text.size());
    if (end > begin) words.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return words;
}

double parse_value(std::string_view value, const std::string& where, std::string_view key) {
  double number = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(number)) {
    throw InputError(where, std::string(key) + "=" + std::string(value) + ": not a number");
  }
  return number;
}

template <typename Enum>
Enum parse_enum(std::optional<Enum> (*parse)(std::string_view), std::string_view value,
                const std::string& where, std::string_view key) {
  const auto parsed = parse(value);
  if (!parsed || *parsed == Enum{})
    throw InputError(where, "unknown " + std::string(key) + " '" + std::string(value) + "'");
  return *parsed;
}

Clause parse_clause(std::string_view text, const std::string& where) {
  const std::vector<std::string_view> words = split_words(text, " \t");
  if (words.empty()) throw InputError(where, "an empty clause");
  Clause clause;
  const auto action = parse_action(words[0]);
  if (!action) throw InputError(where, "unknown action '" + std::string(words[0]) + "'");
  clause.action = *action;
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::size_t equals = words[i].find('=');
    if (equals == std::string_view::npos)
      throw InputError(where, "expected key=value, got '" + std::string(words[i]) + "'");
    const std::string_view key = words[i].substr(0, equals);
    const std::string_view value = words[i].substr(equals + 1);
    if (key == "dir") {
      clause.direction = parse_enum(parse_direction, value, where, "direction");
    } else if (key == "speed") {
      clause.speed = parse_enum(parse_speed, value, where, "speed");
    } else if (key == "side") {
      clause.side = parse_enum(parse_side, value, where, "side");
    } else if (key == "rot") {
      clause.rotation = parse_enum(parse_rotation, value, where, "rotation");
    } else if (key == "from" || key == "pattern" || key == "style") {
      if (clause.manner != Manner::kNone)
        throw InputError(where, std::string(key) + "=" + std::string(value) +
                                    ": a second manner (from, pattern, style)");
      clause.manner = parse_enum(parse_manner, value, where, key);
      if (manner_key(clause.manner) != key)
        throw InputError(where, "unknown " + std::string(key) + " '" + std::string(value) + "'");
    } else if (key == "count") {
      const double count = parse_value(value, where, key);
      if (count != std::floor(count) || count < 0 || count > 1000)
        throw InputError(where,
                         "count=" + std::string(value) + ": expected a whole number 0..1000");
      clause.count = static_cast<int>(count);
    } else if (key == "angle") {
      clause.angle_deg = parse_value(value, where, key);
      if (std::abs(clause.angle_deg) > 3600)
        throw InputError(where, "angle=" + std::string(value) + ": expected -3600..3600 degrees");
    } else if (key == "seconds") {
      clause.duration_s = parse_value(value, where, key);
      if (clause.duration_s <= 0 || clause.duration_s > kMaxClauseSeconds) {
        throw InputError(where, "seconds=" + std::string(value) +
                                    ": expected more than 0 and at most " +
                                    format_number(kMaxClauseSeconds));
      }
    } else {
      throw InputError(where, "unknown key '" + std::string(key) + "'");
    }
  }
  if (!manner_fits(clause.action, clause.manner))
    throw InputError(where, std::string(action_name(clause.action)) + " takes no " +
                                std::string(manner_key(clause.manner)) + "=" +
                                std::string(manner_name(clause.manner)));
  return clause;
}

}  // namespace

Meaning parse_description(std::string_view text, const std::string& where) {
  Meaning meaning;
  for (const std::string_view clause : split_words(text, ";")) {
    bool blank = true;
    for (const char c : clause) blank = blank && (c == ' ' || c == '\t');
    if (blank) continue;
    meaning.clauses.push_back(parse_clause(clause, where));
  }
  if (meaning.clauses.empty()) throw InputError(where, "no clause");
  if (meaning.clauses.size() > kMaxClauses) {
    throw InputError(where, std::to_string(meaning.clauses.size()) + " clauses, at most " +
                                std::to_string(kMaxClauses));
  }
  return meaning;
}

}  // namespace jl2p
