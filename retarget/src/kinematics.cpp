#include "jl2p/retarget/kinematics.hpp"

#include <stdexcept>

namespace jl2p {

std::vector<Eigen::Vector3d> frame_positions(const RobotModel& model, const Eigen::VectorXd& q) {
  if (q.size() != model.dof_count()) {
    throw std::invalid_argument("frame_positions: " + std::to_string(q.size()) + " values for " +
                                std::to_string(model.dof_count()) + " joints");
  }
  KinematicsWorkspace<double> ws(model);
  forward_kinematics(model, q.data(), ws);
  std::vector<Eigen::Vector3d> out;
  out.reserve(model.frames().size());
  for (std::size_t f = 0; f < model.frames().size(); ++f) {
    out.push_back(frame_position(model, ws, static_cast<int>(f)));
  }
  return out;
}

}  // namespace jl2p
