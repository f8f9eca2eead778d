#include "jl2p/data/held_out.hpp"

#include <algorithm>

namespace jl2p {

std::string_view held_out_combination_name(HeldOutCombination combination) {
  switch (combination) {
    case HeldOutCombination::kJogBackward: return "jog backward";
    case HeldOutCombination::kRunBackward: return "run backward";
    case HeldOutCombination::kHopRight: return "hop right";
    case HeldOutCombination::kKickLeft: return "kick left";
    case HeldOutCombination::kKickThenWalk: return "kick then walk";
  }
  return "";
}

bool shows_combination(const Meaning& meaning, HeldOutCombination combination) {
  const auto any_clause = [&meaning](auto&& is_it) {
    return std::any_of(meaning.clauses.begin(), meaning.clauses.end(), is_it);
  };
  switch (combination) {
    case HeldOutCombination::kJogBackward:
      return any_clause([](const Clause& c) {
        return c.action == Action::kJog && c.direction == Direction::kBackward;
      });
    case HeldOutCombination::kRunBackward:
      return any_clause([](const Clause& c) {
        return c.action == Action::kRun && c.direction == Direction::kBackward;
      });
    case HeldOutCombination::kHopRight:
      return any_clause(
          [](const Clause& c) { return c.action == Action::kHop && c.side == Side::kRight; });
    case HeldOutCombination::kKickLeft:
      return any_clause(
          [](const Clause& c) { return c.action == Action::kKick && c.side == Side::kLeft; });
    case HeldOutCombination::kKickThenWalk:
      for (std::size_t i = 1; i < meaning.clauses.size(); ++i) {
        if (meaning.clauses[i - 1].action == Action::kKick &&
            meaning.clauses[i].action == Action::kWalk)
          return true;
      }
      return false;
  }
  return false;
}

bool is_held_out_combination(const Meaning& meaning) {
  return std::any_of(kHeldOutCombinations.begin(), kHeldOutCombinations.end(),
                     [&meaning](HeldOutCombination combination) {
                       return shows_combination(meaning, combination);
                     });
}

}  // namespace jl2p
