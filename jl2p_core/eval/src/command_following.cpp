#include "jl2p/eval/command_following.hpp"

#include <algorithm>
#include <limits>

#include "jl2p/checker/checker.hpp"
#include "jl2p/data/clause_defaults.hpp"

namespace jl2p::eval {

std::string_view label_kind_name(LabelKind kind) {
  switch (kind) {
    case LabelKind::kAction: return "action";
    case LabelKind::kDirection: return "direction";
    case LabelKind::kSpeed: return "speed";
    case LabelKind::kCount: return "count";
    case LabelKind::kSide: return "side";
    case LabelKind::kTurn: return "turn";
    case LabelKind::kDuration: return "duration";
    case LabelKind::kManner: return "manner";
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
    case LabelKind::kDuration: return clause.duration_s > 0;
    case LabelKind::kManner: return clause.manner != Manner::kNone;
  }
  return false;
}

Clause reduced_clause(const Clause& clause, LabelKind kind) {
  Clause reduced;
  reduced.action = clause.action;
  if (clause.action == Action::kCircle) reduced.angle_deg = clause.angle_deg;
  // Where a stand up rises from decides how its feet may move (a step from the knees).
  if (clause.action == Action::kStandUp) reduced.manner = clause.manner;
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
    case LabelKind::kDuration: reduced.duration_s = clause.duration_s; break;
    case LabelKind::kManner: reduced.manner = clause.manner; break;
  }
  // A place to step on is a kind of locomotion, not a direction the action check may ignore.
  if (clause.direction == Direction::kInPlace) reduced.direction = Direction::kInPlace;
  return reduced;
}

MeaningVerdict check_meaning_by_kind(const Motion& motion, const Meaning& meaning,
                                     const ShownParts& shown) {
  // Judged as check_meaning judges it: "kneel; stand_up" rises from the knees (what is stated
  // is still counted from `meaning`).
  const Meaning judged = with_stand_up_sources(meaning);
  MeaningVerdict verdict;
  const CheckResult whole = check_meaning(motion, meaning, shown);
  verdict.satisfied = whole.satisfied;
  verdict.reason = whole.reason;
  verdict.clauses.resize(meaning.clauses.size());
  if (meaning.clauses.empty() || meaning.clauses.size() > kMaxClauses) return verdict;
  const MotionMeasurer measurer(motion);
  const auto passes = [&measurer, &shown](const MotionMeasurements& measured, const Clause& clause,
                                          LabelKind kind) {
    return check_clause(measured, reduced_clause(clause, kind), measurer.body(), shown).satisfied;
  };
  for (std::size_t c = 0; c < meaning.clauses.size(); ++c) {
    for (const LabelKind kind : kLabelKinds) {
      if (clause_states(meaning.clauses[c], kind))
        verdict.clauses[c][static_cast<std::size_t>(kind)] = false;
    }
  }
  if (meaning.clauses.size() == 1) {
    const MotionMeasurements measured = measurer.measure(0, motion.frame_count());
    for (const LabelKind kind : kLabelKinds) {
      std::optional<bool>& result = verdict.clauses[0][static_cast<std::size_t>(kind)];
      if (result.has_value()) result = passes(measured, judged.clauses[0], kind);
    }
    return verdict;
  }
  // Over every split whose parts each do their clause's action: a kind passes if it passes on
  // its clause's part of one of them.
  for_each_accepted_split(
      measurer, meaning.clauses.size(),
      [&](std::size_t part, const MotionMeasurements& measured) {
        return passes(measured, judged.clauses[part], LabelKind::kAction);
      },
      [&](const std::vector<int>&, const std::vector<const MotionMeasurements*>& measured) {
        bool all_passed = true;
        for (std::size_t c = 0; c < meaning.clauses.size(); ++c) {
          for (const LabelKind kind : kLabelKinds) {
            std::optional<bool>& result = verdict.clauses[c][static_cast<std::size_t>(kind)];
            if (result.has_value() && !*result)
              result = passes(*measured[c], judged.clauses[c], kind);
            all_passed = all_passed && result.value_or(true);
          }
        }
        return !all_passed;  // stop once every kind has passed
      });
  return verdict;
}

double Tally::accuracy() const {
  return total == 0 ? std::numeric_limits<double>::quiet_NaN()
                    : static_cast<double>(passed) / static_cast<double>(total);
}

MeaningVerdict CommandFollowing::add(const Motion& motion, const Meaning& meaning,
                                     const ShownParts& shown) {
  const MeaningVerdict verdict = check_meaning_by_kind(motion, meaning, shown);
  ++overall_.total;
  overall_.passed += verdict.satisfied;
  if (meaning.clauses.size() >= 2) {
    Tally& tally = meaning.clauses.size() == 2 ? two_clauses_ : three_clauses_;
    ++tally.total;
    tally.passed += verdict.satisfied;
  }
  for (const HeldOutCombination combination : kHeldOutCombinations) {
    if (!shows_combination(meaning, combination)) continue;
    Tally& tally = held_out_[static_cast<std::size_t>(combination)];
    ++tally.total;
    tally.passed += verdict.satisfied;
  }
  for (std::size_t c = 0; c < verdict.clauses.size(); ++c) {
    const KindVerdicts& clause = verdict.clauses[c];
    for (std::size_t k = 0; k < kLabelKindCount; ++k) {
      if (!clause[k].has_value()) continue;
      ++kinds_[k].total;
      kinds_[k].passed += *clause[k];
    }
    // The action kind's verdict again, and all the clause's kinds together, tallied by the
    // clause's action.
    const std::optional<bool>& action = clause[static_cast<std::size_t>(LabelKind::kAction)];
    if (!action.has_value()) continue;
    const auto a = static_cast<std::size_t>(meaning.clauses[c].action);
    ++actions_[a].total;
    actions_[a].passed += *action;
    ++actions_as_stated_[a].total;
    actions_as_stated_[a].passed +=
        std::all_of(clause.begin(), clause.end(),
                    [](const std::optional<bool>& k) { return k.value_or(true); });
  }
  return verdict;
}

}  // namespace jl2p::eval
