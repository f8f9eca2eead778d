// The settings of the simulated backend (hw/backends/sim): its per-joint dynamics, noise,
// latency and the faults it injects. Every hardware config holds them, whatever its backend:
// a dry run of any config runs on the sim. Units: radians (or metres), seconds.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace jl2p::hw {

struct SimJointParams {
  double time_constant_s = 0.02;  // >= 0; 0 means "moves at max_velocity straight to c"
  double max_velocity = 1.0;      // > 0, rad/s (the loader defaults it to the velocity limit)
  double initial_position = 0.0;  // rad
};

// Faults injected on purpose, to test that the executor stops the robot. A "cycle" is one
// read() call; a fault set to start after N cycles is in force from read number N + 1 on.
struct SimFaults {
  // Every call (read, write, deactivate) fails from then on, like a bus that went silent.
  std::optional<long> stop_answering_after_cycles;
  // `count` consecutive read/write calls fail, then the sim answers again (retry test).
  struct Transient {
    long after_cycles = 0;
    int count = 1;
  };
  std::optional<Transient> transient_failure;
  // The joint stops moving (a jammed gearbox): its position no longer follows commands.
  struct Stuck {
    std::size_t joint = 0;
    long after_cycles = 0;
  };
  std::optional<Stuck> stuck_joint;
  // The joint creeps away at `rate` rad/s whatever is commanded (a slipping coupling).
  struct Drift {
    std::size_t joint = 0;
    double rate = 0.1;
    long after_cycles = 0;
  };
  std::optional<Drift> drifting_joint;
};

struct SimConfig {
  std::vector<SimJointParams> joints;  // one per joint name
  double noise_stddev = 0.0;           // rad, >= 0
  double latency_s = 0.0;              // >= 0
  std::uint64_t seed = 1;
  SimFaults faults;
};

}  // namespace jl2p::hw
