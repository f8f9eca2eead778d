// Sentence (or motion, or trajectory) to robot: what `jl2p run` and the ROS node `jl2p_node`
// share. One RunSession owns the robot, the hardware (configured once, kept between commands
// so the robot continues from where it stopped) and, once a sentence arrives, the model.
//
//   sentence --TextToMotion--> Motion (mm, KIT skeleton) --retarget_motion--> JointTrajectory
//   (rad/m, the robot's joints, from the robot's current pose, within limits)
//   --TrajectoryExecutor--> hardware (sim by default), stoppable by a stop request.
//
// Units: radians (metres for prismatic joints), seconds; the human motion in millimetres.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "jl2p/hw/execution_summary.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/motion/motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/run/service.hpp"
#include "jl2p/run/settings.hpp"
#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p::run {

// One command made ready to execute.
struct Plan {
  std::string source;                              // "sentence 2", a file name
  std::string text;                                // the sentence, when there is one
  std::optional<Motion> human;                     // the generated or read human motion (mm)
  std::shared_ptr<const RetargetResult> retarget;  // the solve behind `trajectory`, when retargeted
  JointTrajectory trajectory;                      // every joint of the robot model, within limits
  JointTrajectory executable;                      // the same restricted to the hardware's joints
  std::vector<std::string> undriven;  // joints of the trajectory the hardware does not drive
  std::string understood;             // a plan model's reading of the sentence (understanding_text)
  std::string plan_json;              // the same as model::plans_json
  double generate_s = 0.0;            // wall time of text -> motion
  double retarget_s = 0.0;            // wall time of motion -> trajectory
};

class RunSession {
 public:
  // Loads the robot mapping and the hardware config (hw::load_hardware_for_robot), tightens the
  // mapping's limits to the hardware's (with_tighter_limits: every plan fits it) and opens
  // the hardware (hw::HardwareSession: InputError for bad files, RuntimeError when the
  // hardware cannot be opened). The model is loaded at the first sentence, or now with
  // load_model().
  // InputError naming the setting for a bad motion length or fit mode (settings.hpp).
  explicit RunSession(RunSettings settings);
  ~RunSession();
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;

  void load_model();
  bool model_loaded() const;

  const RunSettings& settings() const;
  const Mapping& mapping() const;  // the robot's, within the hardware's limits
  const hw::HardwareConfig& hardware_config() const;
  std::string backend() const;  // "sim", "dynamixel /dev/ttyUSB0"
  // Which limits plans are made within: the robot model's, tightened by the hardware config's
  // (limits_used_text in jl2p/retarget/robot_model.hpp).
  const std::string& limits_text() const;

  // Planning never moves the robot. It starts from the robot's current pose (the last read of
  // the hardware). InputError naming `source` for a bad sentence, motion or trajectory.
  Plan plan_sentence(const std::string& sentence, const std::string& source);
  // `keep_timing`: the spans FitMode::kAuto keeps the person's timing in (a sentence's, see
  // keep_timing.hpp); none for a motion file.
  Plan plan_motion(const Motion& motion, const std::string& source,
                   std::vector<TimeSpan> keep_timing = {});
  Plan plan_trajectory(const JointTrajectory& trajectory, const std::string& source);
  // By the file's extension: .csv/.json with a `time_s` column or "times_s" field is a
  // trajectory, else a motion (jl2p/motion/motion_io.hpp; `read` for .bvh, .xml, .npy).
  Plan plan_file(const std::filesystem::path& path, const MotionReadOptions& read = {});

  // Executes the plan on the session's hardware; `stop` (may be null) brakes it to a stop.
  // `log` (may be null) receives the execution log as the run goes.
  hw::ExecutionReport execute(const Plan& plan, const std::atomic<bool>* stop = nullptr,
                              hw::ExecutionLogSink* log = nullptr);
  // Ends the hardware session (hw::HardwareSession::close): a failure means the drives may
  // still be enabled. The destructor closes too, without a word.
  hw::HardwareResult close();
  hw::ExecutionSummary summarise(const hw::ExecutionReport& report) const;

  // The hardware's joint state now (positions per hardware joint, rad); RuntimeError when
  // the read fails. Safe to call from another thread while execute() runs: it then returns
  // the executor's latest read instead of reading the bus again.
  hw::JointState read_joints();

 private:
  class Impl;  // the robot, the hardware session and the model (run/src/session.cpp)
  std::unique_ptr<Impl> impl_;
};

// Tightens `mapping` to the hardware's limits (per joint the tighter of the robot model's and
// the config's: with_tighter_limits) so that every plan made with it fits the hardware, and
// returns which limits are used (limits_used_text). `file`: the hardware config file, empty for
// the sim of the robot's own joints. InputError naming the file for limits that exclude the
// robot's rest pose.
std::string plan_within_hardware(Mapping& mapping, const hw::HardwareConfig& hardware,
                                 const std::string& file);

// A plan in the C++17-clean form of jl2p/run/service.hpp (for the ROS node and its bag files);
// `mapping` is the robot's, for the fidelity lines.
PlannedCommand to_planned_command(std::shared_ptr<const Plan> plan, const Mapping& mapping);

}  // namespace jl2p::run
