// The structured meaning of a motion description: what the motion-language corpus stores as
// ground truth for every synthetic sample, and what the command-following checker verifies.
//
// A meaning is one or two clauses ("walks forward, then turns around"). Each clause has an
// action and the attributes that action takes; an attribute that the sentence does not state
// is kNone / 0 and is not checked.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jl2p {

enum class Action {
  kStand,      // stand still
  kWalk,       // direction, speed, count = steps
  kJog,        // direction, speed, count = steps
  kRun,        // direction, speed, count = steps
  kTurn,       // direction (left/right), angle_deg (90 or 180)
  kCircle,     // walk along a circle: rotation (cw/ccw), angle_deg (90, 180, 360)
  kJump,       // direction (in place or forward), count = jumps
  kHop,        // side = the leg hopped on, count = hops
  kWave,       // side = hand(s), count = waves
  kRaiseArms,  // side = arm(s)
  kKick,       // side = foot
  kSquat,
  kKneel,
  kBow,
};
inline constexpr int kActionCount = 14;

enum class Direction { kNone, kForward, kBackward, kLeft, kRight, kInPlace };  // in place: jumps
enum class Speed { kNone, kSlow, kNormal, kFast };
enum class Side { kNone, kLeft, kRight, kBoth };
enum class Rotation { kNone, kClockwise, kCounterClockwise };  // seen from above, y up

struct Clause {
  Action action = Action::kStand;
  Direction direction = Direction::kNone;
  Speed speed = Speed::kNone;
  int count = 0;  // steps, jumps, hops or waves; 0 = not stated
  Side side = Side::kNone;
  double angle_deg = 0;  // turn angle or the part of a circle walked; 0 = not stated
  Rotation rotation = Rotation::kNone;

  bool operator==(const Clause&) const = default;
};

struct Meaning {
  std::vector<Clause> clauses;
  bool operator==(const Meaning&) const = default;
};

// Lower-case names used in files: "walk", "forward", "slow", "left", "clockwise", ...
std::string_view action_name(Action action);
std::string_view direction_name(Direction direction);
std::string_view speed_name(Speed speed);
std::string_view side_name(Side side);
std::string_view rotation_name(Rotation rotation);
// Inverse of the above; nothing for an unknown name.
std::optional<Action> parse_action(std::string_view name);
std::optional<Direction> parse_direction(std::string_view name);
std::optional<Speed> parse_speed(std::string_view name);
std::optional<Side> parse_side(std::string_view name);
std::optional<Rotation> parse_rotation(std::string_view name);

// A compact text form, "walk dir=forward speed=slow count=4; turn dir=left angle=180".
std::string describe(const Meaning& meaning);

}  // namespace jl2p
