#include "jl2p/model/clause_factors.hpp"

#include <stdexcept>
#include <vector>

namespace jl2p::model {

int factor_class(const Clause& clause, ClauseFactor factor) {
  switch (factor) {
    case ClauseFactor::kAction: return static_cast<int>(clause.action);
    case ClauseFactor::kDirection: return static_cast<int>(clause.direction);
    case ClauseFactor::kSpeed: return static_cast<int>(clause.speed);
    case ClauseFactor::kSide: return static_cast<int>(clause.side);
    case ClauseFactor::kRotation: return static_cast<int>(clause.rotation);
    case ClauseFactor::kAngle:
      for (std::size_t i = 0; i < kAngleClasses.size(); ++i) {
        if (kAngleClasses[i] == clause.angle_deg) return static_cast<int>(i);
      }
      return -1;
    case ClauseFactor::kManner: return static_cast<int>(clause.manner);
  }
  return -1;
}

void set_factor_class(Clause& clause, ClauseFactor factor, int value) {
  if (value < 0 || value >= kFactorClasses[static_cast<std::size_t>(factor)])
    throw std::logic_error("set_factor_class: class " + std::to_string(value) + " out of range");
  switch (factor) {
    case ClauseFactor::kAction: clause.action = static_cast<Action>(value); break;
    case ClauseFactor::kDirection: clause.direction = static_cast<Direction>(value); break;
    case ClauseFactor::kSpeed: clause.speed = static_cast<Speed>(value); break;
    case ClauseFactor::kSide: clause.side = static_cast<Side>(value); break;
    case ClauseFactor::kRotation: clause.rotation = static_cast<Rotation>(value); break;
    case ClauseFactor::kAngle:
      clause.angle_deg = kAngleClasses[static_cast<std::size_t>(value)];
      break;
    case ClauseFactor::kManner: clause.manner = static_cast<Manner>(value); break;
  }
}

namespace {

// "28 actions", or "no manner" for a factor with its none class alone.
std::string count_text(int count, std::size_t factor) {
  std::string plural = kFactorNames[factor];
  if (count <= 1) return "no " + plural.substr(0, plural.size() - 1);
  return std::to_string(count) + " " + plural;
}

// "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& parts) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) text += i + 1 == parts.size() ? " and " : ", ";
    text += parts[i];
  }
  return text;
}

}  // namespace

std::string factor_counts_difference(const std::array<int, kClauseFactorCount>& recorded) {
  std::vector<std::string> theirs, ours;
  for (std::size_t f = 0; f < kClauseFactorCount; ++f) {
    if (recorded[f] == kFactorClasses[f]) continue;
    theirs.push_back(count_text(recorded[f], f));
    ours.push_back(count_text(kFactorClasses[f], f));
  }
  if (theirs.empty()) return "";
  return listed(theirs) + "; this jl2p knows " + listed(ours);
}

}  // namespace jl2p::model
