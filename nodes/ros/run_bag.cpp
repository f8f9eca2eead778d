#include "run_bag.hpp"

#include <ros/time.h>
#include <rosbag/bag.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <vector>

#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"
#include "ros_messages.hpp"

namespace jl2p::ros_node {

std::vector<std::vector<double>> differentiated_velocities(const MeasuredJointStates& states) {
  const std::size_t rows = states.positions.size();
  std::vector<std::vector<double>> out(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t before = r == 0 ? 0 : r - 1, after = r + 1 < rows ? r + 1 : r;
    const double dt = states.times_s[after] - states.times_s[before];
    out[r].assign(states.positions[r].size(), 0.0);
    if (!(dt > 0.0)) continue;
    for (std::size_t j = 0; j < out[r].size(); ++j)
      out[r][j] = (states.positions[after][j] - states.positions[before][j]) / dt;
  }
  return out;
}

void write_run_bag(const std::string& path, const run::PlannedCommand& plan,
                   const MeasuredJointStates& states, const std::string& frame_id) {
  const std::string temporary = path + ".tmp-" + std::to_string(getpid());
  ros::Time::init();  // wall time, no master needed
  const ros::Time start = ros::Time::now();
  OutputGroup output;  // the temporary goes on an error or a signal
  output.add(temporary);
  // rosbag's destructor closes the file and throws if that fails (a full disk): with an error
  // already on its way that would end the process, so a bag that failed is closed here, and one
  // whose close failed too is left unclosed (its memory is kept until the process ends).
  auto bag = std::make_unique<rosbag::Bag>();
  try {
    bag->open(temporary, rosbag::bagmode::Write);
    bag->write("/joint_trajectory", start, to_trajectory_msg(plan, start, frame_id));
    for (std::size_t k = 0; k < states.times_s.size(); ++k) {
      const ros::Time stamp = start + ros::Duration(states.times_s[k]);
      bag->write(
          "/joint_states", stamp,
          to_joint_state_msg(
              states.joint_names, states.positions[k],
              k < states.velocities.size() ? states.velocities[k] : std::vector<double>{}, stamp));
    }
    for (std::size_t f = 0; f < plan.human.size(); ++f) {
      const ros::Time stamp = start + ros::Duration(run::human_frame_time_s(plan, f));
      bag->write("/human_motion", stamp, to_skeleton_markers(plan, f, stamp, frame_id));
    }
    bag->close();
  } catch (const std::exception& e) {
    try {
      bag->close();
    } catch (const std::exception&) {
      // Kept reachable (a leak checker sees it held) and never destroyed: its destructor would
      // throw again.
      // volatile: the store is kept though nothing reads it; trivially destroyed at exit.
      [[maybe_unused]] static rosbag::Bag* volatile unclosable = nullptr;
      unclosable = bag.release();
    }
    throw RuntimeError(path + ": could not write the bag: " + e.what());
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw RuntimeError(path + ": could not write the bag (rename failed)");
  }
  output.finish();
}

}  // namespace jl2p::ros_node
