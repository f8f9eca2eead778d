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
    case Action::kPoint:
    case Action::kReach:
      if (c.side == Side::kNone) c.side = Side::kRight;
      if (c.direction == Direction::kNone) c.direction = Direction::kForward;
      break;
    case Action::kPickUp:
      if (c.manner == Manner::kNone) c.manner = Manner::kFloor;
      break;
    case Action::kLift:
      if (c.manner == Manner::kNone) c.manner = Manner::kTable;
      break;
    case Action::kWipe:
      if (c.side == Side::kNone) c.side = Side::kRight;
      if (c.manner == Manner::kNone) c.manner = Manner::kBackAndForth;
      break;
    case Action::kThrow:
      if (c.side == Side::kNone) c.side = Side::kRight;
      if (c.manner == Manner::kNone) c.manner = Manner::kOverarm;
      break;
    case Action::kPunch:
      if (c.side == Side::kNone) c.side = Side::kRight;
      break;
    case Action::kStretch:
      if (c.direction == Direction::kNone) c.direction = Direction::kUp;
      break;
    case Action::kLook:
      if (c.direction == Direction::kNone) c.direction = Direction::kLeft;
      break;
    default: break;
  }
  return c;
}

bool can_be_done_seated(Action action) {
  switch (action) {
    case Action::kPoint:
    case Action::kReach:
    case Action::kWave:
    case Action::kRaiseArms:
    case Action::kClap:
    case Action::kPunch:
    case Action::kStretch:
    case Action::kNod:
    case Action::kLook: return true;
    default: return false;
  }
}

std::string_view posture_name(Posture posture) {
  switch (posture) {
    case Posture::kSeated: return "seated";
    case Posture::kKneeling: return "kneeling";
    case Posture::kLying: return "lying";
    case Posture::kStanding: break;
  }
  return "standing";
}

Posture start_posture(const Meaning& meaning) {
  if (meaning.clauses.empty() || meaning.clauses.front().action != Action::kStandUp)
    return Posture::kStanding;
  switch (meaning.clauses.front().manner) {
    case Manner::kKnees: return Posture::kKneeling;
    case Manner::kFloor: return Posture::kLying;
    default: return Posture::kSeated;
  }
}

bool kneels_until_stand_up(const Meaning& meaning, std::size_t c) {
  return c + 1 < meaning.clauses.size() && meaning.clauses[c].action == Action::kKneel &&
         meaning.clauses[c + 1].action == Action::kStandUp;
}

Meaning with_stand_up_sources(const Meaning& meaning) {
  Meaning said = meaning;
  for (std::size_t c = 1; c < said.clauses.size(); ++c) {
    Clause& clause = said.clauses[c];
    const bool unsaid_or_floor = clause.manner == Manner::kNone || clause.manner == Manner::kFloor;
    if (clause.action == Action::kStandUp && unsaid_or_floor && kneels_until_stand_up(said, c - 1))
      clause.manner = Manner::kKnees;
  }
  return said;
}

std::string posture_problem(const Meaning& stated) {
  const Meaning meaning = with_stand_up_sources(stated);
  Posture posture = start_posture(meaning);
  for (std::size_t c = 0; c < meaning.clauses.size(); ++c) {
    const Clause& clause = meaning.clauses[c];
    const std::string where =
        "clause " + std::to_string(c + 1) + " (" + std::string(action_name(clause.action)) + "): ";
    if (clause.action == Action::kStandUp) {
      if (posture == Posture::kStanding) return where + "already standing";
      if (clause.manner == Manner::kKnees && posture != Posture::kKneeling)
        return where + "not kneeling: " + std::string(posture_name(posture));
      if (clause.manner == Manner::kFloor && posture != Posture::kLying)
        return where + "not lying: " + std::string(posture_name(posture));
      posture = Posture::kStanding;
      continue;
    }
    if (posture == Posture::kSeated && !can_be_done_seated(clause.action))
      return where + "not while seated: stand up first";
    if (clause.action == Action::kSit) posture = Posture::kSeated;
    if (kneels_until_stand_up(meaning, c)) posture = Posture::kKneeling;
  }
  return {};
}

bool idles_in_gap(const Meaning& meaning, std::size_t gap) {
  const std::size_t n = meaning.clauses.size();
  const auto timed = [&](std::size_t c, Action action) {
    return c < n && meaning.clauses[c].action == action && meaning.clauses[c].duration_s > 0;
  };
  if (timed(gap, Action::kStand) || (gap > 0 && timed(gap - 1, Action::kStand))) return false;
  return !(gap == n && gap > 0 && timed(gap - 1, Action::kSit));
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
