// Not a benchmark: how far a controller's interpolation between exported trajectory points goes
// past the limits. Procedural motions (wave, walk, jog, jump, kick) are retargeted onto
// upper_body_11dof and humanoid_20dof at their frame rate, resampled to 12.5, 50, 100 and
// 200 Hz as `jl2p retarget --rate` does (jl2p/trajectory/resample.hpp), and drawn between the
// points as a controller would (trajectory/tests/hermite.hpp): a quintic through position,
// velocity and acceleration, and a cubic through position and velocity. Printed: the worst
// |velocity| and |acceleration| on those curves over the joint's limit, for the resampler and,
// beside it in the same run, the quadratic B-spline that resampled before (SplineDegree).
//   jl2p_interpolation_limits [--fps 12.5 --fps 20]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "hermite.hpp"
#include "jl2p/corpus/procedural.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/trajectory/resample.hpp"

namespace {

using namespace jl2p;

struct Worst {
  double velocity = 0.0, acceleration = 0.0;  // over the limit
  void take(const Worst& o) {
    velocity = std::max(velocity, o.velocity);
    acceleration = std::max(acceleration, o.acceleration);
  }
};

using Interpolant =
    std::function<Eigen::Vector3d(const Eigen::Vector3d&, const Eigen::Vector3d&, double, double)>;

// The worst ratio to the limits on the interpolant through every pair of neighbouring points.
Worst worst_between_points(const JointTrajectory& t, const Interpolant& curve) {
  Worst worst;
  constexpr int kPerInterval = 32;
  for (Eigen::Index j = 0; j < t.joint_count(); ++j) {
    const JointLimits& l = t.limits[static_cast<std::size_t>(j)];
    for (int s = 0; s + 1 < t.step_count(); ++s) {
      const double h =
          t.times_s[static_cast<std::size_t>(s + 1)] - t.times_s[static_cast<std::size_t>(s)];
      const Eigen::Vector3d from(t.positions(s, j), t.velocities(s, j), t.accelerations(s, j));
      const Eigen::Vector3d to(t.positions(s + 1, j), t.velocities(s + 1, j),
                               t.accelerations(s + 1, j));
      for (int k = 0; k <= kPerInterval; ++k) {
        const Eigen::Vector3d q = curve(from, to, h, static_cast<double>(k) / kPerInterval);
        worst.velocity = std::max(worst.velocity, std::abs(q[1]) / l.velocity);
        worst.acceleration = std::max(worst.acceleration, std::abs(q[2]) / l.acceleration);
      }
    }
  }
  return worst;
}

Meaning one_clause(Action action, int count) {
  Clause clause;
  clause.action = action;
  clause.count = count;
  Meaning meaning;
  meaning.clauses = {clause};
  return meaning;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Worst interpolated velocity and acceleration between exported points");
  std::vector<double> fps_list = {12.5, 20.0};
  app.add_option("--fps", fps_list, "Frame rates of the retargeted motions (the knots)");
  CLI11_PARSE(app, argc, argv);
  const std::filesystem::path robots = JL2P_CONFIG_DIR "/robots";
  const std::vector<std::pair<std::string, std::vector<Meaning>>> cases = {
      {"upper_body_11dof", {one_clause(Action::kWave, 4), one_clause(Action::kRaiseArms, 1)}},
      {"humanoid_20dof",
       {one_clause(Action::kWalk, 6), one_clause(Action::kJog, 8), one_clause(Action::kJump, 2),
        one_clause(Action::kKick, 1)}},
  };
  const std::vector<double> rates = {12.5, 50.0, 100.0, 200.0};
  std::printf(
      "| knots | export rate | quintic (p, v, a): worst acc / limit, cubic B-spline (now) | "
      "quadratic B-spline (before) | cubic (p, v): worst acc / limit, now | before | "
      "worst vel / limit, quintic now | before |\n");
  std::printf("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const double fps : fps_list) {
    std::vector<JointTrajectory> knots;
    std::mt19937_64 rng(11);
    for (const auto& [robot, meanings] : cases) {
      const Mapping mapping = load_mapping(robots / (robot + "_mapping.yaml"));
      for (const Meaning& meaning : meanings) {
        const Motion motion = animate(meaning, make_body(1700, rng), fps, rng).motion;
        knots.push_back(retarget_motion(mapping, motion, robot).ik.trajectory);
      }
    }
    for (const double rate : rates) {
      Worst quintic_now, quintic_before, cubic_now, cubic_before;
      for (const JointTrajectory& k : knots) {
        const JointTrajectory now = resample_within_limits(k, rate);
        const JointTrajectory before = resample_within_limits(k, rate, SplineDegree::kQuadratic);
        quintic_now.take(worst_between_points(now, testing::quintic_hermite));
        quintic_before.take(worst_between_points(before, testing::quintic_hermite));
        cubic_now.take(worst_between_points(now, testing::cubic_hermite));
        cubic_before.take(worst_between_points(before, testing::cubic_hermite));
      }
      std::printf("| %g Hz | %g Hz | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f |\n", fps, rate,
                  quintic_now.acceleration, quintic_before.acceleration, cubic_now.acceleration,
                  cubic_before.acceleration, quintic_now.velocity, quintic_before.velocity);
    }
  }
  return 0;
}
