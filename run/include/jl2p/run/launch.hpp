// The node's parameter files (config/node/*.yaml) and the standalone launch files
// (launch/*.yaml) that `jl2p run --launch` reads on machines without ROS.
//
// Parameter file (also loaded by the ROS launch file into the node's private namespace):
//   robot: upper_body_11dof                    # robot name or mapping .yaml
//   hardware: config/hardware/sim.yaml         # hardware config
//   model: models/jl2p_procedural.jl2pmodel    # trained model (default: the shipped one)
//   execute: true                              # false: plan and publish, never move
//   rate: 50                                   # Hz, joint_states publication, (0, 1000]
//   seconds: 4                                 # length of a generated motion, (0, 600];
//                                              # absent: the model's own (see settings.hpp)
//   fit: auto                                  # time | amplitude | auto | none
//   allow_limiting: false                      # play trajectories slowed within the limits
//   play_refused: false                        # play a refused sentence as understood
// Relative paths are relative to the jl2p package root: the nearest directory above the file
// that holds package.xml (else the file's own directory).
//
// Standalone launch file:
//   parameters: ../config/node/upper_body_sim.yaml   # relative to this file
//   robot: so100_arm                # optional: any parameter above, overriding the file's
//   sentences: ["a person waves"]   # optional: run these; without it, one per line on stdin
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/run/settings.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::run {

struct NodeParameters {
  RunSettings session;  // robot, hardware, model, seconds, fit, allow_limiting, play_refused
  bool execute = true;
  double rate_hz = 50.0;
};

struct LaunchFile {
  NodeParameters parameters;
  std::optional<std::vector<std::string>> sentences;  // none: read stdin
};

// The package root for files under `file`'s directory (see above).
std::filesystem::path package_root_of(const std::filesystem::path& file);

// Reads the parameter keys of `node` into `params` (only those present), paths resolved
// against `root`. InputError naming file:line:col and the key on a bad value.
void read_node_parameters(const YamlNode& node, const std::filesystem::path& root,
                          NodeParameters& params);
NodeParameters load_node_parameters(const std::filesystem::path& path);
// Unknown keys, a missing robot, a bad value: one InputError naming file, line and key.
LaunchFile load_launch_file(const std::filesystem::path& path);

}  // namespace jl2p::run
