// What a run session is asked to do, in plain standard types: one struct for every front end,
// filled once from `jl2p run`'s options, a node parameter file (launch.hpp) or the ROS node's
// parameters, and checked where the session starts (RunSession: InputError naming the setting).
// C++17-clean: the ROS node includes it.
#pragma once

#include <optional>
#include <string>

#include "jl2p/run/defaults.hpp"

namespace jl2p::run {

struct RunSettings {
  std::string robot;     // robot name or mapping .yaml
  std::string hardware;  // hardware config .yaml; empty: the sim of the robot's own joints
  std::string model = kDefaultModelFile;
  // Length of a generated motion, (0, 600] s; nothing: the model's own (a sequence model's
  // predicted duration of the command, 4 s for JL2P).
  std::optional<double> seconds;
  bool dry_run = false;  // the sim on a manual clock: deterministic, faster than real time
  // Play trajectory files the limits cannot follow slowed within them (else refused); on top
  // of the hardware config's executor.allow_limiting.
  bool allow_limiting = false;
  // How retargeted motions fit the robot: time | amplitude | auto | none
  // (jl2p/retarget/retarget.hpp; a sentence's plan gives the spans auto keeps).
  std::string fit = "auto";
  // A plan model's refused sentence (model::understand_commands) is an InputError before any
  // motion unless this is set: then it is played as understood, with a warning.
  bool play_refused = false;
};

}  // namespace jl2p::run
