#include "jl2p/eval/command_following.hpp"

#include <algorithm>
#include <limits>

#include "jl2p/data/checker.hpp"

namespace jl2p::eval {

std::string_view label_kind_name(LabelKind kind) {
  switch (kind) {
    case LabelKind::kAction: return "action";
    case LabelKind::kDirection: return "direction";
    case LabelKind::kSpeed: return "speed";
    case LabelKind::kCount: return "count";
    case LabelKind::kSide: return "side";
    case LabelKind::kTurn: return "turn";
  }
  return "?";
}

bool clause_states(const Clause& clause, LabelKind kind) {
  switch (kind) {
    case LabelKind::kAction: return true;
    case LabelKind::kDirection: return clause.direction != Direction::kNone;
    case LabelKind::kSpeed: return clause.speed != Speed::kNone;
    case LabelKind::kCount: return clause.count > 0;
    case LabelKind::kSide: return clause.side != Side::kNone;
    case LabelKind::kTurn: return clause.angle_deg != 0 || clause.rotation != Rotation::kNone;
  }
  return false;
}

Clause reduced_clause(const Clause& clause, LabelKind kind) {
  Clause reduced;
  reduced.action = clause.action;
  if (clause.action == Action::kCircle) reduced.angle_deg = clause.angle_deg;
  switch (kind) {
    case LabelKind::kAction: break;
    case LabelKind::kDirection: reduced.direction = clause.direction; break;
    case LabelKind::kSpeed: reduced.speed = clause.speed; break;
    case LabelKind::kCount: reduced.count = clause.count; break;
    case LabelKind::kSide: reduced.side = clause.side; break;
    case LabelKind::kTurn:
      reduced.angle_deg = clause.angle_deg;
      reduced.rotation = clause.rotation;
      break;
  }
  return reduced;
}

MeaningVerdict check_meaning_by_kind(const Motion& motion, const Meaning& meaning) {
  MeaningVerdict verdict;
  const CheckResult whole = check_meaning(motion, meaning);
  verdict.satisfied = whole.satisfied;
  verdict.reason = whole.reason;
  verdict.clauses.resize(meaning.clauses.size());
  const BodyEstimate body = estimate_body(motion);
  const int frames = motion.frame_count();

  const auto passes = [&body](const MotionMeasurements& measured, const Clause& clause,
                              LabelKind kind) {
    return check_clause(measured, reduced_clause(clause, kind), body).satisfied;
  };
  if (meaning.clauses.size() == 1) {
    const MotionMeasurements measured = measure(motion, 0, frames, body);
    const Clause& clause = meaning.clauses.front();
    for (const LabelKind kind : kLabelKinds) {
      if (clause_states(clause, kind))
        verdict.clauses[0][static_cast<std::size_t>(kind)] = passes(measured, clause, kind);
    }
    return verdict;
  }
  if (meaning.clauses.size() != 2) return verdict;  // the checker takes one or two clauses
  for (std::size_t c = 0; c < 2; ++c) {
    for (const LabelKind kind : kLabelKinds) {
      if (clause_states(meaning.clauses[c], kind))
        verdict.clauses[c][static_cast<std::size_t>(kind)] = false;
    }
  }
  const ClauseSplitRange splits = clause_split_range(motion);
  for (int split = splits.first; split <= splits.last; ++split) {
    const std::array<MotionMeasurements, 2> parts = {measure(motion, 0, split, body),
                                                     measure(motion, split, frames, body)};
    const std::array<bool, 2> action_passes = {
        passes(parts[0], meaning.clauses[0], LabelKind::kAction),
        passes(parts[1], meaning.clauses[1], LabelKind::kAction)};
    for (std::size_t c = 0; c < 2; ++c) {
      if (!action_passes[1 - c]) continue;  // the other clause must at least do its action
      for (const LabelKind kind : kLabelKinds) {
        std::optional<bool>& result = verdict.clauses[c][static_cast<std::size_t>(kind)];
        if (result.has_value() && !*result) result = passes(parts[c], meaning.clauses[c], kind);
      }
    }
  }
  return verdict;
}

double Tally::accuracy() const {
  return total == 0 ? std::numeric_limits<double>::quiet_NaN()
                    : static_cast<double>(passed) / static_cast<double>(total);
}

MeaningVerdict CommandFollowing::add(const Motion& motion, const Meaning& meaning) {
  const MeaningVerdict verdict = check_meaning_by_kind(motion, meaning);
  ++overall_.total;
  overall_.passed += verdict.satisfied;
  if (meaning.clauses.size() == 2) {
    ++two_clauses_.total;
    two_clauses_.passed += verdict.satisfied;
  }
  for (const HeldOutCombination combination : kHeldOutCombinations) {
    if (!shows_combination(meaning, combination)) continue;
    Tally& tally = held_out_[static_cast<std::size_t>(combination)];
    ++tally.total;
    tally.passed += verdict.satisfied;
  }
  for (const KindVerdicts& clause : verdict.clauses) {
    for (std::size_t k = 0; k < kLabelKindCount; ++k) {
      if (!clause[k].has_value()) continue;
      ++kinds_[k].total;
      kinds_[k].passed += *clause[k];
    }
  }
  return verdict;
}

}  // namespace jl2p::eval
