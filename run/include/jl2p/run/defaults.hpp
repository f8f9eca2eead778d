// The files jl2p uses when the user names none, in one place for every command, the launch
// files' readers and the ROS node (relative to a checkout or the package root; see
// jl2p/util/data_dir.hpp). C++17-clean: the ROS node includes it.
#pragma once

namespace jl2p::run {

// The model of `generate`, `render`, `run` and the ROS node: the plan model (the sequence model,
// models/sequence_procedural.jl2pmodel, and the paper's JL2P, models/jl2p_procedural.jl2pmodel,
// are one --model away).
inline constexpr const char* kDefaultModelFile = "models/plan_procedural.jl2pmodel";
// Skeleton maps for BVH files of other namings (LAFAN1, CMU, Mixamo), and the MMM reference
// model that KIT-ML's .xml motions need.
inline constexpr const char* kSkeletonsFolder = "config/skeletons";
inline constexpr const char* kMmmModelFile = "config/skeletons/mmm_reference_model.xml";
// No hardware config given (an empty path): `run` and the ROS node simulate the robot's own
// joints (hw::simulated_robot), with the settings of config/hardware/sim.yaml.

}  // namespace jl2p::run
