// Command following: does a generated motion do what its sentence says? Judged by the
// command-following checker (jl2p/checker/checker.hpp) against the sample's structured meaning,
// overall and per label kind.
//
// Overall: the sample's whole meaning passes check_meaning (every clause, every attribute).
// Per kind: among the clauses that state an attribute of that kind, the share whose check of
// that attribute passes. A kind's check is check_clause on the clause reduced to its action
// plus that kind's attributes (so a wrong speed does not fail the direction), where
//   action     every clause; the action alone (a circle keeps its angle: unstated, the checker
//              would take a full circle)
//   direction  direction stated (forward/backward/left/right of a gait, left/right of a turn,
//              forward/in place of a jump, where an arm points or reaches, a stretch goes or
//              the head looks: up/down/out)
//   speed      speed stated (slow/normal/fast)
//   count      count stated (steps, jumps, hops, waves, wiping strokes, punches, claps, nods)
//   side       side stated (left/right/both hand, foot or leg)
//   turn       angle or rotation stated (how far and which way a turn or circle goes)
//   duration   duration stated (how long the clause lasts, within 10%)
//   manner     manner stated (picking up or lifting from the floor or a table, wiping back and
//              forth or in circles, throwing overarm or underarm)
// (A clause stepping in place keeps its direction in every kind: in place is a gait.)
// Per action: among the clauses of that action, the share whose action check passes.
// For a meaning of two or three clauses the motion is split as check_meaning does (every split
// tried, each part at least 0.4 s): a clause's kind passes if for some split its reduced clause
// passes on its part and every other clause's action passes on its own part.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/checker/checker.hpp"
#include "jl2p/data/held_out.hpp"
#include "jl2p/data/meaning.hpp"
#include "jl2p/motion/motion.hpp"

namespace jl2p::eval {

enum class LabelKind { kAction, kDirection, kSpeed, kCount, kSide, kTurn, kDuration, kManner };
inline constexpr std::size_t kLabelKindCount = 8;
inline constexpr std::array<LabelKind, kLabelKindCount> kLabelKinds = {
    LabelKind::kAction, LabelKind::kDirection, LabelKind::kSpeed,    LabelKind::kCount,
    LabelKind::kSide,   LabelKind::kTurn,      LabelKind::kDuration, LabelKind::kManner};

// "action", "direction", "speed", "count", "side", "turn", "duration", "manner".
std::string_view label_kind_name(LabelKind kind);
// Whether the clause states an attribute of this kind (always for kAction).
bool clause_states(const Clause& clause, LabelKind kind);
// The clause with only its action and the attributes of `kind` (see above).
Clause reduced_clause(const Clause& clause, LabelKind kind);

// Per clause and kind: nothing if the clause does not state the kind, else whether it passed.
using KindVerdicts = std::array<std::optional<bool>, kLabelKindCount>;

struct MeaningVerdict {
  bool satisfied = false;  // check_meaning of the whole meaning
  std::string reason;      // check_meaning's reason when it failed
  std::vector<KindVerdicts> clauses;
};

// InputError (via Motion::validate) for an invalid motion.
// `shown`: what the motion's body can show (a robot's, checker.hpp).
MeaningVerdict check_meaning_by_kind(const Motion& motion, const Meaning& meaning,
                                     const ShownParts& shown = {});

struct Tally {
  std::size_t passed = 0, total = 0;
  // passed / total; NaN when total is 0.
  double accuracy() const;
};

// The tallies of a set of samples (one model on one split).
class CommandFollowing {
 public:
  // Checks one sample, counts it and returns its verdict.
  MeaningVerdict add(const Motion& motion, const Meaning& meaning, const ShownParts& shown = {});

  const Tally& overall() const { return overall_; }  // per sample
  // Overall, among the samples whose meaning has two clauses ("..., then ...").
  const Tally& two_clauses() const { return two_clauses_; }
  // Overall, among the samples whose meaning has three clauses.
  const Tally& three_clauses() const { return three_clauses_; }
  // Overall, among the samples whose meaning (as the sentence states it) holds the combination.
  const Tally& held_out(HeldOutCombination combination) const {
    return held_out_[static_cast<std::size_t>(combination)];
  }
  const Tally& kind(LabelKind kind) const {
    return kinds_[static_cast<std::size_t>(kind)];
  }  // per clause
  // Per clause of the action: whether its action check passed.
  const Tally& action(Action action) const { return actions_[static_cast<std::size_t>(action)]; }
  // Per clause of the action: whether every check of what it states passed (its action, count,
  // side, duration, ...).
  const Tally& action_as_stated(Action action) const {
    return actions_as_stated_[static_cast<std::size_t>(action)];
  }

 private:
  Tally overall_;
  Tally two_clauses_;
  Tally three_clauses_;
  std::array<Tally, kHeldOutCombinations.size()> held_out_;
  std::array<Tally, kLabelKindCount> kinds_{};
  std::array<Tally, kActionCount> actions_{};
  std::array<Tally, kActionCount> actions_as_stated_{};
};

}  // namespace jl2p::eval
