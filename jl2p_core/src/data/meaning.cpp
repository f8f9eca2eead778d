#include "jl2p/data/meaning.hpp"

#include <array>

#include "jl2p/util/csv.hpp"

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
  }
  return text;
}

}  // namespace jl2p
