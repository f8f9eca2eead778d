// The plan: what the plan model will do for a parsed command, clause by clause, on a timeline,
// before anything moves; and the per-frame conditions its decoder reads (plan_decoder.hpp).
//
// A plan fills in what the sentence left open the way the corpus animates it (a walk is
// forward at a normal pace, a wave is with the right hand; completed_clause in procedural.hpp),
// takes each clause's count and length from tables fitted on the training corpus's
// performances (how many steps a walk of 4 s has, how long 6 slow steps take), and puts the
// clauses one after the other with the corpus's idles before, between and after them. A stated
// duration is honoured: the clause's span is what the tables say a clause measured that long
// spans.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string_view>
#include <tuple>
#include <vector>

#include "jl2p/data/meaning.hpp"
#include "jl2p/model/clause_factors.hpp"
#include "jl2p/nn/tensor.hpp"
#include "jl2p/util/binary_file.hpp"

namespace jl2p::model {

using nn::Index;
using nn::Matrix;

struct PlannedClause {
  Clause clause;  // every attribute the animation needs (a stand up after a kneel from the
                  // knees, with_stand_up_sources); count as planned (0: none)
  Clause stated;  // what the sentence said of it
  double start_s = 0, end_s = 0;  // the clause's span on the timeline
};

struct MotionPlan {
  std::vector<PlannedClause> clauses;
  double duration_s = 0;  // the whole motion, idles included
};

// Whether the plan gives clauses of this action a count (steps, jumps, hops, waves, strokes,
// punches, claps, nods).
bool plan_counts(Action action);

// Counts and spans of completed clauses, fitted per combination of the clause's attributes
// (action, direction, speed, side, rotation, angle, manner) on a corpus's performances; a
// combination the corpus lacks backs off to (action, direction, speed, manner), then to the
// action.
class PlanTables {
 public:
  // From performances at `fps` (clause frames -> spans). InputError if there is none.
  static PlanTables fit(const std::vector<Performance>& performances, double fps);

  // The count a clause of this kind has when the sentence states none (the corpus's median),
  // and the count that makes it last `duration_s` as measured (0: the action has no count).
  int default_count(const Clause& completed) const;
  int count_for_duration(const Clause& completed, double duration_s) const;
  // The span of a clause with this count, or measured to last `duration_s` (> 0), seconds.
  double span_for_count(const Clause& completed, int count) const;
  double span_for_duration(const Clause& completed, double duration_s) const;

  double idle_before_s = 0.5, idle_between_s = 0.3, idle_after_s = 0.5;

  void write(BinaryWriter& writer) const;
  static PlanTables read(BinaryReader& reader);

  // A line per relation y = a + b x: its level and key, intercept, slope, samples.
  struct Line {
    double intercept = 0, slope = 0;
    std::size_t samples = 0;
    double median_count = 0;
  };
  using Key = std::tuple<int, int, int, int, int, int, int>;
  enum Relation { kSpanFromCount, kSpanFromDuration, kCountFromDuration, kRelations };

 private:
  const Line* find(Relation relation, const Clause& completed) const;
  // Per relation and back-off level (0 full, 1 action/direction/speed/manner, 2 action).
  std::array<std::array<std::map<Key, Line>, 3>, kRelations> lines_;
};

// The plan of a stated meaning: completed clauses, counts and spans from the tables, idles.
// InputError naming `where` for a clause with more than kMaxClauses clauses.
MotionPlan plan_motion(const Meaning& stated, const PlanTables& tables, const std::string& where);
// A performance's own plan: its full meaning, its clause frames as spans (training).
MotionPlan plan_of_performance(const Performance& performance, double fps, Index frames);

// The decoder's conditions: one column per frame, kPlanConditions rows (with today's factors,
// 62 rows per clause and 143 in all: the clause's 0..61, the next clause's 62..123, then the
// rest 124..142):
//   kClauseFeatures rows: the clause the frame is in: a one-hot per factor (action 28,
//           direction 9, speed 4, side 4, rotation 3, angle none/90/180/360 4, manner 8),
//           count / 10, whether it has a count; a kneel that stays down for the stand up
//           after it has manner knees, as has that stand up (the tables' keys, motion_plan.cpp)
//   kClauseFeatures rows: the same for the next clause (the one an idle leads to, the one after
//           a clause)
//   kInClauseRow +0, +1   in a clause, in an idle
//   kProgressRow +0..3    progress p through the frame's span (clause or idle), seconds since
//                         its start / 5, seconds to its end / 5, ln(its length / 2 s)
//   kCountPhaseRow +0..3  sin, cos of 2 pi p n and of pi p n, n = the clause's count
//   kPhaseRow +0..3       sin, cos of 2 pi p and of pi p
//   kClauseIndexRow +0..2 one-hot of the clause's index (or, in an idle, of the next clause's)
//   kPastLastRow          past the last clause;  kMotionProgressRow  progress through the motion
inline constexpr Index kClauseFeatures = [] {
  Index rows = 2;  // count / 10, has a count
  for (const int classes : kFactorClasses) rows += classes;
  return rows;
}();
inline constexpr Index kInClauseRow = 2 * kClauseFeatures;
inline constexpr Index kProgressRow = kInClauseRow + 2;
inline constexpr Index kCountPhaseRow = kProgressRow + 4;
inline constexpr Index kPhaseRow = kCountPhaseRow + 4;
inline constexpr Index kClauseIndexRow = kPhaseRow + 4;
inline constexpr Index kPastLastRow = kClauseIndexRow + static_cast<Index>(kMaxClauses);
inline constexpr Index kMotionProgressRow = kPastLastRow + 1;
inline constexpr Index kPlanConditions = kMotionProgressRow + 1;
Matrix<float> plan_conditions(const MotionPlan& plan, double fps, Index frames);

// What plan_conditions gives a plan, by version: a plan model file records the version its
// decoder was trained with (model_file.hpp), and one of another version is refused. Raise it
// with any change to what a plan's conditions are (not to their layout alone: the factors'
// class counts are checked apart).
//   1  each clause as the plan states it (plan model files of format 3 trained by jl2p before
//      commit 62d07ff, issue 30's step 6)
//   2  a kneel followed by a stand up, and that stand up, with manner knees
inline constexpr std::uint32_t kPlanConditioning = 2;
// What version kPlanConditioning changed, in a few words (for the retrain message).
inline constexpr std::string_view kPlanConditioningChange =
    "a kneel followed by a stand up, and that stand up, are conditioned as from the knees";

}  // namespace jl2p::model
