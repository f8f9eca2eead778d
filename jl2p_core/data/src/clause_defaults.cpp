#include "jl2p/data/clause_defaults.hpp"

namespace jl2p {

Clause completed_clause(const Clause& stated) {
  Clause c = stated;
  switch (c.action) {
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun:
      if (c.direction == Direction::kNone) c.direction = Direction::kForward;
      if (c.speed == Speed::kNone && c.direction != Direction::kInPlace) c.speed = Speed::kNormal;
      break;
    case Action::kTurn:
      if (c.direction == Direction::kNone) c.direction = Direction::kLeft;
      if (c.angle_deg == 0) c.angle_deg = 90;
      break;
    case Action::kCircle:
      if (c.angle_deg == 0) c.angle_deg = 360;
      if (c.rotation == Rotation::kNone) c.rotation = Rotation::kCounterClockwise;
      break;
    case Action::kJump:
      if (c.direction == Direction::kNone) c.direction = Direction::kInPlace;
      break;
    case Action::kHop:
    case Action::kWave:
    case Action::kKick:
      if (c.side == Side::kNone) c.side = Side::kRight;
      break;
    case Action::kRaiseArms:
      if (c.side == Side::kNone) c.side = Side::kBoth;
      break;
    default: break;
  }
  return c;
}

SpeedBand locomotion_speed_band(Action action, Speed speed) {
  const int s = speed == Speed::kSlow ? 0 : speed == Speed::kFast ? 2 : 1;
  static constexpr SpeedBand kWalk[3] = {{600, 780}, {1050, 1280}, {1520, 1700}};
  static constexpr SpeedBand kJog[3] = {{2000, 2180}, {2350, 2550}, {2720, 2850}};
  static constexpr SpeedBand kRun[3] = {{3100, 3350}, {3700, 4050}, {4500, 4900}};
  switch (action) {
    case Action::kJog: return kJog[s];
    case Action::kRun: return kRun[s];
    default: return kWalk[s];
  }
}

double direction_speed_factor(Direction direction) {
  switch (direction) {
    case Direction::kBackward: return 0.7;
    case Direction::kLeft:
    case Direction::kRight: return 0.35;
    default: return 1.0;
  }
}

}  // namespace jl2p
