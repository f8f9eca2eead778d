#include "execution_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace jl2p::hw {

ExecutionRecorder::ExecutionRecorder(const HardwareInterface& hardware,
                                     const std::vector<JointLimits>& limits, ExecutionLogSink* sink,
                                     double expected_cycles)
    : sink_(sink) {
  const std::size_t n = hardware.joint_count();
  report_.log.joint_names = hardware.joint_names();
  for (std::size_t j = 0; j < n; ++j)
    report_.joints.push_back({hardware.joint_names()[j], limits[j]});
  if (sink_ == nullptr) {
    const auto rows = static_cast<std::size_t>(
        std::min(expected_cycles, static_cast<double>(ExecutionLog::kMaxRows)));
    report_.log.times_s.reserve(rows);
    report_.log.events.reserve(rows);
    report_.log.commanded.reserve(rows * n);
    report_.log.measured.reserve(rows * n);
  }
}

void ExecutionRecorder::begin_log(const HardwareInterface& hardware, double rate_hz) {
  if (sink_ != nullptr) sink_->begin(hardware.describe(), hardware.joint_names(), rate_hz);
}

void ExecutionRecorder::begin_cycle(long cycle, double time_s) {
  cycle_ = cycle;
  time_s_ = time_s;
  row_event_ = EventKind::kNone;
}

void ExecutionRecorder::event(EventKind kind, std::string message) {
  ExecutionEvent event{cycle_, time_s_, kind, std::move(message)};
  if (sink_ != nullptr) sink_->event(event);
  if (report_.events.size() < ExecutionReport::kMaxEvents) {
    report_.events.push_back(std::move(event));
  } else {
    ++report_.dropped_events;
  }
  if (static_cast<int>(kind) > static_cast<int>(row_event_)) row_event_ = kind;
}

void ExecutionRecorder::row(const std::vector<double>& command,
                            const std::vector<double>& measured) {
  ++report_.log_rows;
  report_.last_time_s = time_s_;
  if (sink_ != nullptr) {
    sink_->row(time_s_, row_event_, command, measured);
    return;
  }
  report_.log.append(time_s_, row_event_, command, measured);
}

void ExecutionRecorder::peaks(const std::vector<double>& command,
                              const std::vector<double>& last_command,
                              std::vector<double>& command_velocity, double period_s) {
  for (std::size_t j = 0; j < command.size(); ++j) {
    JointPeaks& peaks = report_.joints[j];
    const double velocity = (command[j] - last_command[j]) / period_s;
    peaks.max_velocity = std::max(peaks.max_velocity, std::abs(velocity));
    peaks.max_acceleration =
        std::max(peaks.max_acceleration, std::abs(velocity - command_velocity[j]) / period_s);
    command_velocity[j] = velocity;
  }
}

void ExecutionRecorder::tracking(const std::vector<double>& measured,
                                 const std::vector<double>& commanded) {
  for (std::size_t j = 0; j < measured.size(); ++j) {
    const double error = std::abs(measured[j] - commanded[j]);
    report_.joints[j].max_tracking_error = std::max(report_.joints[j].max_tracking_error, error);
    report_.max_tracking_error = std::max(report_.max_tracking_error, error);
  }
}

ExecutionReport ExecutionRecorder::finish(LifecycleState final_state,
                                          const std::vector<double>& last_command) {
  report_.final_state = final_state;
  report_.last_command = last_command;
  return std::move(report_);
}

}  // namespace jl2p::hw
