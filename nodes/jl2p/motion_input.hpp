// The options of every command that reads a human motion (retarget, render, plot, run
// --motion): which skeleton a BVH is in and the frame rate of a HumanML3D array, turned into
// the reader's options with the shipped skeleton maps and MMM reference model.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "jl2p/motion/motion_io.hpp"

namespace jl2p::cli {

struct MotionInputArgs {
  std::string skeleton;  // a skeleton map's name or file; empty: detect from the joint names
  std::optional<double> npy_fps;  // nothing: the array's usual rate
};

// Adds --skeleton and --npy-fps to `app`.
void add_motion_input_options(CLI::App& app, MotionInputArgs& args);

// The reader's options: the shipped MMM model, the KIT naming plus every shipped skeleton map
// (or only the one --skeleton names: InputError listing the known names for an unknown one).
MotionReadOptions motion_read_options(const MotionInputArgs& args);

// The motion formats, for option help texts.
inline constexpr const char* kMotionFormats =
    ".csv, .json, .bvh (KIT, LAFAN1, CMU or Mixamo names), .xml (KIT-ML MMM) or .npy "
    "(HumanML3D joints)";

}  // namespace jl2p::cli
