// What the checker's files share (checker.cpp: measuring, locomotion, jumps and the whole-body
// actions and the split search; arm_checks.cpp; body_checks.cpp): the verdict a check builds,
// and the entry points of the arm and trunk actions' measures and checks. Internal to
// jl2p_checker.
#pragma once

#include <array>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/checker/checker.hpp"

namespace jl2p::checks {

// The first requirement a clause fails, named.
class Verdict {
 public:
  explicit Verdict(const Clause& clause) : action_(action_name(clause.action)) {}
  void require(bool ok, const std::string& what) {
    if (!ok && result_.reason.empty()) result_.reason = std::string(action_) + ": " + what;
  }
  CheckResult result() {
    result_.satisfied = result_.reason.empty();
    return result_;
  }

 private:
  std::string_view action_;
  CheckResult result_;
};

// A number as a reason prints it: 3 significant digits.
inline std::string number(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

// Which hands a side asks for: left, right.
inline std::array<bool, 2> hands_of(Side side) {
  return {side == Side::kLeft || side == Side::kBoth, side == Side::kRight || side == Side::kBoth};
}

// Number of turning points of `signal` that are more than `step` away from the previous one.
inline int count_extremes(const std::vector<double>& signal, double step) {
  if (signal.empty()) return 0;
  int extremes = 0;
  int direction = 0;  // +1 rising, -1 falling, 0 not yet moved by `step`
  double high = signal.front();
  double low = signal.front();
  double anchor = signal.front();
  for (const double v : signal) {
    if (direction == 0) {
      high = std::max(high, v);
      low = std::min(low, v);
      if (high - low > step) {
        direction = v == high ? 1 : -1;
        anchor = v;
      }
    } else if (direction == 1) {
      if (v > anchor) {
        anchor = v;
      } else if (anchor - v > step) {
        ++extremes;
        direction = -1;
        anchor = v;
      }
    } else {
      if (v < anchor) {
        anchor = v;
      } else if (v - anchor > step) {
        ++extremes;
        direction = 1;
        anchor = v;
      }
    }
  }
  return extremes;
}

// arm_checks.cpp: fills `m.arm` for [begin, end) (from the hips' own facing, not the facing
// heading of the hips and shoulders, which a look or a crossed point turns); judges point, reach,
// wipe, throw, punch, clap, stretch, nod and look; how long such a clause lasted (0 for one that
// takes no duration).
void measure_arms(const Motion& motion, int begin, int end, const BodyEstimate& body,
                  MotionMeasurements& m);
void check_arm_action(const MotionMeasurements& m, const Clause& clause, const BodyEstimate& body,
                      const ShownParts& shown, Verdict& verdict);
double arm_action_duration_s(const MotionMeasurements& m, Action action);

// body_checks.cpp: the same for pick up, lift, bend, sit and stand up (`m.trunk`).
void measure_trunk(const Motion& motion, int begin, int end, const BodyEstimate& body,
                   const std::vector<double>& heading, MotionMeasurements& m);
void check_trunk_action(const MotionMeasurements& m, const Clause& clause, const ShownParts& shown,
                        Verdict& verdict);
double trunk_action_duration_s(const MotionMeasurements& m, Action action);

}  // namespace jl2p::checks
