// The executor: commands within limits by construction, faults stop the robot, the log is
// complete, dry runs are deterministic.
#include "jl2p/hw/trajectory_executor.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>
#include <stdexcept>

#include "jl2p/hw/execution_log.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "limit_breach.hpp"
#include "recording_hardware.hpp"
#include "sim/sim_hardware.hpp"

namespace jl2p::hw {
namespace {

using ::testing::HasSubstr;
using testing::limit_breach;
using testing::RecordingHardware;

// From `from` to `to` in `duration` seconds, starting and ending at rest: smoothstep
// (3 s^2 - 2 s^3) sampled at `steps` points, peak velocity 1.5 d / T, acceleration 6 d / T^2.
JointTrajectory move(const std::vector<std::string>& names, double from, double to, double duration,
                     int steps = 11) {
  JointTrajectory t;
  t.joint_names = names;
  t.positions.resize(steps, static_cast<int>(names.size()));
  for (int k = 0; k < steps; ++k) {
    const double s = static_cast<double>(k) / (steps - 1);
    t.times_s.push_back(s * duration);
    t.positions.row(k).setConstant(from + (3 * s * s - 2 * s * s * s) * (to - from));
  }
  return t;
}

// Two points: a jump to `to` at time `duration`.
JointTrajectory jump(const std::vector<std::string>& names, double from, double to,
                     double duration) {
  JointTrajectory t;
  t.joint_names = names;
  t.times_s = {0.0, duration};
  t.positions.resize(2, static_cast<int>(names.size()));
  t.positions.row(0).setConstant(from);
  t.positions.row(1).setConstant(to);
  return t;
}

// A sim behind a recorder, configured, with its executor.
struct Rig {
  Rig(std::vector<std::string> names, SimConfig sim_config, std::vector<JointLimits> limits,
      ExecutorConfig config, SafetyIo* safety = nullptr)
      : sim(names, std::move(sim_config), clock),
        recorder(sim),
        limits_(limits),
        executor(recorder, std::move(limits), config, clock, safety) {
    EXPECT_TRUE(recorder.configure());
  }
  ManualClock clock;
  SimHardware sim;
  RecordingHardware recorder;
  std::vector<JointLimits> limits_;
  TrajectoryExecutor executor;
};

SimConfig sim_for(std::size_t joints, double tau = 0.01, double vmax = 2.0) {
  SimConfig config;
  config.joints.assign(joints, SimJointParams{tau, vmax, 0.0});
  return config;
}

const JointLimits kLimits{-1.0, 1.0, 1.0, 10.0};  // rad, rad/s, rad/s^2

ExecutorConfig at_rate(double hz, StopMode mode = StopMode::kHold) {
  ExecutorConfig c;
  c.rate_hz = hz;
  c.stop_mode = mode;
  return c;
}

ExecutorConfig limiting(ExecutorConfig c) {
  c.allow_limiting = true;
  return c;
}

int count_events(const ExecutionReport& r, EventKind kind) {
  int n = 0;
  for (const auto& e : r.events) n += e.kind == kind ? 1 : 0;
  return n;
}

TEST(TrajectoryExecutor, PlaysATrajectoryToItsEnd) {
  Rig rig({"a", "b"}, sim_for(2), {kLimits, kLimits}, at_rate(100));
  const JointTrajectory t = move({"a", "b"}, 0.0, 0.5, 1.0);
  const ExecutionReport r = rig.executor.run(t);
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.cycles, 101);               // t = 0, 0.01, ..., 1.0
  EXPECT_NEAR(r.elapsed_s, 1.01, 1e-12);  // on the ManualClock: exactly 101 periods
  EXPECT_NEAR(r.achieved_rate_hz(), 100.0, 1e-9);
  EXPECT_EQ(r.log.rows(), 101u);
  EXPECT_EQ(rig.recorder.writes.back(), (std::vector<double>{0.5, 0.5}));
  EXPECT_NEAR(rig.recorder.writes[50][0], 0.25, 1e-9);  // the point at t = 0.5
  EXPECT_EQ(r.final_state, LifecycleState::kActive);    // hold: stays active at the end
  EXPECT_EQ(r.deadline_misses, 0);
  EXPECT_EQ(r.limited_commands, 0);
  EXPECT_EQ(r.position_clamped_commands, 0);
  EXPECT_LT(r.max_tracking_error, 0.01);
  EXPECT_EQ(count_events(r, EventKind::kStart), 1);
  EXPECT_EQ(count_events(r, EventKind::kCompleted), 1);
  // The report's peaks are those of the commands written: within limits, near the smoothstep's.
  ASSERT_EQ(r.joints.size(), 2u);
  EXPECT_EQ(limit_breach(rig.recorder.writes, {0.0, 0.0}, {kLimits, kLimits}, 0.01), "");
  EXPECT_TRUE(r.within_limits());
  EXPECT_NEAR(r.joints[0].max_velocity, 0.75, 0.02);
  EXPECT_LT(r.joints[0].max_acceleration, 6.0);  // the smoothstep's own: 3 rad/s^2
  EXPECT_EQ(r.joints[1].name, "b");
}

// Between its points the trajectory is a spline continuous in velocity: a coarse trajectory
// (12.5 Hz, as retarget writes by default) played at 200 Hz has no velocity corners.
TEST(TrajectoryExecutor, InterpolatesCoarseTrajectoriesWithoutVelocityCorners) {
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(200));
  const JointTrajectory t = move({"a"}, 0.0, 0.8, 2.0, 26);  // 25 steps of 80 ms
  const ExecutionReport r = rig.executor.run(t);
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.limited_commands, 0);
  // The smoothstep's own peak acceleration is 6 * 0.8 / 4 = 1.2 rad/s^2 (the spline through its
  // points is only continuous in velocity: up to about twice that); linear interpolation between
  // the points would step the velocity by up to 0.05 rad/s in one 5 ms cycle (10 rad/s^2).
  EXPECT_LT(r.joints[0].max_acceleration, 3.0);
  EXPECT_NEAR(r.joints[0].max_velocity, 0.6, 0.02);
}

TEST(TrajectoryExecutor, TorqueOffModeDeactivatesAtTheEndAndReleasesEnable) {
  FakeSafetyIo safety;
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100, StopMode::kTorqueOff), &safety);
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.2, 0.5));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
  EXPECT_EQ(safety.enable_history(), (std::vector<bool>{true, false}));
}

TEST(TrajectoryExecutor, LimitsTheTrajectoryCarriesTightenTheHardwares) {
  const JointLimits tight{-0.5, 0.4, 0.5, 10.0};
  JointTrajectory t = move({"a"}, 0.0, 0.9, 0.5);
  t.limits = {tight};
  {
    Rig rig({"a"}, sim_for(1, 0.0, 10.0), {kLimits}, at_rate(100));
    // Beyond the trajectory's own limits: refused before anything moves.
    try {
      rig.executor.run(t);
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("cannot be followed within the limits at 100 Hz: joint 'a'"));
    }
    EXPECT_TRUE(rig.recorder.writes.empty());
  }
  Rig rig({"a"}, sim_for(1, 0.0, 10.0), {kLimits}, limiting(at_rate(100)));
  const ExecutionReport r = rig.executor.run(t);
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(limit_breach(rig.recorder.writes, {0.0}, {tight}, 0.01), "");
  EXPECT_EQ(rig.recorder.writes.back()[0], 0.4);
  EXPECT_GT(r.limited_commands, 0);
  EXPECT_GT(r.position_clamped_commands, 0);
  EXPECT_EQ(r.joints[0].limits.velocity, 0.5);
  t.limits = {JointLimits{2.0, 3.0, 0.5, 1.0}};
  EXPECT_THROW(rig.executor.run(t), InputError);
}

TEST(TrajectoryExecutor, JointsTheTrajectoryDoesNotNameHoldTheirStart) {
  SimConfig sim = sim_for(2);
  sim.joints[1].initial_position = 0.3;
  Rig rig({"a", "b"}, sim, {kLimits, kLimits}, at_rate(100));
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 1.0));
  ASSERT_TRUE(r.completed()) << r.message;
  for (const auto& w : rig.recorder.writes) EXPECT_EQ(w[1], 0.3);
}

// A jump to 5 rad, far past the upper limit 1, played with limiting allowed: the command
// speeds up at the acceleration limit to the velocity limit, brakes in time and stops on the
// limit, never past it.
TEST(TrajectoryExecutor, LimitingAJumpAcceleratesCruisesAndBrakesOntoTheLimit) {
  Rig rig({"a"}, sim_for(1, 0.0, 10.0), {kLimits}, limiting(at_rate(100)));
  const ExecutionReport r = rig.executor.run(jump({"a"}, 0.0, 5.0, 0.01));
  ASSERT_TRUE(r.completed()) << r.message;
  const auto& w = rig.recorder.writes;
  EXPECT_EQ(limit_breach(w, {0.0}, {kLimits}, 0.01), "");
  EXPECT_EQ(w.back()[0], 1.0);
  // 1 rad at 1 rad/s with 0.1 s to speed up and 0.1 s to stop: about 1.1 s.
  EXPECT_NEAR(static_cast<double>(w.size()) * 0.01, 1.1, 0.05);
  EXPECT_NEAR(r.joints[0].max_velocity, 1.0, 1e-6);
  EXPECT_GT(r.limited_commands, 90);
  EXPECT_GT(r.position_clamped_commands, 0);
  EXPECT_EQ(count_events(r, EventKind::kMotionLimited), 1);
  EXPECT_EQ(count_events(r, EventKind::kPositionClamped), 1);
  EXPECT_TRUE(r.within_limits());
}

// What cannot be followed is refused before anything moves, naming the joint, time and figure.
TEST(TrajectoryExecutor, RefusesWhatItCannotFollowUnlessLimitingIsAllowed) {
  const auto refusal = [](const JointTrajectory& t, ExecutorConfig config) -> std::string {
    Rig rig({"a"}, sim_for(1), {kLimits}, config);
    try {
      rig.executor.check_fits(t);
      rig.executor.run(t);
    } catch (const InputError& e) {
      EXPECT_TRUE(rig.recorder.writes.empty());
      EXPECT_EQ(rig.recorder.activations, 0);
      return e.what();
    }
    return "";
  };
  // 0.05 rad in 0.1 s from rest: 14 rad/s^2 in the first cycle (the spline's 6 d / T^2 = 30).
  EXPECT_THAT(refusal(jump({"a"}, 0.0, 0.05, 0.1), at_rate(100)),
              HasSubstr("cannot be followed within the limits at 100 Hz: joint 'a' at t=0.01 s "
                        "needs an acceleration of 14, its limit is 10"));
  EXPECT_THAT(refusal(move({"a"}, 0.0, 0.9, 1.0), at_rate(100)),  // 1.35 rad/s at the middle
              HasSubstr("at t=0.25 s needs a velocity of 1.016, its limit is 1"));
  EXPECT_THAT(refusal(move({"a"}, 0.0, 1.5, 20.0), at_rate(100)),
              HasSubstr(", outside its limits [-1, 1]"));
  // Ending in motion (a velocity given at the last point) needs an acceleration to stop.
  JointTrajectory moving = jump({"a"}, 0.0, 0.5, 1.0);
  moving.velocities = Eigen::MatrixXd::Zero(2, 1);
  moving.velocities(1, 0) = 0.5;
  EXPECT_THAT(refusal(moving, at_rate(100)), HasSubstr("at t=1.01 s needs an acceleration of"));
  // The same ones with limiting allowed are played (limited); smooth ones are never refused.
  EXPECT_EQ(refusal(jump({"a"}, 0.0, 0.05, 0.1), limiting(at_rate(100))), "");
  EXPECT_EQ(refusal(moving, limiting(at_rate(100))), "");
  EXPECT_EQ(refusal(move({"a"}, 0.0, 0.5, 1.0), at_rate(100)), "");
}

TEST(TrajectoryExecutor, RefusesATrajectoryThatStartsAwayFromTheRobot) {
  SimConfig sim = sim_for(1);
  sim.joints[0].initial_position = -0.5;
  {
    Rig rig({"a"}, sim, {kLimits}, at_rate(100));
    const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.2, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kRefused);
    EXPECT_THAT(r.message, HasSubstr("the trajectory starts joint 'a' at 0, 0.5 from where it is"));
    EXPECT_TRUE(rig.recorder.writes.empty());
    EXPECT_EQ(rig.recorder.activations, 0);
  }
  Rig rig({"a"}, sim, {kLimits}, limiting(at_rate(100)));
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.2, 1.0));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(limit_breach(rig.recorder.writes, {-0.5}, {kLimits}, 0.01), "");
  EXPECT_EQ(rig.recorder.writes.back()[0], 0.2);
}

// A velocity column its positions contradict (scaled x20, or of the wrong sign) is refused
// before anything moves: the spline would take those velocities as its slopes. The true
// velocities pass.
TEST(TrajectoryExecutor, RefusesAVelocityColumnItsPositionsContradict) {
  Rig rig({"a"}, sim_for(1), {kLimits}, limiting(at_rate(100)));
  JointTrajectory t = move({"a"}, 0.0, 0.4, 2.0, 201);  // 10 ms steps: a tight bound
  t.velocities.resize(t.step_count(), 1);
  for (int k = 0; k < t.step_count(); ++k) {  // central differences: what the positions say
    const int before = std::max(k - 1, 0), after = std::min(k + 1, t.step_count() - 1);
    t.velocities(k, 0) =
        (t.positions(after, 0) - t.positions(before, 0)) /
        (t.times_s[static_cast<std::size_t>(after)] - t.times_s[static_cast<std::size_t>(before)]);
  }
  EXPECT_NO_THROW(rig.executor.check_fits(t));
  for (const double lie : {20.0, -1.0}) {
    JointTrajectory lying = t;
    lying.velocities *= lie;
    EXPECT_THAT(jl2p::testing::input_error_of([&] { rig.executor.check_fits(lying); }),
                HasSubstr("disagrees with its positions"))
        << lie;
  }
}

// The property the executor exists for: over random trajectories (sampled at 1 Hz to 1 kHz,
// with steps, spikes and jumps from the start pose, far outside the limits on purpose), random
// control rates, stop requests and faults, every command that reaches the hardware is within
// the position, velocity and acceleration limits (finite differences from rest at the start).
TEST(TrajectoryExecutor, NoCommandOutsideLimitsEverReachesTheHardware) {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long commands_checked = 0;
  int refused = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int joints = 1 + static_cast<int>(unit(rng) * 4);
    std::vector<std::string> names;
    std::vector<JointLimits> limits;
    SimConfig sim;
    for (int j = 0; j < joints; ++j) {
      names.push_back("j" + std::to_string(j));
      const double lower = -3.0 * unit(rng);
      const double upper = lower + 0.01 + 3.0 * unit(rng);
      limits.push_back({lower, upper, 0.05 + 5.0 * unit(rng), 0.5 + 50.0 * unit(rng)});
      sim.joints.push_back(
          {0.1 * unit(rng), 0.05 + 5.0 * unit(rng), lower + unit(rng) * (upper - lower)});
    }
    sim.noise_stddev = unit(rng) < 0.3 ? 0.01 : 0.0;
    sim.latency_s = unit(rng) < 0.3 ? 0.01 : 0.0;
    sim.seed = static_cast<std::uint64_t>(trial);
    if (unit(rng) < 0.2) sim.faults.stuck_joint = SimFaults::Stuck{0, 20};
    if (unit(rng) < 0.2) sim.faults.stop_answering_after_cycles = 30;
    ExecutorConfig config = limiting(at_rate(
        10.0 + 990.0 * unit(rng), unit(rng) < 0.5 ? StopMode::kHold : StopMode::kTorqueOff));
    config.tracking_tolerance = unit(rng) < 0.5 ? 100.0 : 0.2;

    // Sampled at 1 Hz to 1 kHz; each point random (a spike), or a step held for a while.
    JointTrajectory t;
    t.joint_names = names;
    const int steps = 2 + static_cast<int>(unit(rng) * 40);
    const double sample_period = std::pow(10.0, -3.0 * unit(rng));
    t.positions.resize(steps, joints);
    for (int k = 0; k < steps; ++k) {
      t.times_s.push_back(k * sample_period);
      for (int j = 0; j < joints; ++j) {
        const JointLimits& l = limits[static_cast<std::size_t>(j)];
        const double span = l.upper - l.lower;
        const bool hold = k > 0 && unit(rng) < 0.5;
        t.positions(k, j) = hold ? t.positions(k - 1, j) : l.lower - span + 3.0 * span * unit(rng);
      }
    }
    Rig rig(names, sim, limits, config);
    std::atomic<bool> stop{false};
    const long stop_after = unit(rng) < 0.3 ? static_cast<long>(unit(rng) * 200) : -1;
    rig.recorder.after_write = [&](std::size_t writes) {
      if (static_cast<long>(writes) == stop_after) stop = true;
    };
    const ExecutionReport r = rig.executor.run(t, &stop);
    if (r.outcome == ExecutionOutcome::kRefused) {
      // Only noise can put a measured start outside the limits here; then nothing moved.
      ASSERT_GT(sim.noise_stddev, 0.0) << r.message;
      ASSERT_TRUE(rig.recorder.writes.empty());
      ++refused;
      continue;
    }
    ASSERT_EQ(r.start_positions.size(), names.size());
    ASSERT_EQ(limit_breach(rig.recorder.writes, r.start_positions, limits, 1.0 / config.rate_hz),
              "")
        << "trial " << trial << ": " << to_string(r.outcome) << " at " << config.rate_hz << " Hz";
    ASSERT_TRUE(r.within_limits()) << "trial " << trial;
    commands_checked += static_cast<long>(rig.recorder.writes.size());
  }
  EXPECT_GT(commands_checked, 40000);
  EXPECT_LT(refused, 60);
}

TEST(TrajectoryExecutor, ABusThatStopsAnsweringIsDeactivatedAndTheLogIsComplete) {
  SimConfig sim = sim_for(2);
  sim.faults.stop_answering_after_cycles =
      20;  // reads 1 and 2: the start, before and after enabling
  FakeSafetyIo safety;
  Rig rig({"a", "b"}, sim, {kLimits, kLimits}, at_rate(100), &safety);
  const ExecutionReport r = rig.executor.run(move({"a", "b"}, 0.0, 0.5, 1.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kBusFault);
  EXPECT_THAT(r.message, HasSubstr("read failed: sim: the bus stopped answering"));
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
  EXPECT_EQ(rig.recorder.deactivations, 1);
  EXPECT_FALSE(safety.enabled());
  EXPECT_EQ(r.log.rows(), 18u);  // every cycle that was read
  EXPECT_EQ(rig.recorder.writes.size(), 18u);
  EXPECT_EQ(count_events(r, EventKind::kRetry), 2);  // 3 attempts in all
  EXPECT_EQ(r.events.back().kind, EventKind::kStopped);
  EXPECT_THAT(r.events.back().message, HasSubstr("deactivation reported a failure"));
  // The report says what was not confirmed: the drives may still be enabled.
  EXPECT_THAT(r.deactivation_failure, HasSubstr("the bus stopped answering"));
}

// A backend that retries by itself (Modbus: retries + 1 attempts per call) shares the
// executor's budget of max_attempts bus attempts instead of multiplying it: 2 per call and a
// budget of 3 make 2 calls (4 attempts), not 3 calls (6).
class SelfRetryingHardware final : public HardwareInterface {
 public:
  explicit SelfRetryingHardware(HardwareInterface& inner)
      : HardwareInterface(inner.joint_names()), inner_(inner) {}
  std::string describe() const override { return inner_.describe(); }
  int attempts_per_call() const override { return 2; }
  int reads = 0;

 protected:
  HardwareResult on_configure() override { return inner_.configure(); }
  HardwareResult on_activate() override { return inner_.activate(); }
  HardwareResult on_read(JointState& state) override {
    ++reads;
    return inner_.read(state);
  }
  HardwareResult on_write(const std::vector<double>& positions) override {
    return inner_.write(positions);
  }
  HardwareResult on_deactivate() override { return inner_.deactivate(); }

 private:
  HardwareInterface& inner_;
};

TEST(TrajectoryExecutor, ABackendsOwnRetriesCountAgainstTheExecutorsBudget) {
  SimConfig sim_config = sim_for(1);
  sim_config.faults.stop_answering_after_cycles = 20;
  ManualClock clock;
  SimHardware sim({"a"}, sim_config, clock);
  SelfRetryingHardware backend(sim);
  ASSERT_TRUE(backend.configure());
  ExecutorConfig config = at_rate(100);
  config.fault_deadline_s = 10.0;  // the attempts, not the time, end the retries here
  TrajectoryExecutor executor(backend, {kLimits}, config, clock);
  const ExecutionReport r = executor.run(move({"a"}, 0.0, 0.5, 1.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kBusFault);
  EXPECT_EQ(count_events(r, EventKind::kRetry), 1);  // the second call was the last
}

TEST(TrajectoryExecutor, ATransientFailureIsRetriedAndTheRunCompletes) {
  SimConfig sim = sim_for(1);
  sim.faults.transient_failure = SimFaults::Transient{10, 2};
  Rig rig({"a"}, sim, {kLimits}, at_rate(100));
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 1.0));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(count_events(r, EventKind::kRetry), 2);
  EXPECT_EQ(r.log.rows(), 101u);
}

// Hold mode: a controlled stop. Every joint brakes to rest at its acceleration limit (the
// commands stay within every limit), then holds.
TEST(TrajectoryExecutor, AStuckJointIsATrackingErrorAndTheRobotBrakesToAHold) {
  SimConfig sim = sim_for(2, 0.0, 5.0);
  sim.faults.stuck_joint = SimFaults::Stuck{1, 10};
  ExecutorConfig config = at_rate(100);
  config.tracking_tolerance = 0.05;
  Rig rig({"a", "b"}, sim, {kLimits, kLimits}, config);
  const ExecutionReport r = rig.executor.run(move({"a", "b"}, 0.0, 0.9, 2.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kTrackingError);
  EXPECT_THAT(r.message, HasSubstr("tracking error: joint 'b' measured"));
  EXPECT_THAT(r.message, HasSubstr("> tolerance 0.05"));
  EXPECT_EQ(r.final_state, LifecycleState::kActive);  // hold
  EXPECT_EQ(r.events.back().kind, EventKind::kStopped);
  EXPECT_THAT(r.events.back().message, HasSubstr("at rest, holding"));
  const auto& writes = rig.recorder.writes;
  EXPECT_EQ(limit_breach(writes, {0.0, 0.0}, {kLimits, kLimits}, 0.01), "");
  ASSERT_GE(writes.size(), 2u);
  EXPECT_EQ(writes.back(), writes[writes.size() - 2]);  // at rest
  EXPECT_LT(writes.back()[1], 0.9);                     // stopped, far from the end
  EXPECT_EQ(count_events(r, EventKind::kTrackingError), 1);
}

TEST(TrajectoryExecutor, ADriftingJointStopsWithTorqueOff) {
  SimConfig sim = sim_for(1);
  sim.faults.drifting_joint = SimFaults::Drift{0, 2.0, 5};
  FakeSafetyIo safety;
  ExecutorConfig config = at_rate(100, StopMode::kTorqueOff);
  config.tracking_tolerance = 0.1;
  Rig rig({"a"}, sim, {kLimits}, config, &safety);
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.0, 2.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kTrackingError);
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
  EXPECT_FALSE(safety.enabled());
  EXPECT_LT(r.cycles, 20);  // 0.1 rad at 2 rad/s: caught within 0.06 s of the fault
}

TEST(TrajectoryExecutor, EstopStopsInTheCycleItIsSeen) {
  for (StopMode mode : {StopMode::kHold, StopMode::kTorqueOff}) {
    FakeSafetyIo safety;
    safety.press_estop_after_reads(10);  // read 1 is at start: pressed in cycle 9
    Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100, mode), &safety);
    const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kEstop);
    EXPECT_THAT(r.message, HasSubstr("e-stop pressed"));
    const auto& writes = rig.recorder.writes;
    if (mode == StopMode::kHold) {
      // 9 cycles of motion, then braking from about 0.13 rad/s at 10 rad/s^2: 2 cycles.
      EXPECT_EQ(limit_breach(writes, {0.0}, {kLimits}, 0.01), "");
      ASSERT_GE(writes.size(), 11u);
      EXPECT_LE(writes.size(), 13u);
      EXPECT_EQ(writes.back(), writes[writes.size() - 2]);
      EXPECT_EQ(r.final_state, LifecycleState::kActive);
    } else {
      EXPECT_EQ(r.cycles, 10);
      EXPECT_EQ(writes.size(), 9u);  // nothing written after the e-stop
      EXPECT_EQ(r.final_state, LifecycleState::kInactive);
      EXPECT_FALSE(safety.enabled());
    }
  }
}

TEST(TrajectoryExecutor, AnUnreadableEstopLineCountsAsPressed) {
  FakeSafetyIo safety;
  safety.fail_reads_after(3);
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100, StopMode::kTorqueOff), &safety);
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 1.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kEstop);
  EXPECT_THAT(r.message, HasSubstr("e-stop line could not be read (treated as pressed)"));
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
}

TEST(TrajectoryExecutor, RefusesToStartWhenNothingMayMove) {
  {
    FakeSafetyIo safety;
    safety.press_estop();
    Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100), &safety);
    const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kRefused);
    EXPECT_EQ(rig.recorder.activations, 0);
    EXPECT_TRUE(safety.enable_history().empty());
  }
  {
    SimConfig sim = sim_for(1);
    sim.joints[0].initial_position = 1.5;  // outside [-1, 1]
    Rig rig({"a"}, sim, {kLimits}, at_rate(100));
    const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kRefused);
    EXPECT_THAT(r.message, HasSubstr("joint 'a' is at 1.5, outside its limits [-1, 1]"));
    EXPECT_TRUE(rig.recorder.writes.empty());
  }
  {
    ManualClock clock;
    SimHardware sim({"a"}, sim_for(1), clock);  // never configured
    TrajectoryExecutor executor(sim, {kLimits}, at_rate(100), clock);
    const ExecutionReport r = executor.run(move({"a"}, 0.0, 0.5, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kRefused);
    EXPECT_THAT(r.message, HasSubstr("must be configured and inactive"));
  }
}

TEST(TrajectoryExecutor, RejectsTrajectoriesLimitsAndRatesThatDoNotFit) {
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100));
  try {
    rig.executor.run(move({"z"}, 0.0, 0.5, 1.0));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint 'z' is not a joint of the hardware (a)"));
  }
  JointTrajectory backwards = move({"a"}, 0.0, 0.5, 1.0);
  backwards.times_s[3] = backwards.times_s[2];
  EXPECT_THROW(rig.executor.run(backwards), InputError);
  EXPECT_TRUE(rig.recorder.writes.empty());

  ManualClock clock;
  SimHardware sim({"a"}, sim_for(1), clock);
  EXPECT_THROW(TrajectoryExecutor(sim, {JointLimits{-1.0, 1.0}}, at_rate(100), clock), InputError);
  EXPECT_THROW(TrajectoryExecutor(sim, {JointLimits{-1.0, 1.0, 1.0}}, at_rate(100), clock),
               InputError);  // no acceleration limit
  EXPECT_THROW(TrajectoryExecutor(sim, {JointLimits{1.0, -1.0, 1.0, 1.0}}, at_rate(100), clock),
               InputError);
  EXPECT_THROW(TrajectoryExecutor(sim, {kLimits, kLimits}, at_rate(100), clock), InputError);
  // Control rates outside [10, 2000] Hz: a slow loop's steps would be too coarse to be safe.
  for (const double hz : {0.0, 0.5, 9.99, 2000.1, 1e9, std::nan("")}) {
    try {
      TrajectoryExecutor(sim, {kLimits}, at_rate(hz), clock);
      ADD_FAILURE() << hz;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("rate_hz must be in [10, 2000] Hz")) << hz;
    }
  }
}

TEST(TrajectoryExecutor, DryRunsAreDeterministicAndTheLogReadsBack) {
  jl2p::testing::TempDir dir;
  std::string logs[2];
  for (int i = 0; i < 2; ++i) {
    SimConfig sim = sim_for(2, 0.03, 1.0);
    sim.noise_stddev = 0.002;
    sim.latency_s = 0.01;
    sim.seed = 99;
    Rig rig({"a", "b"}, sim, {kLimits, kLimits}, at_rate(200));
    const auto path = dir / ("log" + std::to_string(i) + ".csv");
    ExecutionLogFile log(path, Overwrite::kRefuse);
    const ExecutionReport r = rig.executor.run(move({"a", "b"}, 0.0, 0.6, 1.0), nullptr, &log);
    ASSERT_TRUE(r.completed()) << r.message;
    log.finish(r);
    EXPECT_EQ(r.log.rows(), 0u);  // streamed, not kept
    EXPECT_EQ(log.rows(), r.log_rows);
    ExecutionLogFile again(path, Overwrite::kRefuse);
    EXPECT_THROW(again.begin("sim", {"a", "b"}, 200.0), InputError);  // never replaced silently
    logs[i] = read_file(path);
    const NumericTable table = read_numeric_csv(path);
    EXPECT_EQ(table.columns,
              (std::vector<std::string>{"time_s", "event", "cmd_a", "cmd_b", "meas_a", "meas_b"}));
    ASSERT_EQ(static_cast<long>(table.rows.size()), r.log_rows);
    // The first row's event: the start, or (the measured start is noisy) the first command
    // held back on its way to the trajectory's first point.
    EXPECT_THAT(table.rows[0][1], ::testing::AnyOf(static_cast<double>(EventKind::kStart),
                                                   static_cast<double>(EventKind::kMotionLimited)));
    EXPECT_EQ(table.rows.back()[2], 0.6);
    // The noisy measured start is 5 cycles of approach from the trajectory's first point, then
    // the 201 cycles of its 1 s.
    EXPECT_THAT(logs[i], HasSubstr("start: reached the trajectory's start in 0.025 s"));
    EXPECT_THAT(logs[i], HasSubstr("\n# outcome: completed; cycles: 207; deadline_misses: 0\n"));
  }
  EXPECT_EQ(logs[0], logs[1]);
  EXPECT_THAT(logs[0], HasSubstr("# event: cycle 0 t=0 s start: playing 11 steps"));
}

// A trajectory that starts a little away from the joints (within the tracking tolerance) is
// approached first, within the limits, and then played on its own clock: no command of the
// trajectory itself is limited, and its timing is kept.
TEST(TrajectoryExecutor, AStartAwayFromTheJointsIsApproachedThenPlayedOnTime) {
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100));
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.1, 0.5, 1.0));  // the joint is at 0
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.limited_commands, 0);
  EXPECT_EQ(count_events(r, EventKind::kMotionLimited), 0);
  double approach_s = -1;
  for (const ExecutionEvent& e : r.events) {
    const auto at = e.message.find("reached the trajectory's start in ");
    if (at != std::string::npos) approach_s = std::stod(e.message.substr(at + 34));
  }
  // 0.1 rad at 10 rad/s^2 (the velocity limit 1 rad/s is not reached): 2 sqrt(0.1 / 10) = 0.2 s.
  EXPECT_GT(approach_s, 0.19);
  EXPECT_LT(approach_s, 0.3);
  EXPECT_EQ(r.cycles, std::lround(approach_s * 100) + 101);  // then the 1 s at 100 Hz
  EXPECT_TRUE(r.within_limits());
}

// Without a log sink, the in-memory log keeps its first kMaxRows rows: a day-long run does not
// grow without bound.
TEST(TrajectoryExecutor, TheInMemoryLogIsBounded) {
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(1000));
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 100.0));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.log.rows(), ExecutionLog::kMaxRows);
  EXPECT_EQ(r.log_rows, 100001);
  EXPECT_EQ(r.log.dropped_rows, 100001 - static_cast<long>(ExecutionLog::kMaxRows));
  EXPECT_NEAR(r.last_time_s, 100.0, 1e-9);
}

TEST(TrajectoryExecutor, RunsInRealTimeOnTheSteadyClock) {
  SteadyClock clock;
  SimHardware sim({"a"}, sim_for(1), clock);
  ASSERT_TRUE(sim.configure());
  TrajectoryExecutor executor(sim, {kLimits}, at_rate(200), clock);
  const double begin = clock.now_s();
  const ExecutionReport r = executor.run(move({"a"}, 0.0, 0.002, 0.05));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.cycles, 11);
  EXPECT_GE(clock.now_s() - begin, 0.05);  // the loop waited for each period
  EXPECT_GE(r.elapsed_s, 0.055 - 1e-12);   // 11 periods of 5 ms
  EXPECT_LE(r.achieved_rate_hz(), 200.0 + 1e-9);
}

// A robot computer up for weeks: its steady clock reads millions of seconds, where one rounding
// step is 1e-10 s (at 1e6 s; 7e-9 s at 3.7e7 s). The elapsed time is still N periods, and the
// achieved rate not above the rate.
TEST(TrajectoryExecutor, TheElapsedTimeIsExactAfterWeeksOfUptime) {
  for (const double uptime_s : {0.0, 1e6 + 0.3, 3.7e7 + 0.123}) {
    ManualClock clock(uptime_s);
    SimHardware sim({"a"}, sim_for(1), clock);
    ASSERT_TRUE(sim.configure());
    TrajectoryExecutor executor(sim, {kLimits}, at_rate(200), clock);
    const ExecutionReport r = executor.run(move({"a"}, 0.0, 0.002, 0.05));
    ASSERT_TRUE(r.completed()) << r.message;
    EXPECT_EQ(r.cycles, 11);
    EXPECT_NEAR(r.elapsed_s, 0.055, 1e-15) << "uptime " << uptime_s << " s";
    EXPECT_LE(r.achieved_rate_hz(), 200.0 + 1e-9) << "uptime " << uptime_s << " s";
  }
}

// A stop request mid-run (Ctrl-C, a new command): the command velocity comes down to zero at
// the acceleration limit, positions stay within limits, then the robot holds where it stopped.
TEST(TrajectoryExecutor, AStopRequestBrakesWithinTheAccelerationLimitAndHolds) {
  const JointLimits limits{-1.0, 1.0, 1.0, 4.0};  // rad, rad/s, rad/s^2
  Rig rig({"a"}, sim_for(1, 0.0, 10.0), {limits}, at_rate(100));
  std::atomic<bool> stop{false};
  rig.recorder.after_write = [&](std::size_t writes) {
    if (writes == 80) stop = true;
  };
  // 0 -> 0.9 rad in 2 s: at most 0.675 rad/s and 1.35 rad/s^2.
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.9, 2.0, 21), &stop);
  EXPECT_EQ(r.outcome, ExecutionOutcome::kStopRequested) << r.message;
  EXPECT_EQ(r.final_state, LifecycleState::kActive);
  const auto& w = rig.recorder.writes;
  EXPECT_EQ(limit_breach(w, {0.0}, {limits}, 0.01), "");
  // From v at 4 rad/s^2: at rest after about v / 0.04 braking cycles, v^2 / 2a further on.
  const double v = (w[79][0] - w[78][0]) / 0.01;
  ASSERT_GT(v, 0.5);
  EXPECT_LE(w.size(), 80u + static_cast<std::size_t>(std::ceil(v / 0.04)) + 1);
  EXPECT_EQ(w[w.size() - 1][0], w[w.size() - 2][0]);
  EXPECT_NEAR(w.back()[0] - w[79][0], v * v / (2 * 4.0), 0.01);
  EXPECT_LT(w.back()[0], 0.75);
  EXPECT_EQ(count_events(r, EventKind::kStopped), 2);  // braking, then at rest

  // The hardware still holds: the next run continues from there without toggling the torque.
  stop = false;
  rig.recorder.after_write = nullptr;
  const double held = w.back()[0];
  const ExecutionReport next = rig.executor.run(move({"a"}, held, 0.0, 2.0));
  ASSERT_TRUE(next.completed()) << next.message;
  EXPECT_EQ(rig.recorder.activations, 1);
  EXPECT_NEAR(next.start_positions[0], held, 1e-9);
}

// One joint on a test double: it settles `settle` rad when enabled, sags `sag` rad below the
// command it holds, may stall the clock once, and may fail its deactivation. Records the clock
// time of every write.
class SaggingJoint final : public HardwareInterface {
 public:
  SaggingJoint(ManualClock& clock, double position)
      : HardwareInterface({"a"}), clock_(clock), position_(position) {}
  std::string describe() const override { return "sagging joint"; }
  double settle = 0.0;
  double sag = 0.0;
  long stall_at_write = -1;  // this write takes 0.1 s of clock time
  bool fail_deactivate = false;
  std::vector<double> writes;
  std::vector<double> write_times;

 protected:
  HardwareResult on_configure() override { return HardwareResult::success(); }
  HardwareResult on_activate() override {
    position_ -= settle;
    return HardwareResult::success();
  }
  HardwareResult on_read(JointState& state) override {
    state.positions = {position_};
    return HardwareResult::success();
  }
  HardwareResult on_write(const std::vector<double>& command) override {
    if (static_cast<long>(writes.size()) == stall_at_write) clock_.advance_s(0.1);
    writes.push_back(command[0]);
    write_times.push_back(clock_.now_s());
    position_ = command[0] - sag;
    return HardwareResult::success();
  }
  HardwareResult on_deactivate() override {
    return fail_deactivate ? HardwareResult::failure("disable write timed out")
                           : HardwareResult::success();
  }

 private:
  ManualClock& clock_;
  double position_;
};

// A SaggingJoint, configured, with its executor.
struct SaggingRig {
  explicit SaggingRig(double position, ExecutorConfig config = at_rate(200))
      : joint(clock, position), executor(joint, {kLimits}, config, clock) {
    EXPECT_TRUE(joint.configure());
  }
  ManualClock clock;
  SaggingJoint joint;
  TrajectoryExecutor executor;
};

std::vector<std::vector<double>> as_rows(const std::vector<double>& values) {
  std::vector<std::vector<double>> rows;
  for (const double v : values) rows.push_back({v});
  return rows;
}

// The first command starts from where the joint is after enabling (here it settles 0.03 rad),
// not from the reading before: a step of 0.03 rad in 5 ms would be 6 rad/s.
TEST(TrajectoryExecutor, TheFirstCommandStartsFromThePositionAfterEnabling) {
  SaggingRig rig(0.5);
  rig.joint.settle = 0.03;
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.5, 0.6, 1.0));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_DOUBLE_EQ(r.start_positions[0], 0.47);
  EXPECT_EQ(limit_breach(as_rows(rig.joint.writes), {0.47}, {kLimits}, 0.005), "");
}

// A second run on hardware still holding the first one's end starts from the command the
// servo holds, not from its sagging measurement (0.02 rad below: a step of 4 rad/s at 200 Hz).
TEST(TrajectoryExecutor, ASecondRunContinuesFromTheHeldCommand) {
  SaggingRig rig(0.0);
  rig.joint.sag = 0.02;
  ASSERT_TRUE(rig.executor.run(move({"a"}, 0.0, 0.5, 1.0)).completed());
  const double held = rig.joint.writes.back();
  const std::size_t first_of_second = rig.joint.writes.size();
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.5, 0.2, 1.0));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.start_positions[0], held);
  const std::vector<double> second(rig.joint.writes.begin() + static_cast<long>(first_of_second),
                                   rig.joint.writes.end());
  EXPECT_EQ(limit_breach(as_rows(second), {held}, {kLimits}, 0.005), "");
}

// A cycle that ends 0.1 s late is not caught up by running the next ones back to back: every
// write stays at least one period after the one before.
TEST(TrajectoryExecutor, ALateCycleIsNotCaughtUp) {
  SaggingRig rig(0.0);
  rig.joint.stall_at_write = 50;
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 1.0));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.deadline_misses, 1);
  for (std::size_t k = 1; k < rig.joint.write_times.size(); ++k) {
    EXPECT_GE(rig.joint.write_times[k] - rig.joint.write_times[k - 1], 0.005 - 1e-9)
        << "write " << k;
  }
  EXPECT_NEAR(r.elapsed_s, 0.1 + 201 * 0.005, 1e-9);
}

// Torque off at the end that the drive does not confirm is not "completed".
TEST(TrajectoryExecutor, AFailedTorqueOffAtTheEndIsABusFault) {
  SaggingRig rig(0.0, at_rate(100, StopMode::kTorqueOff));
  rig.joint.fail_deactivate = true;
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.2, 0.5));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kBusFault);
  EXPECT_THAT(r.message,
              HasSubstr("but the hardware could not be deactivated: disable write timed out"));
}

// Whatever is thrown while the drives are on (here by the log sink) leaves them off.
TEST(TrajectoryExecutor, AnExceptionInTheLoopTurnsTheTorqueOff) {
  struct ThrowingSink final : ExecutionLogSink {
    void begin(const std::string&, const std::vector<std::string>&, double) override {}
    void row(double, EventKind, const std::vector<double>&, const std::vector<double>&) override {
      if (++rows == 5) throw std::runtime_error("disk gone");
    }
    void event(const ExecutionEvent&) override {}
    int rows = 0;
  } sink;
  FakeSafetyIo safety;
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100), &safety);
  EXPECT_THROW(rig.executor.run(move({"a"}, 0.0, 0.5, 1.0), nullptr, &sink), std::runtime_error);
  EXPECT_EQ(rig.recorder.state(), LifecycleState::kInactive);
  EXPECT_EQ(rig.recorder.deactivations, 1);
  EXPECT_FALSE(safety.enabled());
}

TEST(TrajectoryExecutor, AStopRequestedBeforeTheStartMovesNothing) {
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100));
  const std::atomic<bool> stop{true};
  const ExecutionReport r = rig.executor.run(move({"a"}, 0.0, 0.5, 1.0), &stop);
  EXPECT_EQ(r.outcome, ExecutionOutcome::kStopRequested);
  EXPECT_TRUE(rig.recorder.writes.empty());
  EXPECT_EQ(rig.recorder.activations, 0);
}

}  // namespace
}  // namespace jl2p::hw
