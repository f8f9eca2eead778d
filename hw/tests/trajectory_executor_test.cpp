// The executor: commands within limits by construction, faults stop the robot, the log is
// complete, dry runs are deterministic.
#include "jl2p/hw/trajectory_executor.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "jl2p/hw/sim_hardware.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "recording_hardware.hpp"

namespace jl2p::hw {
namespace {

using ::testing::HasSubstr;
using testing::RecordingHardware;

JointTrajectory ramp(const std::vector<std::string>& names, double from, double to, double duration,
                     int steps = 11) {
  JointTrajectory t;
  t.joint_names = names;
  t.positions.resize(steps, static_cast<int>(names.size()));
  for (int k = 0; k < steps; ++k) {
    const double s = static_cast<double>(k) / (steps - 1);
    t.times_s.push_back(s * duration);
    t.positions.row(k).setConstant(from + s * (to - from));
  }
  return t;
}

// A sim behind a recorder, configured, with its executor.
struct Rig {
  Rig(std::vector<std::string> names, SimConfig sim_config, std::vector<JointLimits> limits,
      ExecutorConfig config, SafetyIo* safety = nullptr)
      : sim(names, std::move(sim_config), clock), recorder(sim), limits_(limits),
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

const JointLimits kLimits{-1.0, 1.0, 1.0};

ExecutorConfig at_rate(double hz, StopMode mode = StopMode::kHold) {
  ExecutorConfig c;
  c.rate_hz = hz;
  c.stop_mode = mode;
  return c;
}

int count_events(const ExecutionReport& r, EventKind kind) {
  int n = 0;
  for (const auto& e : r.events) n += e.kind == kind ? 1 : 0;
  return n;
}

TEST(TrajectoryExecutor, PlaysATrajectoryToItsEnd) {
  Rig rig({"a", "b"}, sim_for(2), {kLimits, kLimits}, at_rate(100));
  const ExecutionReport r = rig.executor.run(ramp({"a", "b"}, 0.0, 0.5, 1.0));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.cycles, 101);  // t = 0, 0.01, ..., 1.0
  EXPECT_NEAR(r.elapsed_s, 1.01, 1e-12);  // on the ManualClock: exactly 101 periods
  EXPECT_NEAR(r.achieved_rate_hz(), 100.0, 1e-9);
  EXPECT_EQ(r.log.rows(), 101u);
  EXPECT_EQ(rig.recorder.writes.back(), (std::vector<double>{0.5, 0.5}));
  EXPECT_NEAR(rig.recorder.writes[50][0], 0.25, 1e-12);  // linear interpolation at t = 0.5
  EXPECT_EQ(r.final_state, LifecycleState::kActive);     // hold: stays active at the end
  EXPECT_EQ(r.deadline_misses, 0);
  EXPECT_EQ(r.velocity_limited_commands, 0);
  EXPECT_LT(r.max_tracking_error, 0.01);
  EXPECT_EQ(count_events(r, EventKind::kStart), 1);
  EXPECT_EQ(count_events(r, EventKind::kCompleted), 1);
}

TEST(TrajectoryExecutor, TorqueOffModeDeactivatesAtTheEndAndReleasesEnable) {
  FakeSafetyIo safety;
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100, StopMode::kTorqueOff), &safety);
  const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.2, 0.5));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
  EXPECT_EQ(safety.enable_history(), (std::vector<bool>{true, false}));
}

TEST(TrajectoryExecutor, LimitsTheTrajectoryCarriesTightenTheHardwares) {
  Rig rig({"a"}, sim_for(1, 0.0, 10.0), {kLimits}, at_rate(100));
  JointTrajectory t = ramp({"a"}, 0.0, 0.9, 0.5);
  t.limits = {JointLimits{-0.5, 0.4, 0.5}};
  const ExecutionReport r = rig.executor.run(t);
  ASSERT_TRUE(r.completed()) << r.message;
  for (const auto& w : rig.recorder.writes) EXPECT_LE(w[0], 0.4);
  EXPECT_EQ(rig.recorder.writes.back()[0], 0.4);
  EXPECT_EQ(rig.recorder.writes.size(), 81u);  // 0.4 rad at 0.5 rad/s, 100 Hz
  t.limits = {JointLimits{2.0, 3.0, 0.5}};
  EXPECT_THROW(rig.executor.run(t), InputError);
}

TEST(TrajectoryExecutor, JointsTheTrajectoryDoesNotNameHoldTheirStart) {
  SimConfig sim = sim_for(2);
  sim.joints[1].initial_position = 0.3;
  Rig rig({"a", "b"}, sim, {kLimits, kLimits}, at_rate(100));
  const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.5, 0.5));
  ASSERT_TRUE(r.completed()) << r.message;
  for (const auto& w : rig.recorder.writes) EXPECT_EQ(w[1], 0.3);
}

TEST(TrajectoryExecutor, LimitsStepsAndPositionsAndFinishesAtTheClampedEnd) {
  // Jump to 5 rad at once: commands ramp at 1 rad/s and stop at the upper limit 1.
  JointTrajectory jump = ramp({"a"}, 0.0, 5.0, 0.01, 2);
  Rig rig({"a"}, sim_for(1, 0.0, 10.0), {kLimits}, at_rate(100));
  const ExecutionReport r = rig.executor.run(jump);
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(rig.recorder.writes.size(), 101u);  // 100 steps of 0.01 rad, then at the limit
  EXPECT_EQ(rig.recorder.writes.back()[0], 1.0);
  EXPECT_GT(r.velocity_limited_commands, 90);
  EXPECT_GT(r.position_limited_commands, 0);
  EXPECT_EQ(count_events(r, EventKind::kVelocityLimited), 1);
  EXPECT_EQ(count_events(r, EventKind::kPositionLimited), 1);
}

// The property the executor exists for: over random trajectories, many of them violating the
// limits on purpose, and with faults injected, every command that reaches the hardware is
// within the position limits and within one velocity-limited step of the previous command
// (the first one: of the measured start position).
TEST(TrajectoryExecutor, NoCommandOutsideLimitsEverReachesTheHardware) {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long commands_checked = 0;
  int refused = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int joints = 1 + static_cast<int>(unit(rng) * 4);
    std::vector<std::string> names;
    std::vector<JointLimits> limits;
    SimConfig sim;
    for (int j = 0; j < joints; ++j) {
      names.push_back("j" + std::to_string(j));
      const double lower = -3.0 * unit(rng);
      const double upper = lower + 0.01 + 3.0 * unit(rng);
      limits.push_back({lower, upper, 0.05 + 5.0 * unit(rng)});
      sim.joints.push_back({0.1 * unit(rng), 0.05 + 5.0 * unit(rng),
                            lower + unit(rng) * (upper - lower)});
    }
    sim.noise_stddev = unit(rng) < 0.3 ? 0.01 : 0.0;
    sim.latency_s = unit(rng) < 0.3 ? 0.01 : 0.0;
    sim.seed = static_cast<std::uint64_t>(trial);
    if (unit(rng) < 0.2) sim.faults.stuck_joint = SimFaults::Stuck{0, 20};
    if (unit(rng) < 0.2) sim.faults.stop_answering_after_cycles = 30;
    ExecutorConfig config = at_rate(50.0 + 450.0 * unit(rng),
                                    unit(rng) < 0.5 ? StopMode::kHold : StopMode::kTorqueOff);
    config.tracking_tolerance = unit(rng) < 0.5 ? 100.0 : 0.2;

    // Random times; positions a random walk with big jumps well outside the limits.
    JointTrajectory t;
    t.joint_names = names;
    const int steps = 2 + static_cast<int>(unit(rng) * 30);
    t.positions.resize(steps, joints);
    double time = 0.0;
    for (int k = 0; k < steps; ++k) {
      t.times_s.push_back(time);
      time += 0.001 + 0.2 * unit(rng);
      for (int j = 0; j < joints; ++j) {
        const JointLimits& l = limits[static_cast<std::size_t>(j)];
        const double span = l.upper - l.lower;
        t.positions(k, j) = l.lower - span + 3.0 * span * unit(rng);
      }
    }
    Rig rig(names, sim, limits, config);
    const ExecutionReport r = rig.executor.run(t);
    if (r.outcome == ExecutionOutcome::kRefused) {
      // Only noise can put a measured start outside the limits here; then nothing moved.
      ASSERT_GT(sim.noise_stddev, 0.0) << r.message;
      ASSERT_TRUE(rig.recorder.writes.empty());
      ++refused;
      continue;
    }
    const double period = 1.0 / config.rate_hz;
    ASSERT_EQ(r.start_positions.size(), names.size());
    std::vector<double> previous = r.start_positions;
    for (const auto& command : rig.recorder.writes) {
      for (int j = 0; j < joints; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        const JointLimits& l = limits[jj];
        ASSERT_GE(command[jj], l.lower) << "trial " << trial << " joint " << j;
        ASSERT_LE(command[jj], l.upper) << "trial " << trial << " joint " << j;
        ASSERT_LE(std::abs(command[jj] - previous[jj]), l.velocity * period * (1.0 + 1e-12))
            << "trial " << trial << " joint " << j;
      }
      previous = command;
      ++commands_checked;
    }
  }
  EXPECT_GT(commands_checked, 10000);
  EXPECT_LT(refused, 20);
}

TEST(TrajectoryExecutor, ABusThatStopsAnsweringIsDeactivatedAndTheLogIsComplete) {
  SimConfig sim = sim_for(2);
  sim.faults.stop_answering_after_cycles = 20;  // read 1 is the start read
  FakeSafetyIo safety;
  Rig rig({"a", "b"}, sim, {kLimits, kLimits}, at_rate(100), &safety);
  const ExecutionReport r = rig.executor.run(ramp({"a", "b"}, 0.0, 0.5, 1.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kBusFault);
  EXPECT_THAT(r.message, HasSubstr("read failed: sim: the bus stopped answering"));
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
  EXPECT_EQ(rig.recorder.deactivations, 1);
  EXPECT_FALSE(safety.enabled());
  EXPECT_EQ(r.log.rows(), 19u);  // every cycle that was read
  EXPECT_EQ(rig.recorder.writes.size(), 19u);
  EXPECT_EQ(count_events(r, EventKind::kRetry), 2);  // 3 attempts in all
  EXPECT_EQ(r.events.back().kind, EventKind::kStopped);
  EXPECT_THAT(r.events.back().message, HasSubstr("deactivation reported a failure"));
}

TEST(TrajectoryExecutor, ATransientFailureIsRetriedAndTheRunCompletes) {
  SimConfig sim = sim_for(1);
  sim.faults.transient_failure = SimFaults::Transient{10, 2};
  Rig rig({"a"}, sim, {kLimits}, at_rate(100));
  const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.5, 0.5));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(count_events(r, EventKind::kRetry), 2);
  EXPECT_EQ(r.log.rows(), 51u);
}

TEST(TrajectoryExecutor, AStuckJointIsATrackingErrorAndIsHeld) {
  SimConfig sim = sim_for(2, 0.0, 5.0);
  sim.faults.stuck_joint = SimFaults::Stuck{1, 10};
  ExecutorConfig config = at_rate(100);
  config.tracking_tolerance = 0.05;
  Rig rig({"a", "b"}, sim, {kLimits, kLimits}, config);
  const ExecutionReport r = rig.executor.run(ramp({"a", "b"}, 0.0, 0.9, 1.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kTrackingError);
  EXPECT_THAT(r.message, HasSubstr("tracking error: joint 'b' measured"));
  EXPECT_THAT(r.message, HasSubstr("> tolerance 0.05"));
  EXPECT_EQ(r.final_state, LifecycleState::kActive);  // hold
  EXPECT_EQ(r.events.back().kind, EventKind::kStopped);
  // The hold command is the measured position, as near as one step from the last command
  // allows: the stuck joint is driven back towards where it is, never on.
  const auto& writes = rig.recorder.writes;
  const double before = writes[writes.size() - 2][1];
  const double measured = rig.sim.true_positions()[1];
  ASSERT_LT(measured, before - 0.01);
  EXPECT_NEAR(writes.back()[1], before - 0.01, 1e-12);
  EXPECT_EQ(r.log.events.back(), static_cast<int>(EventKind::kTrackingError));
}

TEST(TrajectoryExecutor, ADriftingJointStopsWithTorqueOff) {
  SimConfig sim = sim_for(1);
  sim.faults.drifting_joint = SimFaults::Drift{0, 2.0, 5};
  FakeSafetyIo safety;
  ExecutorConfig config = at_rate(100, StopMode::kTorqueOff);
  config.tracking_tolerance = 0.1;
  Rig rig({"a"}, sim, {kLimits}, config, &safety);
  const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.0, 2.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kTrackingError);
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
  EXPECT_FALSE(safety.enabled());
  EXPECT_LT(r.cycles, 20);  // 0.1 rad at 2 rad/s: caught within 0.06 s of the fault
}

TEST(TrajectoryExecutor, EstopStopsWithinOnePeriod) {
  for (StopMode mode : {StopMode::kHold, StopMode::kTorqueOff}) {
    FakeSafetyIo safety;
    safety.press_estop_after_reads(10);  // read 1 is at start: pressed in cycle 9
    Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100, mode), &safety);
    const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.5, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kEstop);
    EXPECT_EQ(r.cycles, 10);
    EXPECT_THAT(r.message, HasSubstr("e-stop pressed"));
    if (mode == StopMode::kHold) {
      ASSERT_EQ(rig.recorder.writes.size(), 10u);  // 9 cycles of motion, then the hold
      EXPECT_NEAR(rig.recorder.writes.back()[0], rig.sim.true_positions()[0], 1e-12);
      EXPECT_EQ(r.final_state, LifecycleState::kActive);
    } else {
      EXPECT_EQ(rig.recorder.writes.size(), 9u);  // nothing written after the e-stop
      EXPECT_EQ(r.final_state, LifecycleState::kInactive);
      EXPECT_FALSE(safety.enabled());
    }
  }
}

TEST(TrajectoryExecutor, AnUnreadableEstopLineCountsAsPressed) {
  FakeSafetyIo safety;
  safety.fail_reads_after(3);
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100, StopMode::kTorqueOff), &safety);
  const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.5, 1.0));
  EXPECT_EQ(r.outcome, ExecutionOutcome::kEstop);
  EXPECT_THAT(r.message, HasSubstr("e-stop line could not be read (treated as pressed)"));
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
}

TEST(TrajectoryExecutor, RefusesToStartWhenNothingMayMove) {
  {
    FakeSafetyIo safety;
    safety.press_estop();
    Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100), &safety);
    const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.5, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kRefused);
    EXPECT_EQ(rig.recorder.activations, 0);
    EXPECT_TRUE(safety.enable_history().empty());
  }
  {
    SimConfig sim = sim_for(1);
    sim.joints[0].initial_position = 1.5;  // outside [-1, 1]
    Rig rig({"a"}, sim, {kLimits}, at_rate(100));
    const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.5, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kRefused);
    EXPECT_THAT(r.message, HasSubstr("joint 'a' is at 1.5, outside its limits [-1, 1]"));
    EXPECT_TRUE(rig.recorder.writes.empty());
  }
  {
    ManualClock clock;
    SimHardware sim({"a"}, sim_for(1), clock);  // never configured
    TrajectoryExecutor executor(sim, {kLimits}, at_rate(100), clock);
    const ExecutionReport r = executor.run(ramp({"a"}, 0.0, 0.5, 1.0));
    EXPECT_EQ(r.outcome, ExecutionOutcome::kRefused);
    EXPECT_THAT(r.message, HasSubstr("must be configured and inactive"));
  }
}

TEST(TrajectoryExecutor, RejectsTrajectoriesAndLimitsThatDoNotFit) {
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100));
  try {
    rig.executor.run(ramp({"z"}, 0.0, 0.5, 1.0));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint 'z' is not a joint of the hardware (a)"));
  }
  JointTrajectory backwards = ramp({"a"}, 0.0, 0.5, 1.0);
  backwards.times_s[3] = backwards.times_s[2];
  EXPECT_THROW(rig.executor.run(backwards), InputError);
  EXPECT_TRUE(rig.recorder.writes.empty());

  ManualClock clock;
  SimHardware sim({"a"}, sim_for(1), clock);
  EXPECT_THROW(TrajectoryExecutor(sim, {JointLimits{-1.0, 1.0}}, at_rate(100), clock), InputError);
  EXPECT_THROW(TrajectoryExecutor(sim, {JointLimits{1.0, -1.0, 1.0}}, at_rate(100), clock),
               InputError);
  EXPECT_THROW(TrajectoryExecutor(sim, {kLimits, kLimits}, at_rate(100), clock), InputError);
  EXPECT_THROW(TrajectoryExecutor(sim, {kLimits}, at_rate(0), clock), InputError);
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
    const ExecutionReport r = rig.executor.run(ramp({"a", "b"}, 0.0, 0.8, 1.0));
    ASSERT_TRUE(r.completed()) << r.message;
    const auto path = dir / ("log" + std::to_string(i) + ".csv");
    write_execution_log(r, "sim", path, Overwrite::kRefuse);
    EXPECT_THROW(write_execution_log(r, "sim", path, Overwrite::kRefuse), InputError);
    logs[i] = read_file(path);
    const NumericTable table = read_numeric_csv(path);
    EXPECT_EQ(table.columns, (std::vector<std::string>{"time_s", "event", "cmd_a", "cmd_b",
                                                       "meas_a", "meas_b"}));
    ASSERT_EQ(table.rows.size(), r.log.rows());
    EXPECT_EQ(table.rows[0][1], static_cast<double>(EventKind::kStart));
    EXPECT_EQ(table.rows.back()[2], 0.8);
    EXPECT_THAT(table.comments[1], HasSubstr("outcome: completed"));
  }
  EXPECT_EQ(logs[0], logs[1]);
  EXPECT_THAT(logs[0], HasSubstr("event: cycle 0 t=0 s start: playing 11 steps"));
}

TEST(TrajectoryExecutor, RunsInRealTimeOnTheSteadyClock) {
  SteadyClock clock;
  SimHardware sim({"a"}, sim_for(1), clock);
  ASSERT_TRUE(sim.configure());
  TrajectoryExecutor executor(sim, {kLimits}, at_rate(200), clock);
  const double begin = clock.now_s();
  const ExecutionReport r = executor.run(ramp({"a"}, 0.0, 0.02, 0.05));
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_EQ(r.cycles, 11);
  EXPECT_GE(clock.now_s() - begin, 0.05);  // the loop waited for each period
  EXPECT_GE(r.elapsed_s, 0.055);           // 11 periods of 5 ms
  EXPECT_LE(r.achieved_rate_hz(), 200.0);
}

// A stop request mid-run (Ctrl-C, a new command): the command velocity comes down to zero at
// the acceleration limit, positions stay within limits, then the robot holds where it stopped.
TEST(TrajectoryExecutor, AStopRequestBrakesWithinTheAccelerationLimitAndHolds) {
  const JointLimits limits{-1.0, 1.0, 1.0, 4.0};  // rad, rad/s, rad/s^2
  Rig rig({"a"}, sim_for(1, 0.0, 10.0), {limits}, at_rate(100));
  std::atomic<bool> stop{false};
  rig.recorder.after_write = [&](std::size_t writes) {
    if (writes == 30) stop = true;
  };
  // 0 -> 0.9 rad in 1 s: 0.9 rad/s, well inside the velocity limit.
  const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.9, 1.0), &stop);
  EXPECT_EQ(r.outcome, ExecutionOutcome::kStopRequested) << r.message;
  EXPECT_EQ(r.final_state, LifecycleState::kActive);
  const auto& w = rig.recorder.writes;
  ASSERT_GT(w.size(), 31u);
  const double period = 0.01;
  for (std::size_t k = 2; k < w.size(); ++k) {
    const double v1 = (w[k - 1][0] - w[k - 2][0]) / period;
    const double v2 = (w[k][0] - w[k - 1][0]) / period;
    if (k > 30) {
      EXPECT_LE(std::abs(v2 - v1), limits.acceleration * period + 1e-9) << "write " << k;
    }
    EXPECT_LE(std::abs(v2), limits.velocity + 1e-9);
  }
  // From 0.9 rad/s at 4 rad/s^2: at rest after ceil(0.9 / 0.04) = 23 braking cycles, and
  // about v^2 / 2a = 0.10 rad further on (not the 0.9 rad the trajectory still asked).
  EXPECT_LE(w.size(), 30u + 24u);
  EXPECT_EQ(w[w.size() - 1][0], w[w.size() - 2][0]);
  EXPECT_NEAR(w.back()[0] - w[29][0], 0.9 * 0.9 / (2 * 4.0), 0.02);
  EXPECT_LT(w.back()[0], 0.5);
  EXPECT_EQ(count_events(r, EventKind::kStopped), 2);  // braking, then at rest

  // The hardware still holds: the next run continues from there without toggling the torque.
  stop = false;
  rig.recorder.after_write = nullptr;
  const double held = w.back()[0];
  const ExecutionReport next = rig.executor.run(ramp({"a"}, held, 0.0, 1.0));
  ASSERT_TRUE(next.completed()) << next.message;
  EXPECT_EQ(rig.recorder.activations, 1);
  EXPECT_NEAR(next.start_positions[0], held, 1e-9);
}

TEST(TrajectoryExecutor, AStopRequestedBeforeTheStartMovesNothing) {
  Rig rig({"a"}, sim_for(1), {kLimits}, at_rate(100));
  const std::atomic<bool> stop{true};
  const ExecutionReport r = rig.executor.run(ramp({"a"}, 0.0, 0.5, 1.0), &stop);
  EXPECT_EQ(r.outcome, ExecutionOutcome::kStopRequested);
  EXPECT_TRUE(rig.recorder.writes.empty());
  EXPECT_EQ(rig.recorder.activations, 0);
}

}  // namespace
}  // namespace jl2p::hw
