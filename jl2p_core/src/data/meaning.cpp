#include "jl2p/data/meaning.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <vector>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

constexpr std::array<std::string_view, kActionCount> kActionNames = {
    "stand", "walk", "jog",        "run",  "turn",  "circle", "jump",
    "hop",   "wave", "raise_arms", "kick", "squat", "kneel",  "bow"};
constexpr std::array<std::string_view, 6> kDirectionNames = {"none", "forward", "backward",
                                                             "left", "right",   "in_place"};
constexpr std::array<std::string_view, 4> kSpeedNames = {"none", "slow", "normal", "fast"};
constexpr std::array<std::string_view, 4> kSideNames = {"none", "left", "right", "both"};
constexpr std::array<std::string_view, 3> kRotationNames = {"none", "clockwise",
                                                            "counterclockwise"};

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
    if (clause.duration_s != 0) text += " seconds=" + format_number(clause.duration_s);
  }
  return text;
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
    case Action::kBow: return true;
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
