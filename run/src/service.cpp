#include "jl2p/run/service.hpp"

#include <algorithm>
#include <sstream>

#include "jl2p/run/session.hpp"
#include "jl2p/util/log.hpp"

namespace jl2p::run {
namespace {

std::vector<std::vector<double>> rows_of(const Eigen::MatrixXd& m) {
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      rows[static_cast<std::size_t>(r)].push_back(m(r, c));
  }
  return rows;
}

}  // namespace

PlannedCommand to_planned_command(std::shared_ptr<const Plan> plan, const Mapping& mapping) {
  PlannedCommand out;
  out.source = plan->source;
  const JointTrajectory& t = plan->trajectory;
  out.joint_names = t.joint_names;
  out.times_s = t.times_s;
  out.positions = rows_of(t.positions);
  out.velocities = rows_of(t.velocities);
  out.accelerations = rows_of(t.accelerations);
  out.generate_s = plan->generate_s;
  out.retarget_s = plan->retarget_s;
  out.understood = plan->understood;
  out.plan_json = plan->plan_json;
  if (plan->retarget) {
    std::ostringstream fidelity;
    print_fidelity(fidelity, summarise_fidelity(mapping, *plan->retarget));
    out.fidelity = fidelity.str();
  }
  if (plan->retarget) out.human_times_s = plan->retarget->human_frame_times_s;
  if (plan->human) {
    out.human_fps = plan->human->fps();
    for (const auto& frame : human_in_robot_frame(*plan->human)) {
      auto& joints = out.human.emplace_back();
      for (std::size_t j = 0; j < joints.size(); ++j)
        joints[j] = {frame[j].x(), frame[j].y(), frame[j].z()};
    }
  }
  out.plan = std::move(plan);
  return out;
}

double human_frame_time_s(const PlannedCommand& plan, std::size_t frame) {
  return frame < plan.human_times_s.size() ? plan.human_times_s[frame]
                                           : static_cast<double>(frame) / plan.human_fps;
}

RunService::RunService(const RunSettings& settings)
    : session_(std::make_unique<RunSession>(settings)) {
  log_info(session_->limits_text());
}

RunService::~RunService() = default;

void RunService::load_model() {
  session_->load_model();
}
std::string RunService::robot_name() const {
  return session_->mapping().robot->name();
}
std::string RunService::backend() const {
  return session_->backend();
}
std::vector<std::string> RunService::hardware_joint_names() const {
  return session_->hardware_config().joint_names;
}

PlannedCommand RunService::plan_sentence(const std::string& sentence, const std::string& source) {
  return to_planned_command(std::make_shared<Plan>(session_->plan_sentence(sentence, source)),
                            session_->mapping());
}

ExecutedCommand RunService::execute(const PlannedCommand& command, const std::atomic<bool>* stop) {
  const Plan& plan = *command.plan;
  const hw::ExecutionReport report = session_->execute(plan, stop);
  const hw::ExecutionSummary summary = session_->summarise(report);
  ExecutedCommand out;
  out.completed = report.completed();
  out.stopped_on_request = report.outcome == hw::ExecutionOutcome::kStopRequested;
  out.outcome = hw::to_string(report.outcome);
  out.message = report.message;
  out.within_limits = summary.within_limits;
  out.limited_commands = summary.limited_commands;
  out.position_clamped_commands = summary.position_clamped_commands;
  for (const hw::JointPeaks& j : summary.joints) {
    out.max_velocity_fraction =
        std::max(out.max_velocity_fraction, j.max_velocity / j.limits.velocity);
    out.max_acceleration_fraction =
        std::max(out.max_acceleration_fraction, j.max_acceleration / j.limits.acceleration);
    out.max_tracking_error = std::max(out.max_tracking_error, j.max_tracking_error);
  }
  return out;
}

void RunService::read_joints(std::vector<double>& positions, std::vector<double>& velocities) {
  hw::JointState state = session_->read_joints();
  positions = std::move(state.positions);
  velocities = std::move(state.velocities);
}

}  // namespace jl2p::run
