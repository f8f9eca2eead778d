// jl2p_node: sentences in, robot motion out, on ROS 1.
//
// Subscribes  command           std_msgs/String: a sentence
// Publishes   joint_trajectory  trajectory_msgs/JointTrajectory: the plan of each command
//             joint_states      sensor_msgs/JointState: the hardware's read, at ~rate Hz
//             human_motion      visualization_msgs/MarkerArray: the generated skeleton, each
//                               frame when the robot shows it (time scaling included) while
//                               the robot executes it
//             plan              std_msgs/String (latched): what a plan model understood of the
//                               command, as JSON (model::plans_json), before its trajectory; a
//                               command it refuses gets an "error: ... refused ..." status and
//                               neither plan nor trajectory
//             status            std_msgs/String (latched): "ready ...", "planning ...",
//                               "published ...", "executing ...", "completed ...", "error: ..."
// Private parameters (set from config/node/*.yaml by the launch file): ~robot (required),
// ~hardware, ~model, ~execute, ~rate, ~seconds, ~fit (~time_scaling, its old name: auto = time),
// ~package_root (relative paths are resolved against it), ~frame_id. A bad command is reported on
// status and in the log; it never moves the robot. A command that arrives while another is
// executing replaces it: the running one brakes to a stop within the limits, the new one starts
// from where the robot stopped.
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <iomanip>
#include <mutex>
#include <optional>
#include <sstream>

#include "jl2p/run/service.hpp"
#include "jl2p/util/error.hpp"
#include "ros_messages.hpp"

namespace jl2p::ros_node {
namespace {

std::string ms(double seconds) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << seconds * 1e3 << " ms";
  return text.str();
}

class Node {
 public:
  Node(ros::NodeHandle& nh, const run::RunSettings& settings, bool execute, double rate_hz,
       std::string frame_id)
      : session_(settings), execute_(execute), frame_id_(std::move(frame_id)) {
    trajectory_pub_ = nh.advertise<trajectory_msgs::JointTrajectory>("joint_trajectory", 10);
    joint_state_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    human_pub_ = nh.advertise<visualization_msgs::MarkerArray>("human_motion", 10);
    status_pub_ = nh.advertise<std_msgs::String>("status", 10, /*latch=*/true);
    plan_pub_ = nh.advertise<std_msgs::String>("plan", 10, /*latch=*/true);
    command_sub_ = nh.subscribe("command", 10, &Node::on_command, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / rate_hz), &Node::on_timer, this);
    try {
      session_.load_model();
    } catch (const Error& e) {
      // Motion files still work over `jl2p run`; here every sentence will report this.
      status("error: " + std::string(e.what()));
    }
    status("ready: robot " + session_.robot_name() + " on " + session_.backend() +
           (execute_ ? "" : " (not executing)"));
  }

  // The worker: plans and executes one command at a time until ROS shuts down.
  void run() {
    while (ros::ok()) {
      std::string command;
      {
        std::unique_lock lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(100), [&] { return pending_.has_value(); });
        if (!pending_) continue;
        command = std::move(*pending_);
        pending_.reset();
        stop_ = false;
      }
      handle(command, ++count_);
    }
    stop_ = true;
  }

  void shutdown() {
    stop_ = true;
    wake_.notify_all();
  }

 private:
  void status(const std::string& text) {
    std_msgs::String msg;
    msg.data = text;
    status_pub_.publish(msg);
    if (text.rfind("error", 0) == 0) {
      ROS_ERROR_STREAM("jl2p_node: " << text);
    } else {
      ROS_INFO_STREAM("jl2p_node: " << text);
    }
  }

  void on_command(const std_msgs::String::ConstPtr& msg) {
    const std::lock_guard lock(mutex_);
    pending_ = msg->data;
    stop_ = true;  // a running execution brakes to a stop; the new command follows
    wake_.notify_all();
  }

  void handle(const std::string& sentence, long index) {
    const std::string source = "command " + std::to_string(index);
    run::PlannedCommand plan;
    try {
      const auto received = std::chrono::steady_clock::now();
      plan = session_.plan_sentence(sentence, source);
      if (!plan.plan_json.empty()) {  // what was understood, before the trajectory
        std_msgs::String understood;
        understood.data = plan.plan_json;
        plan_pub_.publish(understood);
        status(source + ": " + plan.understood);
      }
      trajectory_pub_.publish(to_trajectory_msg(plan, ros::Time::now(), frame_id_));
      const double latency =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - received).count();
      std::ostringstream text;
      text << "published " << source << ": " << plan.joint_names.size() << " joints, "
           << plan.times_s.size() << " points, " << std::fixed << std::setprecision(2)
           << (plan.times_s.empty() ? 0.0 : plan.times_s.back()) << " s; command to trajectory "
           << ms(latency) << " (generate " << ms(plan.generate_s) << ", retarget "
           << ms(plan.retarget_s) << ")";
      status(text.str());
      // The fidelity lines (keypoint error, unreachable frames, time scaling, verdict).
      std::istringstream lines(plan.fidelity);
      for (std::string line; std::getline(lines, line);) status(source + ": " + line);
    } catch (const std::exception& e) {
      status("error: " + std::string(e.what()));  // nothing moved
      return;
    }
    if (!execute_) return;
    {
      const std::lock_guard lock(motion_mutex_);
      human_ = std::make_shared<const run::PlannedCommand>(plan);
      human_start_ = ros::Time::now();
      last_frame_published_ = static_cast<std::size_t>(-1);
    }
    status("executing " + source);
    try {
      const run::ExecutedCommand done = session_.execute(plan, &stop_);
      std::ostringstream text;
      text << (done.completed            ? "completed "
               : done.stopped_on_request ? "replaced "
                                         : "error: ")
           << source << ": " << done.outcome << ": " << done.message << "; max velocity "
           << std::fixed << std::setprecision(0) << done.max_velocity_fraction * 100.0
           << "% of limit, max acceleration " << done.max_acceleration_fraction * 100.0
           << "% of limit, within limits: " << (done.within_limits ? "yes" : "NO")
           << ", commands limited: " << done.limited_commands
           << ", position-clamped: " << done.position_clamped_commands << ", tracking error "
           << std::setprecision(4) << done.max_tracking_error << " rad";
      status(text.str());
    } catch (const std::exception& e) {
      status("error: " + source + ": " + e.what());
    }
    const std::lock_guard lock(motion_mutex_);
    human_.reset();
  }

  void on_timer(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    try {
      std::vector<double> positions, velocities;
      session_.read_joints(positions, velocities);
      joint_state_pub_.publish(to_joint_state_msg(joint_names_, positions, velocities, now));
    } catch (const Error& e) {
      ROS_WARN_STREAM_THROTTLE(5.0, "jl2p_node: joint_states: " << e.what());
    }
    const std::lock_guard lock(motion_mutex_);
    if (!human_ || human_->human.empty()) return;
    // The last frame the robot has reached by now (time scaling included).
    const double t = (now - human_start_).toSec();
    std::size_t frame =
        last_frame_published_ == static_cast<std::size_t>(-1) ? 0 : last_frame_published_;
    while (frame + 1 < human_->human.size() && run::human_frame_time_s(*human_, frame + 1) <= t)
      ++frame;
    if (run::human_frame_time_s(*human_, frame) > t || frame == last_frame_published_) return;
    last_frame_published_ = frame;
    human_pub_.publish(to_skeleton_markers(*human_, frame, now, frame_id_));
  }

  run::RunService session_;
  std::vector<std::string> joint_names_ = session_.hardware_joint_names();
  bool execute_;
  std::string frame_id_;
  ros::Publisher trajectory_pub_, joint_state_pub_, human_pub_, status_pub_, plan_pub_;
  ros::Subscriber command_sub_;
  ros::Timer timer_;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::string> pending_;
  std::atomic<bool> stop_{false};
  long count_ = 0;

  std::mutex motion_mutex_;
  std::shared_ptr<const run::PlannedCommand> human_;  // the command executing, for its skeleton
  ros::Time human_start_;
  std::size_t last_frame_published_ = static_cast<std::size_t>(-1);
};

std::string resolve(const std::string& root, const std::string& path) {
  if (path.empty() || root.empty() || path.front() == '/') return path;
  return (std::filesystem::path(root) / path).lexically_normal().string();
}

}  // namespace
}  // namespace jl2p::ros_node

int main(int argc, char** argv) {
  ros::init(argc, argv, "jl2p_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  using jl2p::ros_node::resolve;
  try {
    jl2p::run::RunSettings settings;  // the defaults, then the parameters given
    std::string root, robot, hardware, model = settings.model, frame_id, fit = settings.fit,
                                       time_scaling;
    bool execute = true;
    double rate = 50.0, seconds = 0.0;
    pnh.param<std::string>("package_root", root, "");
    if (!pnh.getParam("robot", robot) || robot.empty()) {
      throw jl2p::InputError("~robot", "is required (a robot name or mapping .yaml)");
    }
    pnh.param<std::string>("hardware", hardware, "");
    pnh.param<std::string>("model", model, model);
    pnh.param("allow_limiting", settings.allow_limiting, settings.allow_limiting);
    pnh.param("play_refused", settings.play_refused, settings.play_refused);
    pnh.param("execute", execute, execute);
    pnh.param("rate", rate, rate);
    const bool seconds_given = pnh.getParam("seconds", seconds);  // else the model's own
    const bool fit_given = pnh.getParam("fit", fit);
    if (pnh.getParam("time_scaling", time_scaling)) {  // the old name: auto | none
      if (fit_given) {
        throw jl2p::InputError("~time_scaling", "is the old name of ~fit: give one of the two");
      }
      if (time_scaling != "auto" && time_scaling != "none") {
        throw jl2p::InputError("~time_scaling",
                               "expected 'auto' or 'none', got '" + time_scaling + "'");
      }
      fit = time_scaling == "none" ? "none" : "time";
      ROS_WARN("~time_scaling is deprecated: use ~fit: %s", fit.c_str());
    }
    pnh.param<std::string>("frame_id", frame_id, "world");
    if (!(rate > 0.0 && rate <= 1000.0)) throw jl2p::InputError("~rate", "must be in (0, 1000] Hz");
    const bool robot_is_path =
        robot.find('/') != std::string::npos ||
        (robot.size() > 5 && robot.compare(robot.size() - 5, 5, ".yaml") == 0);
    settings.robot = robot_is_path ? resolve(root, robot) : robot;
    settings.hardware = resolve(root, hardware);
    settings.model = resolve(root, model);
    if (seconds_given) settings.seconds = seconds;
    settings.fit = fit;  // checked by RunService: time, amplitude, auto or none
    jl2p::ros_node::Node node(nh, settings, execute, rate, frame_id);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    node.run();
    spinner.stop();
    return 0;
  } catch (const jl2p::Error& e) {
    ROS_FATAL_STREAM("jl2p_node: " << e.what());
    return static_cast<int>(e.exit_code());
  }
}
