// jl2p_node on a real ROS 1 master: roscore on 127.0.0.1 at a free port, the node started by
// roslaunch with launch/jl2p_sim.launch on the sim
// with an untrained model file (run_test_model.hpp), a sentence published with `rostopic pub`,
// the JointTrajectory received with `rostopic echo` and checked (the robot's joint names,
// within limits, a plausible duration); a malformed command gets an error on `status` and the
// node keeps serving; a command while another executes replaces it. Skipped, with the reason, where
// ROS or the node is not installed.
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <algorithm>
#include <sstream>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/testing/process.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/yaml.hpp"
#include "run_test_model.hpp"

namespace jl2p {
namespace {

using Clock = std::chrono::steady_clock;

bool executable(const std::string& path) {
  return !path.empty() && access(path.c_str(), X_OK) == 0;
}

std::string which(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = dirs.substr(start, end - start) + "/" + program;
    if (executable(candidate)) return candidate;
    start = end + 1;
  }
  return {};
}

int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(fd);
  return ntohs(address.sin_port);
}

// A background process with its standard output on a pipe; killed (its process group) at the end.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv) {
    int fds[2];
    EXPECT_EQ(pipe(fds), 0);
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      dup2(fds[1], STDOUT_FILENO);
      close(fds[0]);
      close(fds[1]);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
    setpgid(pid_, pid_);
    close(fds[1]);
    out_ = fds[0];
    fcntl(out_, F_SETFL, O_NONBLOCK);
  }
  ~Child() {
    if (pid_ > 0) {
      kill(-pid_, SIGINT);
      const auto deadline = Clock::now() + std::chrono::seconds(10);
      int status = 0;
      while (waitpid(pid_, &status, WNOHANG) == 0) {
        if (Clock::now() > deadline) {
          kill(-pid_, SIGKILL);
          waitpid(pid_, &status, 0);
          break;
        }
        poll(nullptr, 0, 20);  // waiting for the child to end, not for an event to happen
      }
    }
    if (out_ >= 0) close(out_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // Reads standard output until `text` appears (true) or the deadline passes (false).
  bool wait_for(const std::string& text, double seconds) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    while (output_.find(text, searched_) == std::string::npos) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) return false;
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      char buffer[4096];
      const ssize_t n = read(out_, buffer, sizeof buffer);
      if (n == 0) return output_.find(text, searched_) != std::string::npos;  // ended
      if (n > 0) output_.append(buffer, static_cast<std::size_t>(n));
    }
    return true;
  }
  const std::string& output() const { return output_; }
  // Later wait_for() calls look only at output after what has been read so far.
  void mark() { searched_ = output_.size(); }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string output_;
  std::size_t searched_ = 0;
};

class RosNode : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* tool : {"roscore", "rostopic", "roslaunch"}) {
      if (which(tool).empty())
        GTEST_SKIP() << tool << " not installed (ROS 1: see scripts/install-deps.sh)";
    }
    if (!executable(JL2P_NODE_PATH))
      GTEST_SKIP() << "jl2p_node not built: roscpp was not found at configure time";
    const int port = free_port();
    setenv("ROS_MASTER_URI", ("http://127.0.0.1:" + std::to_string(port)).c_str(), 1);
    setenv("ROS_IP", "127.0.0.1", 1);
    unsetenv("ROS_HOSTNAME");
    setenv("ROS_HOME", dir_.path().c_str(), 1);
    setenv("ROS_LOG_DIR", (dir_.path() / "log").c_str(), 1);
    setenv("PYTHONUNBUFFERED", "1", 1);  // rostopic echo's messages reach the pipe as they come
    roscore_ =
        std::make_unique<Child>(std::vector<std::string>{"roscore", "-p", std::to_string(port)});
    // The master is up when rostopic can talk to it (bounded retries).
    const auto deadline = Clock::now() + std::chrono::seconds(30);
    while (testing::run_process({which("rostopic"), "list"}).exit_code != 0) {
      ASSERT_LT(Clock::now(), deadline) << "roscore did not come up";
    }
    model_ = (dir_.path() / "untrained.jl2pmodel").string();
    run::write_untrained_model(model_, 64, 5);
  }

  // The node as users start it: roslaunch with the package's launch file (config/node's
  // upper_body_sim.yaml: the 11-DOF upper body on the sim, 4 s motions), the test's model.
  std::unique_ptr<Child> start_node(const std::vector<std::string>& arguments = {}) {
    setenv("ROS_PACKAGE_PATH", JL2P_SOURCE_DIR, 1);
    setenv("JL2P_NODE", JL2P_NODE_PATH, 1);
    setenv("JL2P_BIN", JL2P_CLI_BIN, 1);
    std::vector<std::string> argv{"roslaunch", "jl2p", "jl2p_sim.launch", "model:=" + model_};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    return std::make_unique<Child>(argv);
  }

  static void publish(const std::string& sentence, const std::string& topic = "/command") {
    const auto r = testing::run_process(
        {which("rostopic"), "pub", "-1", topic, "std_msgs/String", "data: '" + sentence + "'"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }

  // Waits until `topic` has a subscriber besides none (an echo process that connected).
  static void wait_subscribed(const std::string& topic) {
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    for (;;) {
      const auto info = testing::run_process({which("rostopic"), "info", topic});
      const auto at = info.out.find("Subscribers:");
      if (at != std::string::npos && info.out.find("* /", at) != std::string::npos) return;
      ASSERT_LT(Clock::now(), deadline) << "nobody subscribed to " << topic << ": " << info.out;
    }
  }

  testing::TempDir dir_;
  std::unique_ptr<Child> roscore_;
  std::string model_;
};

TEST_F(RosNode, PublishesATrajectoryWithinLimitsForASentenceAndReportsABadCommand) {
  const auto node = start_node();
  Child status({"rostopic", "echo", "/status"});
  ASSERT_TRUE(status.wait_for("ready: robot upper_body_11dof on sim", 60)) << status.output();

  Child trajectory({"rostopic", "echo", "-n", "1", "/joint_trajectory"});
  Child states({"rostopic", "echo", "/joint_states"});
  wait_subscribed("/joint_trajectory");
  wait_subscribed("/joint_states");
  publish("a person waves with the right hand");
  ASSERT_TRUE(trajectory.wait_for("time_from_start", 60)) << status.output();
  ASSERT_TRUE(trajectory.wait_for("---", 30));
  // Until the command completes, the joint states are read as they come (a full pipe would
  // stall rostopic).
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!status.wait_for("completed command 1", 0.1)) {
    ASSERT_LT(Clock::now(), deadline) << status.output();
    states.wait_for("(never printed)", 0.1);
  }
  // The joint states carry the moving joints' velocities (the sim's), not zeros.
  double fastest = 0.0;
  std::istringstream state_lines(states.output());
  for (std::string line; std::getline(state_lines, line);) {
    if (line.rfind("velocity: [", 0) != 0) continue;
    std::istringstream values(line.substr(11));
    for (std::string value; std::getline(values, value, ',');)
      fastest = std::max(fastest, std::abs(std::atof(value.c_str())));
  }
  EXPECT_GT(fastest, 0.1) << states.output().substr(0, 3000);
  // The plan's fidelity came before it executed: keypoint errors, the timing, the verdict.
  EXPECT_THAT(status.output(), ::testing::HasSubstr("command 1: keypoint error (mm): median"));
  EXPECT_THAT(status.output(), ::testing::HasSubstr("command 1: fit: auto; "));
  EXPECT_THAT(status.output(), ::testing::HasSubstr("command 1: follows the human motion: "));

  // The message as YAML: the robot's joints, every point within limits, a plausible duration.
  std::string text = trajectory.output();
  text = text.substr(0, text.find("\n---"));
  const YamlNode msg = YamlNode::load_string(text, "joint_trajectory");
  const Mapping mapping = load_mapping(resolve_robot_mapping("upper_body_11dof", "test"));
  const std::vector<std::string> names = mapping.ik_model->dof_names();
  const std::vector<JointLimits> limits = mapping.ik_model->dof_limits();
  std::vector<std::string> got;
  for (const auto& n : msg["joint_names"].elements()) got.push_back(n.as<std::string>());
  EXPECT_EQ(got, names);
  const auto points = msg["points"].elements();
  ASSERT_GT(points.size(), 10u);
  double previous_time = -1.0;
  for (const auto& p : points) {
    const auto positions = p["positions"].elements();
    ASSERT_EQ(positions.size(), names.size());
    for (std::size_t j = 0; j < names.size(); ++j) {
      EXPECT_TRUE(limits[j].contains(positions[j].as<double>())) << names[j];
    }
    const auto velocities = p["velocities"].elements();
    ASSERT_EQ(velocities.size(), names.size());
    for (std::size_t j = 0; j < names.size(); ++j) {
      EXPECT_LE(std::abs(velocities[j].as<double>()), limits[j].velocity * (1 + 1e-6)) << names[j];
    }
    const double t = p["time_from_start"]["secs"].as<double>() +
                     1e-9 * p["time_from_start"]["nsecs"].as<double>();
    EXPECT_GT(t, previous_time);
    previous_time = t;
  }
  // 4 s of motion, plus the ramp from the start pose and the braking at the end.
  EXPECT_GE(previous_time, 4.0);
  EXPECT_LT(previous_time, 10.0);
  EXPECT_THAT(status.output(), ::testing::HasSubstr("command to trajectory"));

  // A malformed command: an error on status, nothing executed, and the node serves on.
  status.mark();
  publish("   ");
  ASSERT_TRUE(status.wait_for("error: command 2: has no words", 30)) << status.output();
  // Commands while one executes replace it: the running one brakes to a stop within limits,
  // the next one starts from there; once they stop coming, the last one completes.
  status.mark();
  {
    Child repeating({"rostopic", "pub", "-r", "5", "/command", "std_msgs/String",
                     "data: 'a person walks forward'"});
    ASSERT_TRUE(status.wait_for("stop_requested: stopped on request", 60)) << status.output();
  }
  EXPECT_THAT(status.output(), ::testing::HasSubstr("replaced command"));
  status.mark();
  ASSERT_TRUE(status.wait_for("completed command", 60)) << status.output();
  // No error status ("error: ..."; the fidelity lines speak of keypoint errors).
  EXPECT_THAT(status.output().substr(0, status.output().find("completed command")),
              ::testing::Not(::testing::HasSubstr("error: ")));
}

// In a namespace, with the trajectory remapped onto a controller's command topic and the robot's
// description loaded: the topics follow, robot_description holds `jl2p robot urdf`'s URDF, and
// robot_state_publisher turns the node's joint states into /tf.
TEST_F(RosNode, RunsInANamespaceWithRemappedTopicsAndTheRobotDescription) {
  if (!executable(JL2P_CLI_BIN)) GTEST_SKIP() << "the jl2p program is not built";
  const auto node = start_node(
      {"ns:=arm", "trajectory_topic:=/arm_controller/command", "description:=upper_body_11dof"});
  Child status({"rostopic", "echo", "/arm/status"});
  ASSERT_TRUE(status.wait_for("ready: robot upper_body_11dof on sim", 60)) << status.output();
  const auto description =
      testing::run_process({which("rosparam"), "get", "/arm/robot_description"});
  EXPECT_EQ(description.exit_code, 0) << description.err;
  EXPECT_THAT(description.out, ::testing::AllOf(::testing::HasSubstr("<robot"),
                                                ::testing::HasSubstr("upper_body_11dof")))
      << description.out.substr(0, 300);
  // robot_state_publisher publishes the robot's links from the node's joint states.
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  for (;;) {
    const auto tf = testing::run_process({which("rostopic"), "info", "/tf"});
    if (tf.out.find("/arm/robot_state_publisher") != std::string::npos) break;
    ASSERT_LT(Clock::now(), deadline) << "robot_state_publisher does not publish /tf: " << tf.out;
  }
  Child trajectory({"rostopic", "echo", "-n", "1", "/arm_controller/command"});
  wait_subscribed("/arm_controller/command");
  publish("a person waves with the right hand", "/arm/command");
  ASSERT_TRUE(trajectory.wait_for("time_from_start", 60)) << status.output();
  EXPECT_THAT(trajectory.output(), ::testing::HasSubstr("torso_yaw"));
}

}  // namespace
}  // namespace jl2p
