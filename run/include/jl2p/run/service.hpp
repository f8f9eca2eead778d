// RunSession behind a C++17-clean interface (standard types only), for the ROS node: the ROS 1
// message headers of Debian 12 do not compile as C++20 (std::allocator<void>::rebind), so
// nodes/ros is built as C++17 and reaches the pipeline through this header alone.
// Units: radians (metres), seconds; skeleton points in metres, z up, x forward.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/run/settings.hpp"

namespace jl2p::run {

class RunSession;
struct Plan;

struct PlannedCommand {
  std::string source;
  std::vector<std::string> joint_names;  // every joint of the robot model
  std::vector<double> times_s;
  std::vector<std::vector<double>> positions, velocities, accelerations;  // per step, per joint
  double generate_s = 0.0, retarget_s = 0.0;
  double human_fps = 12.5;
  // A plan model's reading of the sentence ("understood: ...") and the plan as JSON
  // (model::plans_json); empty for other models and for files.
  std::string understood, plan_json;
  // How closely the robot follows the human motion (jl2p/retarget/retarget.hpp's
  // print_fidelity), one line per measure; empty for a trajectory file.
  std::string fidelity;
  std::vector<std::array<std::array<double, 3>, 21>> human;  // per frame, per KIT joint (m)
  // Per frame of `human`: the trajectory time (s) at which the robot shows it, time scaling
  // included (RetargetResult::human_frame_times_s); frame / human_fps where empty.
  std::vector<double> human_times_s;
  std::shared_ptr<const Plan> plan;  // for execute() (jl2p/run/session.hpp)
};

// When the robot shows frame `frame` of the plan's human motion (s from the trajectory's start).
double human_frame_time_s(const PlannedCommand& plan, std::size_t frame);

struct ExecutedCommand {
  bool completed = false;
  bool stopped_on_request = false;
  std::string outcome;  // "completed", "stop_requested", "tracking_error", ...
  std::string message;
  double max_velocity_fraction = 0.0;      // max over joints of max |v| / velocity limit
  double max_acceleration_fraction = 0.0;  // max over joints of max |a| / acceleration limit
  long limited_commands = 0;               // held back by the velocity/acceleration limits
  long position_clamped_commands = 0;      // the trajectory asked a position outside the limits
  double max_tracking_error = 0.0;         // rad
  bool within_limits = true;
};

// Every method throws jl2p::Error (InputError / RuntimeError) on failure.
class RunService {
 public:
  explicit RunService(const RunSettings& settings);
  ~RunService();
  RunService(const RunService&) = delete;
  RunService& operator=(const RunService&) = delete;

  void load_model();
  std::string robot_name() const;
  std::string backend() const;
  std::vector<std::string> hardware_joint_names() const;

  PlannedCommand plan_sentence(const std::string& sentence, const std::string& source);
  ExecutedCommand execute(const PlannedCommand& command, const std::atomic<bool>* stop);
  // Hardware positions (and velocities, maybe empty), thread-safe against execute().
  void read_joints(std::vector<double>& positions, std::vector<double>& velocities);

 private:
  std::unique_ptr<RunSession> session_;
};

}  // namespace jl2p::run
