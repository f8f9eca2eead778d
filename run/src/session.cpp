#include "jl2p/run/session.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "jl2p/hw/hardware_session.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/run/keep_timing.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p::run {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

hw::HardwareConfig hardware_config_for(const RunSettings& settings, const Mapping& mapping) {
  const std::vector<RobotJointLimits> robot = robot_joint_limits(*mapping.robot);
  hw::HardwareConfig config =
      settings.hardware.empty()
          ? hw::simulated_robot(robot, mapping.robot->name())
          : hw::load_hardware_for_robot(settings.hardware, robot, mapping.robot->name());
  config.executor.allow_limiting = config.executor.allow_limiting || settings.allow_limiting;
  return config;
}

// The settings, their motion length and fit mode checked before anything else is read or opened.
RunSettings checked(RunSettings settings) {
  model::check_motion_seconds(settings.seconds, "seconds");
  parse_fit_mode(settings.fit, "fit");  // time, amplitude, auto or none
  return settings;
}

}  // namespace

std::string plan_within_hardware(Mapping& mapping, const hw::HardwareConfig& hardware,
                                 const std::string& file) {
  const std::shared_ptr<const RobotModel> as_loaded = mapping.ik_model;
  mapping = with_tighter_limits(std::move(mapping), hw::joint_limits(hardware),
                                file.empty() ? hardware.source : file);
  return limits_used_text(*as_loaded, *mapping.ik_model, file);
}

// The session's state: what RunSession hides behind its interface.
class RunSession::Impl {
 public:
  explicit Impl(RunSettings settings);

  void load_model();
  hw::JointState read_joints();
  Plan plan_sentence(const std::string& sentence, const std::string& source);
  Plan plan_motion(const Motion& motion, const std::string& source,
                   std::vector<TimeSpan> keep_timing);
  Plan plan_trajectory(const JointTrajectory& trajectory, const std::string& source);
  hw::ExecutionReport execute(const Plan& plan, const std::atomic<bool>* stop,
                              hw::ExecutionLogSink* log);

  RunSettings settings_;
  Mapping mapping_;
  hw::HardwareSession hardware_;
  std::map<std::string, std::size_t> robot_dof_;  // IK model joint name -> its index in q
  std::vector<std::optional<std::size_t>> dof_of_hardware_joint_;  // per hardware joint
  std::set<std::string> hardware_joints_;
  std::string limits_text_;
  std::unique_ptr<model::TrainedModel> model_;
  std::unique_ptr<model::TextToMotion> text_to_motion_;

 private:
  Plan finish_plan(Plan plan);
  Eigen::VectorXd start_pose();  // model joints: measured where the hardware drives them
};

RunSession::Impl::Impl(RunSettings settings)
    : settings_(checked(std::move(settings))),
      mapping_(load_mapping(resolve_robot_mapping(settings_.robot, "robot"))),
      hardware_(hardware_config_for(settings_, mapping_), settings_.dry_run) {
  // What is retargeted plays as planned.
  limits_text_ = plan_within_hardware(mapping_, hardware_.config(), settings_.hardware);
  // The joint names, looked up once: the robot's degrees of freedom and the hardware's joints.
  const std::vector<std::string> dofs = mapping_.ik_model->dof_names();
  for (std::size_t i = 0; i < dofs.size(); ++i) robot_dof_.emplace(dofs[i], i);
  for (const std::string& name : hardware_.config().joint_names) {
    const auto dof = robot_dof_.find(name);
    dof_of_hardware_joint_.push_back(dof == robot_dof_.end() ? std::nullopt
                                                             : std::optional(dof->second));
    hardware_joints_.insert(name);
  }
  hardware_.open();
}

void RunSession::Impl::load_model() {
  if (model_) return;
  const auto start = std::chrono::steady_clock::now();
  model_ = std::make_unique<model::TrainedModel>(model::TrainedModel::load(settings_.model));
  text_to_motion_ = std::make_unique<model::TextToMotion>(*model_);
  log_debug("model ", settings_.model, " loaded in ", format_fixed(seconds_since(start) * 1e3, 1),
            " ms");
}

hw::JointState RunSession::Impl::read_joints() {
  return hardware_.read_joints();
}

Eigen::VectorXd RunSession::Impl::start_pose() {
  const RobotModel& model = *mapping_.ik_model;
  Eigen::VectorXd pose = model.rest_pose();
  const hw::JointState state = read_joints();
  const std::vector<JointLimits> limits = model.dof_limits();
  for (std::size_t j = 0; j < dof_of_hardware_joint_.size(); ++j) {
    if (const auto dof = dof_of_hardware_joint_[j]) {
      // Within the model's limits by the executor's guarantee; clamped against rounding.
      pose[static_cast<Eigen::Index>(*dof)] = limits[*dof].clamp(state.positions[j]);
    }
  }
  return pose;
}

Plan RunSession::Impl::finish_plan(Plan plan) {
  const JointTrajectory& t = plan.trajectory;
  std::vector<std::string> driven;
  for (const std::string& name : t.joint_names) {
    if (hardware_joints_.count(name) != 0) {
      driven.push_back(name);
    } else {
      plan.undriven.push_back(name);
    }
  }
  if (driven.empty()) {
    throw InputError(plan.source, "none of its joints (" + join(t.joint_names) + ") is driven by " +
                                      hardware_.config().source);
  }
  JointTrajectory e = t.select_joints(driven, plan.source);
  hardware_.check_fits(e);  // InputError before anything moves
  plan.executable = std::move(e);
  return plan;
}

Plan RunSession::Impl::plan_motion(const Motion& motion, const std::string& source,
                                   std::vector<TimeSpan> keep_timing) {
  Plan plan;
  plan.source = source;
  plan.human = motion;
  RetargetOptions options;
  options.fit = parse_fit_mode(settings_.fit, "fit");
  options.keep_timing = std::move(keep_timing);
  options.start_pose = start_pose();
  // At the control rate, so that the executor plays the retargeted steps exactly (its spline
  // between coarse motion-rate steps can need more acceleration than the limits allow).
  options.rate_hz = hardware_.config().executor.rate_hz;
  const auto start = std::chrono::steady_clock::now();
  auto result =
      std::make_shared<RetargetResult>(retarget_motion(mapping_, motion, source, options));
  plan.retarget_s = seconds_since(start);
  plan.trajectory = result->trajectory;
  plan.retarget = std::move(result);
  return finish_plan(std::move(plan));
}

Plan RunSession::Impl::plan_sentence(const std::string& sentence, const std::string& source) {
  load_model();
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> one{sentence};
  const std::vector<std::string> name{source};
  std::vector<model::GeneratedMotion> motions;
  if (model_->kind == model::ModelKind::kPlan) {
    // Refused before anything is generated, moved or written: one error line.
    const model::CommandUnderstanding& u = text_to_motion_->understand(one, name).front();
    if (u.refused() && !settings_.play_refused)
      throw InputError(source + " \"" + sentence + "\"", "refused before any motion: " + u.refusal);
    motions = text_to_motion_->generate_understood(settings_.seconds);
  } else {
    motions = text_to_motion_->generate(one, settings_.seconds, name);
  }
  if (const auto& duration = motions.at(0).duration)
    log_info(source, ": ", model::duration_plan_text(*duration));
  std::string understood, plan_json;
  std::vector<TimeSpan> keep_timing;
  if (!text_to_motion_->understandings().empty()) {
    const model::CommandUnderstanding& u = text_to_motion_->understandings().front();
    understood = model::understanding_text(u);
    plan_json = model::plans_json(text_to_motion_->understandings(), one);
    const Motion& motion = motions.at(0).motion;
    keep_timing = keep_timing_spans(u.plan, motion.frame_count() / motion.fps());
  }
  const double generate_s = seconds_since(start);
  Plan plan = plan_motion(motions.at(0).motion, source, std::move(keep_timing));
  plan.understood = std::move(understood);
  plan.plan_json = std::move(plan_json);
  plan.text = sentence;
  plan.generate_s = generate_s;
  return plan;
}

Plan RunSession::Impl::plan_trajectory(const JointTrajectory& trajectory,
                                       const std::string& source) {
  trajectory.validate(source);
  const std::vector<JointKind> robot_kinds = mapping_.ik_model->dof_kinds();
  for (int j = 0; j < trajectory.joint_count(); ++j) {
    const std::string& name = trajectory.joint_names[static_cast<std::size_t>(j)];
    const auto dof = robot_dof_.find(name);
    if (dof == robot_dof_.end()) {
      throw InputError(source, "joint '" + name + "' is not a joint of robot '" +
                                   mapping_.robot->name() + "' (" +
                                   join(mapping_.ik_model->dof_names()) + ")");
    }
    // Metres read as radians (or the reverse) would move the joint by the wrong amount.
    if (const JointKind robot_kind = robot_kinds[dof->second];
        trajectory.joint_kind(j) != robot_kind) {
      throw InputError(source, "joint '" + name + "' is " +
                                   std::string(joint_kind_name(trajectory.joint_kind(j))) +
                                   " in the file but " + std::string(joint_kind_name(robot_kind)) +
                                   " on robot '" + mapping_.robot->name() + "'");
    }
  }
  Plan plan;
  plan.source = source;
  plan.trajectory = trajectory;
  return finish_plan(std::move(plan));
}

RunSession::RunSession(RunSettings settings) : impl_(std::make_unique<Impl>(std::move(settings))) {}
RunSession::~RunSession() = default;

void RunSession::load_model() {
  impl_->load_model();
}
bool RunSession::model_loaded() const {
  return impl_->model_ != nullptr;
}
const RunSettings& RunSession::settings() const {
  return impl_->settings_;
}
const Mapping& RunSession::mapping() const {
  return impl_->mapping_;
}
const hw::HardwareConfig& RunSession::hardware_config() const {
  return impl_->hardware_.config();
}
std::string RunSession::backend() const {
  return impl_->hardware_.backend();
}
const std::string& RunSession::limits_text() const {
  return impl_->limits_text_;
}
hw::JointState RunSession::read_joints() {
  return impl_->read_joints();
}
hw::HardwareResult RunSession::close() {
  return impl_->hardware_.close();
}
hw::ExecutionSummary RunSession::summarise(const hw::ExecutionReport& report) const {
  return hw::summarise(report, backend());
}

Plan RunSession::plan_sentence(const std::string& sentence, const std::string& source) {
  return impl_->plan_sentence(sentence, source);
}
Plan RunSession::plan_motion(const Motion& motion, const std::string& source,
                             std::vector<TimeSpan> keep_timing) {
  return impl_->plan_motion(motion, source, std::move(keep_timing));
}
Plan RunSession::plan_trajectory(const JointTrajectory& trajectory, const std::string& source) {
  return impl_->plan_trajectory(trajectory, source);
}
hw::ExecutionReport RunSession::execute(const Plan& plan, const std::atomic<bool>* stop,
                                        hw::ExecutionLogSink* log) {
  return impl_->execute(plan, stop, log);
}

Plan RunSession::plan_file(const std::filesystem::path& path, const MotionReadOptions& read) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  bool trajectory = false;
  if (extension == ".csv" || extension == ".json") {
    // A trajectory has a time_s column (CSV) or a times_s field (JSON); a motion has neither.
    const std::string text = read_file(path);
    trajectory = extension == ".csv" ? text.find("time_s,") != std::string::npos &&
                                           text.find("frame,time_s") == std::string::npos
                                     : text.find("\"times_s\"") != std::string::npos;
  }
  if (trajectory) return plan_trajectory(read_trajectory_file(path), path.string());
  return plan_motion(read_motion_file(path, read), path.string());
}

hw::ExecutionReport RunSession::Impl::execute(const Plan& plan, const std::atomic<bool>* stop,
                                              hw::ExecutionLogSink* log) {
  return hardware_.execute(plan.executable, stop, log);
}

}  // namespace jl2p::run
