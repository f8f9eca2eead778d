#include "jl2p/hw/hardware_session.hpp"

#include <memory>
#include <utility>

#include "jl2p/util/error.hpp"
#include "shared_hardware.hpp"

namespace jl2p::hw {

HardwareCheck check_hardware(const HardwareConfig& config, bool dry_run) {
  ManualClock clock;  // nothing here waits
  const auto hardware = make_hardware(config, clock, dry_run);
  HardwareCheck check;
  check.backend = hardware->describe();
  if (HardwareResult r = hardware->configure(); !r) {
    check.message = r.message;
    return check;
  }
  JointState state;
  if (HardwareResult r = hardware->read(state); !r) {
    check.message = r.message;
    return check;
  }
  check.ok = true;
  for (std::size_t j = 0; j < hardware->joint_count(); ++j) {
    JointReading reading;
    reading.name = hardware->joint_names()[j];
    reading.position = state.positions[j];
    if (!state.velocities.empty()) reading.velocity = state.velocities[j];
    reading.limits = config.limits[j];
    reading.within_limits = reading.limits.contains(reading.position);
    if (!reading.within_limits && check.ok) {
      check.ok = false;
      check.message = check.backend + ": joint '" + reading.name +
                      "' is outside its limits: nothing would move";
    }
    check.joints.push_back(reading);
  }
  return check;
}

HardwareSession::HardwareSession(HardwareConfig config, bool dry_run)
    : config_(std::move(config)), dry_run_(dry_run) {
  if (dry_run_) {
    clock_ = std::make_unique<ManualClock>();
  } else {
    clock_ = std::make_unique<SteadyClock>();
  }
  backend_ = make_hardware(config_, *clock_, dry_run_);
  hardware_ = std::make_unique<SharedHardware>(*backend_);
  // The executor's checks of its settings and limits, before anything opens.
  TrajectoryExecutor(*hardware_, config_.limits, config_.executor, *clock_);
}

HardwareSession::~HardwareSession() {
  close();
}

std::string HardwareSession::backend() const {
  return hardware_->describe();
}
LifecycleState HardwareSession::state() const {
  return hardware_->state();
}

void HardwareSession::check_fits(const JointTrajectory& trajectory) const {
  // The executor's own check; an executor without GPIO lines opens nothing.
  TrajectoryExecutor(*hardware_, config_.limits, config_.executor, *clock_).check_fits(trajectory);
}

void HardwareSession::open() {
  if (closed_) throw RuntimeError(backend(), "the session has ended: nothing can move");
  if (executor_) return;
  std::unique_ptr<SafetyIo> safety = make_safety_io(config_, dry_run_);  // RuntimeError
  if (const HardwareResult r = hardware_->configure(); !r) {
    throw RuntimeError(hardware_->describe(), "could not configure: " + r.message);
  }
  executor_ = std::make_unique<TrajectoryExecutor>(*hardware_, config_.limits, config_.executor,
                                                   *clock_, safety.get());
  safety_ = std::move(safety);
}

HardwareResult HardwareSession::close() {
  closed_ = true;
  executor_.reset();
  if (safety_) safety_->set_enable(false);
  safety_.reset();
  if (hardware_->state() != LifecycleState::kActive) return HardwareResult::success();
  return hardware_->deactivate();
}

ExecutionReport HardwareSession::execute(const JointTrajectory& trajectory,
                                         const std::atomic<bool>* stop, ExecutionLogSink* log) {
  if (!executor_) {
    throw RuntimeError(backend(), closed_ ? "the session has ended: nothing can move"
                                          : "not opened: nothing can move");
  }
  hardware_->set_executing(true);
  struct Done {
    SharedHardware& hardware;
    ~Done() { hardware.set_executing(false); }
  } done{*hardware_};
  return executor_->run(trajectory, stop, log);
}

JointState HardwareSession::read_joints() {
  JointState state;
  if (const HardwareResult r = hardware_->latest(state); !r) {
    throw RuntimeError(hardware_->describe(), "read failed: " + r.message);
  }
  return state;
}

SessionReport play_trajectory(const HardwareConfig& config, const JointTrajectory& trajectory,
                              bool dry_run, const std::atomic<bool>* stop_request,
                              ExecutionLogSink* log) {
  HardwareSession session(config, dry_run);
  session.check_fits(trajectory);  // before the bus or the GPIO lines open
  session.open();
  SessionReport report;
  report.backend = session.backend();
  report.execution = session.execute(trajectory, stop_request, log);
  report.state_before_close = session.state();
  if (const HardwareResult off = session.close();
      !off && report.execution.deactivation_failure.empty()) {
    report.execution.deactivation_failure = off.message;
  }
  return report;
}

}  // namespace jl2p::hw
