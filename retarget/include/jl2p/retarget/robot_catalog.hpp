// Finding a robot's mapping by name, for the command line.
//
// `--robot NAME` means NAME_mapping.yaml in the first of these directories that has it:
// $JL2P_ROBOTS_DIR, ./config/robots, and the config/robots of jl2p's shipped files
// (jl2p/util/data_dir.hpp: installed, or the source tree of the build the program runs from). A
// path to an existing .yaml file is taken as the mapping itself.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "jl2p/retarget/robot_model.hpp"

namespace jl2p {

std::vector<std::filesystem::path> robot_search_dirs();
// The search directories as one comma-separated line, for errors that found no robot.
std::string describe_robot_search_dirs();
// The robot names (NAME of NAME_mapping.yaml) found in the search directories, sorted.
std::vector<std::string> known_robots();
// The mapping file for `robot`; InputError naming `where` and listing the known robots.
std::filesystem::path resolve_robot_mapping(const std::string& robot, const std::string& where);
// Whether a robot given by a mapping (a name or a mapping file) keeps the virtual joints of its
// moving base (`base_x`, ...: what IK solves for and `jl2p retarget` writes) or only the
// joints a hardware config drives.
enum class BaseJoints { kLeftOut, kIncluded };

// The robot model of `robot`: a robot file (.yaml, .yml or .urdf) as it is, a mapping file or a
// shipped robot's name (the robot of the mapping, with its base's joints if `base` says so).
// InputError naming `where` for an unknown name or a bad file.
RobotModel load_robot_model_or_name(const std::string& robot, const std::string& where,
                                    BaseJoints base = BaseJoints::kLeftOut);

}  // namespace jl2p
