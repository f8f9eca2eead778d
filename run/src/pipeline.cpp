#include "jl2p/run/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <type_traits>

#include "jl2p/model/model_file.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::run {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string fixed(double value, int digits) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Index of `name` in `names`, or nullopt.
std::optional<std::size_t> index_of(const std::vector<std::string>& names,
                                    const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

// The fault of the file, moved to the joint of the same name in `to` (dropped, with a warning,
// when there is none).
template <typename Fault>
void move_fault(std::optional<Fault>& fault, const std::vector<std::string>& from,
                const std::vector<std::string>& to, const std::string& source) {
  if (!fault) return;
  const auto moved = index_of(to, from.at(fault->joint));
  if (!moved) {
    log_warn(source, ": injected fault on '", from.at(fault->joint),
             "' dropped: not a joint of the robot");
    fault.reset();
    return;
  }
  fault->joint = *moved;
}

}  // namespace

// The backend behind a mutex: the executor (one thread) and joint-state publishers (another)
// share it. While an execution runs, only the executor calls the backend (the lifecycle state
// it changes is not guarded by the backend) and latest() answers from the executor's last read.
class SharedHardware final : public hw::HardwareInterface {
 public:
  explicit SharedHardware(hw::HardwareInterface& inner)
      : HardwareInterface(inner.joint_names()), inner_(inner) {}
  std::string describe() const override { return inner_.describe(); }
  std::vector<std::string> take_notices() override {
    return locked([&] { return inner_.take_notices(); });
  }

  void set_executing(bool executing) {
    const std::lock_guard lock(mutex_);
    executing_ = executing;
  }
  // The latest successful read while executing, else a fresh read.
  hw::HardwareResult latest(hw::JointState& state) {
    const std::lock_guard lock(mutex_);
    if (!executing_) return read(state);  // re-enters the (recursive) lock in on_read
    if (!have_last_) return hw::HardwareResult::failure(describe() + ": no reading yet");
    state = last_;
    return hw::HardwareResult::success();
  }

 protected:
  hw::HardwareResult on_configure() override {
    return locked([&] { return inner_.configure(); });
  }
  hw::HardwareResult on_activate() override {
    return locked([&] { return inner_.activate(); });
  }
  hw::HardwareResult on_read(hw::JointState& state) override {
    return locked([&] {
      hw::HardwareResult r = inner_.read(state);
      if (r) {
        last_ = state;
        have_last_ = true;
      }
      return r;
    });
  }
  hw::HardwareResult on_write(const std::vector<double>& positions) override {
    return locked([&] { return inner_.write(positions); });
  }
  hw::HardwareResult on_deactivate() override {
    return locked([&] { return inner_.deactivate(); });
  }

 private:
  template <typename Call>
  auto locked(Call&& call) -> std::invoke_result_t<Call&> {
    const std::lock_guard lock(mutex_);
    return call();
  }
  hw::HardwareInterface& inner_;
  std::recursive_mutex mutex_;
  bool executing_ = false;
  hw::JointState last_;
  bool have_last_ = false;
};

hw::HardwareConfig hardware_for_robot(const std::filesystem::path& path, const RobotModel& robot) {
  const YamlNode root = YamlNode::load_file(path);
  const std::vector<RobotJointLimits> robot_joints = robot_joint_limits(robot);
  const bool sim =
      root.is_map() && root.find("backend") && root["backend"].as<std::string>() == "sim";
  if (!sim) return hw::parse_hardware_config(root, robot_joints);

  std::vector<std::string> robot_names;
  for (const auto& j : robot_joints) robot_names.push_back(j.name);
  bool names_robot_joints = false;
  if (const auto joints = root.find("joints")) {
    for (const YamlNode& joint : joints->elements()) {
      if (const auto name = joint.find("name")) {
        names_robot_joints = names_robot_joints || index_of(robot_names, name->as<std::string>());
      }
    }
  }
  // A sim of the robot's own joints is checked against the robot (a foreign name is a typo).
  const hw::HardwareConfig file = names_robot_joints ? hw::parse_hardware_config(root, robot_joints)
                                                     : hw::parse_hardware_config(root);
  if (!names_robot_joints) {
    log_debug(file.source, ": simulating the ", robot_joints.size(), " joints of robot '",
              robot.name(), "' with the robot's limits (the file's joints are not the robot's)");
  }
  hw::HardwareConfig config = file;
  config.joint_names.clear();
  config.limits.clear();
  config.sim.joints.clear();
  for (const auto& joint : robot_joints) {
    const auto in_file = names_robot_joints ? index_of(file.joint_names, joint.name) : std::nullopt;
    JointLimits limits = in_file ? file.limits[*in_file] : joint.limits;
    if (!std::isfinite(limits.lower) || !std::isfinite(limits.upper) ||
        !std::isfinite(limits.velocity)) {
      throw InputError(file.source, "robot joint '" + joint.name +
                                        "' has no finite position or velocity limit; the sim needs "
                                        "one: list the joint with limits in the hardware config");
    }
    hw::SimJointParams params;
    if (in_file) {
      params = file.sim.joints[*in_file];
    } else {
      params.max_velocity = limits.velocity;
      params.initial_position = limits.clamp(0.0);
    }
    config.joint_names.push_back(joint.name);
    config.limits.push_back(limits);
    config.sim.joints.push_back(params);
  }
  if (names_robot_joints) {
    move_fault(config.sim.faults.stuck_joint, file.joint_names, config.joint_names, file.source);
    move_fault(config.sim.faults.drifting_joint, file.joint_names, config.joint_names, file.source);
  } else if (file.sim.faults.stuck_joint || file.sim.faults.drifting_joint ||
             file.sim.faults.stop_answering_after_cycles || file.sim.faults.transient_failure) {
    log_warn(file.source, ": its injected faults are dropped (its joints are not the robot's)");
    config.sim.faults = {};
  }
  return config;
}

RunSummary summarise(const hw::ExecutionReport& report, const std::string& backend) {
  RunSummary s;
  s.backend = backend;
  s.outcome = report.outcome;
  s.message = report.message;
  s.cycles = report.cycles;
  s.duration_s = report.last_time_s;
  s.joints = report.joints;
  s.limited_commands = report.limited_commands;
  s.position_clamped_commands = report.position_clamped_commands;
  s.within_limits = report.within_limits();
  for (const hw::ExecutionEvent& e : report.events) {
    if (static_cast<int>(e.kind) >= static_cast<int>(hw::EventKind::kRetry) &&
        e.kind != hw::EventKind::kCompleted && e.kind != hw::EventKind::kStopped) {
      s.faults.push_back("t=" + fixed(e.time_s, 3) + " s " + hw::to_string(e.kind) + ": " +
                         e.message);
    }
  }
  return s;
}

void print_summary(std::ostream& out, const Plan& plan, const RunSummary& s) {
  out << "executed on " << s.backend << ": " << hw::to_string(s.outcome) << ": " << s.message
      << "\n"
      << "duration: " << fixed(s.duration_s, 2) << " s (" << s.cycles
      << " cycles), joints: " << s.joints.size()
      << (plan.undriven.empty() ? "" : " (not driven: " + join(plan.undriven) + ")") << "\n";
  hw::print_joint_peaks(out, s.joints);
  out << "within velocity and acceleration limits: " << (s.within_limits ? "yes" : "NO")
      << "; commands limited: " << s.limited_commands
      << ", position-clamped: " << s.position_clamped_commands
      << "; faults: " << (s.faults.empty() ? "none" : std::to_string(s.faults.size())) << "\n";
  for (const auto& f : s.faults) out << "  " << f << "\n";
}

RunSession::RunSession(RunSettings settings)
    : settings_(std::move(settings)),
      mapping_(load_mapping(resolve_robot_mapping(settings_.robot, "--robot"))),
      hardware_config_(hardware_for_robot(settings_.hardware, *mapping_.robot)) {
  hardware_config_.executor.allow_limiting =
      hardware_config_.executor.allow_limiting || settings_.allow_limiting;
  if (settings_.seconds &&
      !(*settings_.seconds > 0.0 && *settings_.seconds <= model::kMaxMotionSeconds)) {
    throw InputError("--seconds", "must be in (0, 600], got " + format_number(*settings_.seconds));
  }
  if (settings_.dry_run) {
    clock_ = std::make_unique<hw::ManualClock>();
  } else {
    clock_ = std::make_unique<hw::SteadyClock>();
  }
  backend_ = hw::make_hardware(hardware_config_, *clock_, settings_.dry_run);
  hardware_ = std::make_unique<SharedHardware>(*backend_);
  safety_ = hw::make_safety_io(hardware_config_, settings_.dry_run);
  executor_ = std::make_unique<hw::TrajectoryExecutor>(
      *hardware_, hardware_config_.limits, hardware_config_.executor, *clock_, safety_.get());
  if (const hw::HardwareResult r = hardware_->configure(); !r) {
    throw RuntimeError(hardware_->describe(), "could not configure: " + r.message);
  }
}

RunSession::~RunSession() {
  // Leave the robot safe: torque off (the sim and the buses keep their last position).
  if (hardware_ && hardware_->state() == hw::LifecycleState::kActive) hardware_->deactivate();
}

std::string RunSession::backend() const {
  return hardware_->describe();
}

void RunSession::load_model() {
  if (model_) return;
  const auto start = std::chrono::steady_clock::now();
  model_ = std::make_unique<model::TrainedModel>(model::TrainedModel::load(settings_.model));
  text_to_motion_ = std::make_unique<model::TextToMotion>(*model_);
  log_debug("model ", settings_.model.string(), " loaded in ", fixed(seconds_since(start) * 1e3, 1),
            " ms");
}

hw::JointState RunSession::read_joints() {
  hw::JointState state;
  if (const hw::HardwareResult r = hardware_->latest(state); !r) {
    throw RuntimeError(hardware_->describe(), "read failed: " + r.message);
  }
  return state;
}

Eigen::VectorXd RunSession::start_pose() {
  const RobotModel& model = *mapping_.model;
  Eigen::VectorXd pose = model.rest_pose();
  const hw::JointState state = read_joints();
  const std::vector<std::string> names = model.dof_names();
  const std::vector<JointLimits> limits = model.dof_limits();
  for (std::size_t j = 0; j < hardware_config_.joint_names.size(); ++j) {
    if (const auto dof = index_of(names, hardware_config_.joint_names[j])) {
      // Within the model's limits by the executor's guarantee; clamped against rounding.
      pose[static_cast<Eigen::Index>(*dof)] = limits[*dof].clamp(state.positions[j]);
    }
  }
  return pose;
}

Plan RunSession::finish_plan(Plan plan) {
  const JointTrajectory& t = plan.trajectory;
  JointTrajectory e;
  e.times_s = t.times_s;
  std::vector<int> columns;
  for (int c = 0; c < t.joint_count(); ++c) {
    const std::string& name = t.joint_names[static_cast<std::size_t>(c)];
    if (index_of(hardware_config_.joint_names, name)) {
      columns.push_back(c);
    } else {
      plan.undriven.push_back(name);
    }
  }
  if (columns.empty()) {
    throw InputError(plan.source, "none of its joints (" + join(t.joint_names) + ") is driven by " +
                                      hardware_config_.source);
  }
  const auto pick = [&](const Eigen::MatrixXd& m) {
    if (m.size() == 0) return Eigen::MatrixXd();
    Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t i = 0; i < columns.size(); ++i)
      out.col(static_cast<Eigen::Index>(i)) = m.col(columns[i]);
    return out;
  };
  for (int c : columns) {
    const auto i = static_cast<std::size_t>(c);
    e.joint_names.push_back(t.joint_names[i]);
    if (!t.joint_kinds.empty()) e.joint_kinds.push_back(t.joint_kinds[i]);
    if (!t.limits.empty()) e.limits.push_back(t.limits[i]);
  }
  e.positions = pick(t.positions);
  e.velocities = pick(t.velocities);
  e.accelerations = pick(t.accelerations);
  executor_->check_fits(e);  // InputError before anything moves
  plan.executable = std::move(e);
  return plan;
}

Plan RunSession::plan_motion(const Motion& motion, const std::string& source) {
  Plan plan;
  plan.source = source;
  plan.human = motion;
  RetargetOptions options;
  options.time_scaling = settings_.time_scaling;
  options.start_pose = start_pose();
  // At the control rate, so that the executor plays the retargeted steps exactly (its spline
  // between coarse motion-rate steps can need more acceleration than the limits allow).
  options.rate_hz = hardware_config_.executor.rate_hz;
  const auto start = std::chrono::steady_clock::now();
  auto result =
      std::make_shared<RetargetResult>(retarget_motion(mapping_, motion, source, options));
  plan.retarget_s = seconds_since(start);
  plan.trajectory = result->trajectory;
  plan.retarget = std::move(result);
  return finish_plan(std::move(plan));
}

Plan RunSession::plan_sentence(const std::string& sentence, const std::string& source) {
  load_model();
  const auto start = std::chrono::steady_clock::now();
  std::vector<Motion> motions;
  try {
    const std::vector<std::string> one{sentence};
    motions = text_to_motion_->generate(one, settings_.seconds);
    for (const model::DurationPlan& duration : text_to_motion_->plans())
      log_info(source, ": ", model::duration_plan_text(duration));
  } catch (const InputError& e) {
    // The model names the sentence by its index in a batch of one; the user knows it by `source`.
    std::string what = e.what();
    const std::string batch_prefix = "sentence 1: ";
    if (what.rfind(batch_prefix, 0) == 0) what.erase(0, batch_prefix.size());
    throw InputError(source, what);
  }
  const double generate_s = seconds_since(start);
  Plan plan = plan_motion(motions.at(0), source);
  plan.text = sentence;
  plan.generate_s = generate_s;
  return plan;
}

Plan RunSession::plan_trajectory(const JointTrajectory& trajectory, const std::string& source) {
  trajectory.validate(source);
  const std::vector<std::string> robot_names = mapping_.model->dof_names();
  for (const auto& name : trajectory.joint_names) {
    if (!index_of(robot_names, name)) {
      throw InputError(source, "joint '" + name + "' is not a joint of robot '" +
                                   mapping_.robot->name() + "' (" + join(robot_names) + ")");
    }
  }
  Plan plan;
  plan.source = source;
  plan.trajectory = trajectory;
  return finish_plan(std::move(plan));
}

Plan RunSession::plan_file(const std::filesystem::path& path) {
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
  return plan_motion(read_motion_file(path), path.string());
}

hw::ExecutionReport RunSession::execute(const Plan& plan, const std::atomic<bool>* stop,
                                        hw::ExecutionLogSink* log) {
  hardware_->set_executing(true);
  struct Done {
    SharedHardware& hardware;
    ~Done() { hardware.set_executing(false); }
  } done{*hardware_};
  return executor_->run(plan.executable, stop, log);
}

RunSummary RunSession::summarise(const hw::ExecutionReport& report) const {
  return run::summarise(report, hardware_->describe());
}

}  // namespace jl2p::run
