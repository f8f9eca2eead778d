#include "jl2p/model/motion_plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>

#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

// The angle's class, none for an angle that is no class.
int angle_index(const Clause& c) {
  return std::max(factor_class(c, ClauseFactor::kAngle), 0);
}

PlanTables::Key key_at(const Clause& c, int level) {
  const int action = static_cast<int>(c.action);
  const int manner = static_cast<int>(c.manner);
  if (level == 2) return {action, 0, 0, 0, 0, 0, 0};
  if (level == 1)
    return {action, static_cast<int>(c.direction), static_cast<int>(c.speed), 0, 0, 0, manner};
  return {action,
          static_cast<int>(c.direction),
          static_cast<int>(c.speed),
          static_cast<int>(c.side),
          static_cast<int>(c.rotation),
          angle_index(c),
          manner};
}

// Clause `c` of `meaning` with its kneeling marked, as the tables key it and the decoder is
// conditioned on it: a kneel that stays down for the stand up after it (kneels_until_stand_up)
// is marked apart from one that rises again, as if from=knees, since its span ends on the knees
// (a kneel's rise is not in it); the stand up after it rises from the knees
// (with_stand_up_sources), said so or not.
Clause kneeling_marked(const Meaning& meaning, std::size_t c) {
  Clause clause = with_stand_up_sources(meaning).clauses[c];
  if (kneels_until_stand_up(meaning, c)) clause.manner = Manner::kKnees;
  return clause;
}

// Clause `c` of `meaning` completed, as the tables key it.
Clause table_clause(const Meaning& meaning, std::size_t c) {
  return completed_clause(kneeling_marked(meaning, c));
}

// The planned clauses of `plan` as the decoder is conditioned on them, each with its planned
// count.
std::vector<Clause> conditioned_clauses(const MotionPlan& plan) {
  Meaning planned;
  for (const PlannedClause& p : plan.clauses) planned.clauses.push_back(p.clause);
  std::vector<Clause> clauses;
  for (std::size_t c = 0; c < planned.clauses.size(); ++c)
    clauses.push_back(kneeling_marked(planned, c));
  return clauses;
}

}  // namespace

bool plan_counts(Action action) {
  switch (action) {
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun:
    case Action::kJump:
    case Action::kHop:
    case Action::kWave:
    case Action::kWipe:
    case Action::kPunch:
    case Action::kClap:
    case Action::kNod: return true;
    default: return false;
  }
}

namespace {

// Least squares y = a + b x (b = 0 when x does not vary).
struct Points {
  std::vector<double> x, y;
  PlanTables::Line fit() const {
    PlanTables::Line line;
    line.samples = x.size();
    const double n = static_cast<double>(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      mx += x[i] / n;
      my += y[i] / n;
    }
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      sxx += (x[i] - mx) * (x[i] - mx);
      sxy += (x[i] - mx) * (y[i] - my);
    }
    line.slope = sxx > 1e-9 ? sxy / sxx : 0;
    line.intercept = my - line.slope * mx;
    return line;
  }
};

// What the tables are fitted on, per relation and key level: each key's (x, y) points, and
// per level the counts each key was done with.
struct PlanSamples {
  std::array<std::array<std::map<PlanTables::Key, Points>, 3>, PlanTables::kRelations> points;
  std::map<PlanTables::Key, std::vector<int>> counts[3];

  // Adds a completed clause that took `span` seconds at each level of its key.
  void add(const Clause& clause, double span) {
    for (int level = 0; level < 3; ++level) {
      const PlanTables::Key key = key_at(clause, level);
      const auto l = static_cast<std::size_t>(level);
      if (clause.duration_s > 0) {
        points[PlanTables::kSpanFromDuration][l][key].x.push_back(clause.duration_s);
        points[PlanTables::kSpanFromDuration][l][key].y.push_back(span);
      }
      if (plan_counts(clause.action)) {
        points[PlanTables::kSpanFromCount][l][key].x.push_back(clause.count);
        points[PlanTables::kSpanFromCount][l][key].y.push_back(span);
        counts[l][key].push_back(clause.count);
        if (clause.duration_s > 0) {
          points[PlanTables::kCountFromDuration][l][key].x.push_back(clause.duration_s);
          points[PlanTables::kCountFromDuration][l][key].y.push_back(clause.count);
        }
      } else {
        points[PlanTables::kSpanFromCount][l][key].x.push_back(0);
        points[PlanTables::kSpanFromCount][l][key].y.push_back(span);
      }
    }
  }
};

// The median of `values` (the upper one of an even count).
int median(std::vector<int> values) {
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2),
                   values.end());
  return values[values.size() / 2];
}

// One column of conditions for a clause (or zeros): kClauseFeatures rows.
void clause_features(const Clause* clause, Eigen::Ref<Eigen::VectorXf> out) {
  if (out.size() != kClauseFeatures)
    throw std::logic_error("clause_features: " + std::to_string(out.size()) + " rows, expected " +
                           std::to_string(kClauseFeatures));
  out.setZero();
  if (clause == nullptr) return;
  Index at = 0;
  for (std::size_t f = 0; f < kClauseFactorCount; ++f) {
    const int value = factor_class(*clause, static_cast<ClauseFactor>(f));
    out(at + std::max(value, 0)) = 1;  // an angle that is no class is none
    at += kFactorClasses[f];
  }
  out(at) = static_cast<float>(clause->count / 10.0);
  out(at + 1) = clause->count > 0 ? 1.0f : 0.0f;
}

}  // namespace

PlanTables PlanTables::fit(const std::vector<Performance>& performances, double fps) {
  if (performances.empty()) throw InputError("plan tables", "no performance to fit on");
  PlanTables tables;
  PlanSamples samples;
  double before = 0, between = 0;
  std::size_t n_before = 0, n_between = 0;
  for (const Performance& p : performances) {
    if (p.frames.size() != p.meaning.clauses.size() || p.frames.empty()) continue;
    before += p.frames.front().begin / fps;
    ++n_before;
    for (std::size_t c = 0; c < p.frames.size(); ++c) {
      const Clause clause = table_clause(p.meaning, c);
      const double span = (p.frames[c].end - p.frames[c].begin) / fps;
      if (c > 0) {
        between += (p.frames[c].begin - p.frames[c - 1].end) / fps;
        ++n_between;
      }
      samples.add(clause, span);
    }
  }
  // The last idle: from the last clause's end to the motion's end is not in a performance;
  // the corpus draws it like the first.
  tables.idle_before_s = n_before > 0 ? before / double(n_before) : 0.5;
  tables.idle_between_s = n_between > 0 ? between / double(n_between) : 0.3;
  tables.idle_after_s = tables.idle_before_s;
  for (std::size_t r = 0; r < kRelations; ++r) {
    for (std::size_t level = 0; level < 3; ++level) {
      for (const auto& [key, pts] : samples.points[r][level]) {
        Line line = pts.fit();
        auto found = samples.counts[level].find(key);
        if (found != samples.counts[level].end()) line.median_count = median(found->second);
        tables.lines_[r][level][key] = line;
      }
    }
  }
  return tables;
}

const PlanTables::Line* PlanTables::find(Relation relation, const Clause& completed) const {
  // A line needs a few samples, and a slope needs them spread (else the next level's).
  for (int level = 0; level < 3; ++level) {
    const auto& lines = lines_[relation][static_cast<std::size_t>(level)];
    const auto found = lines.find(key_at(completed, level));
    if (found != lines.end() && found->second.samples >= 5) return &found->second;
  }
  return nullptr;
}

int PlanTables::default_count(const Clause& completed) const {
  if (!plan_counts(completed.action)) return 0;
  const Line* line = find(kSpanFromCount, completed);
  return line != nullptr ? std::max(1, static_cast<int>(std::lround(line->median_count))) : 4;
}

int PlanTables::count_for_duration(const Clause& completed, double duration_s) const {
  if (!plan_counts(completed.action)) return 0;
  const Line* line = find(kCountFromDuration, completed);
  if (line == nullptr) return default_count(completed);
  return std::max(1, static_cast<int>(std::lround(line->intercept + line->slope * duration_s)));
}

double PlanTables::span_for_count(const Clause& completed, int count) const {
  const Line* line = find(kSpanFromCount, completed);
  if (line == nullptr) return 2.0;
  return std::max(0.5, line->intercept + line->slope * count);
}

double PlanTables::span_for_duration(const Clause& completed, double duration_s) const {
  const Line* line = find(kSpanFromDuration, completed);
  if (line == nullptr) return duration_s;
  return std::max(0.5, line->intercept + line->slope * duration_s);
}

void PlanTables::write(BinaryWriter& writer) const {
  writer.put<double>(idle_before_s);
  writer.put<double>(idle_between_s);
  writer.put<double>(idle_after_s);
  for (const auto& levels : lines_) {
    for (const auto& lines : levels) {
      writer.put<std::uint64_t>(lines.size());
      for (const auto& [key, line] : lines) {
        std::apply([&writer](auto... v) { (writer.put<std::int32_t>(v), ...); }, key);
        writer.put<double>(line.intercept);
        writer.put<double>(line.slope);
        writer.put<std::uint64_t>(line.samples);
        writer.put<double>(line.median_count);
      }
    }
  }
}

PlanTables PlanTables::read(BinaryReader& reader) {
  PlanTables tables;
  tables.idle_before_s = reader.get<double>("plan idle before");
  tables.idle_between_s = reader.get<double>("plan idle between");
  tables.idle_after_s = reader.get<double>("plan idle after");
  for (const double idle : {tables.idle_before_s, tables.idle_between_s, tables.idle_after_s}) {
    if (!(idle >= 0 && idle < 60)) reader.fail("plan idle out of range");
  }
  for (auto& levels : tables.lines_) {
    for (auto& lines : levels) {
      const auto count = reader.get<std::uint64_t>("plan table size");
      if (count > reader.remaining()) reader.fail("plan table larger than the file");
      for (std::uint64_t i = 0; i < count; ++i) {
        Key key;
        std::apply(
            [&reader](auto&... v) { ((v = reader.get<std::int32_t>("plan table key")), ...); },
            key);
        Line line;
        line.intercept = reader.get<double>("plan line intercept");
        line.slope = reader.get<double>("plan line slope");
        line.samples = reader.get<std::uint64_t>("plan line samples");
        line.median_count = reader.get<double>("plan line median count");
        if (!std::isfinite(line.intercept) || !std::isfinite(line.slope) ||
            !std::isfinite(line.median_count))
          reader.fail("plan line is not finite");
        lines[key] = line;
      }
    }
  }
  return tables;
}

MotionPlan plan_motion(const Meaning& stated, const PlanTables& tables, const std::string& where) {
  if (stated.clauses.empty() || stated.clauses.size() > kMaxClauses)
    throw InputError(where, "a plan takes 1 to 3 clauses");
  // As the corpus animates it (idles_in_gap): a standing clause of a stated length takes the
  // idles beside it into itself, so it stands exactly that long; a timed last sit ends it.
  const auto timed_stand = [&stated](std::size_t c) {
    return c < stated.clauses.size() && stated.clauses[c].action == Action::kStand &&
           stated.clauses[c].duration_s > 0;
  };
  MotionPlan plan;
  double t = idles_in_gap(stated, 0) ? tables.idle_before_s : 0.0;
  const Meaning sourced = with_stand_up_sources(stated);  // "kneel; stand up": from the knees
  for (std::size_t c = 0; c < stated.clauses.size(); ++c) {
    PlannedClause planned;
    planned.stated = stated.clauses[c];
    planned.clause = completed_clause(sourced.clauses[c]);
    Clause& clause = planned.clause;
    const Clause keyed = table_clause(stated, c);  // what the tables are looked up by
    double span = 0;
    if (timed_stand(c)) {
      span = clause.duration_s;
    } else if (clause.duration_s > 0) {
      if (clause.count == 0) clause.count = tables.count_for_duration(keyed, clause.duration_s);
      span = tables.span_for_duration(keyed, clause.duration_s);
    } else {
      if (clause.count == 0) clause.count = tables.default_count(keyed);
      span = tables.span_for_count(keyed, clause.count);
    }
    if (c > 0 && idles_in_gap(stated, c)) t += tables.idle_between_s;
    planned.start_s = t;
    planned.end_s = t + span;
    t = planned.end_s;
    plan.clauses.push_back(planned);
  }
  plan.duration_s = t + (idles_in_gap(stated, stated.clauses.size()) ? tables.idle_after_s : 0.0);
  return plan;
}

MotionPlan plan_of_performance(const Performance& performance, double fps, Index frames) {
  MotionPlan plan;
  const Meaning sourced = with_stand_up_sources(performance.meaning);
  for (std::size_t c = 0; c < performance.meaning.clauses.size(); ++c) {
    PlannedClause planned;
    planned.clause = completed_clause(sourced.clauses[c]);
    planned.stated = performance.meaning.clauses[c];
    planned.start_s = performance.frames.at(c).begin / fps;
    planned.end_s = performance.frames.at(c).end / fps;
    plan.clauses.push_back(planned);
  }
  plan.duration_s = static_cast<double>(frames) / fps;
  return plan;
}

Matrix<float> plan_conditions(const MotionPlan& plan, double fps, Index frames) {
  const std::size_t n = plan.clauses.size();
  if (n > kMaxClauses) throw std::logic_error("plan_conditions: more than kMaxClauses clauses");
  Matrix<float> out = Matrix<float>::Zero(kPlanConditions, frames);
  const std::vector<Clause> conditioned = conditioned_clauses(plan);
  for (Index k = 0; k < frames; ++k) {
    const double s = static_cast<double>(k) / fps;
    // The clause the frame is in, or the one after the idle it is in (n: past the last).
    std::size_t next = 0;
    while (next < n && s >= plan.clauses[next].end_s) ++next;
    const bool in_clause = next < n && s >= plan.clauses[next].start_s;
    const Clause* current = in_clause ? &conditioned[next] : nullptr;
    const std::size_t following = in_clause ? next + 1 : next;
    const Clause* upcoming = following < n ? &conditioned[following] : nullptr;
    double start = 0, end = plan.duration_s;
    if (in_clause) {
      start = plan.clauses[next].start_s;
      end = plan.clauses[next].end_s;
    } else {
      start = next == 0 ? 0.0 : plan.clauses[next - 1].end_s;
      end = next < n ? plan.clauses[next].start_s : std::max(plan.duration_s, start + 1e-3);
    }
    const double length = std::max(end - start, 1e-3);
    const double p = std::clamp((s - start) / length, 0.0, 1.0);
    auto col = out.col(k);
    clause_features(current, col.segment(0, kClauseFeatures));
    clause_features(upcoming, col.segment(kClauseFeatures, kClauseFeatures));
    col(kInClauseRow) = in_clause ? 1 : 0;
    col(kInClauseRow + 1) = in_clause ? 0 : 1;
    col(kProgressRow) = static_cast<float>(p);
    col(kProgressRow + 1) = static_cast<float>((s - start) / 5);
    col(kProgressRow + 2) = static_cast<float>((end - s) / 5);
    col(kProgressRow + 3) = static_cast<float>(std::log(length / 2));
    const double count = current != nullptr ? current->count : 0;
    const double pi = std::numbers::pi;
    col(kCountPhaseRow) = static_cast<float>(std::sin(2 * pi * p * count));
    col(kCountPhaseRow + 1) = static_cast<float>(std::cos(2 * pi * p * count));
    col(kCountPhaseRow + 2) = static_cast<float>(std::sin(pi * p * count));
    col(kCountPhaseRow + 3) = static_cast<float>(std::cos(pi * p * count));
    col(kPhaseRow) = static_cast<float>(std::sin(2 * pi * p));
    col(kPhaseRow + 1) = static_cast<float>(std::cos(2 * pi * p));
    col(kPhaseRow + 2) = static_cast<float>(std::sin(pi * p));
    col(kPhaseRow + 3) = static_cast<float>(std::cos(pi * p));
    const std::size_t index = std::min(next, n - 1);
    if (n > 0 && next < n) col(kClauseIndexRow + static_cast<Index>(index)) = 1;
    col(kPastLastRow) = next >= n ? 1 : 0;
    col(kMotionProgressRow) =
        static_cast<float>(std::clamp(s / std::max(plan.duration_s, 1e-3), 0.0, 1.0));
  }
  return out;
}

}  // namespace jl2p::model
