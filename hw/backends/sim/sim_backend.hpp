// The sim as a backend type (`backend: sim`), and the reader of the `sim:` section and the
// joints' `sim:` entries, which every hardware config has whatever its backend (a dry run of
// any config runs on the sim).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/hw/backend.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/hw/sim_config.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::hw {

BackendType sim_backend_type();
// The settings of `backend: sim` (it has none of its own: the sim reads HardwareConfig::sim).
std::shared_ptr<const BackendSettings> sim_backend_settings();
// The sim of `config`'s joints, on `clock`: the backend of `backend: sim` and of every dry run.
std::unique_ptr<HardwareInterface> make_simulated(const HardwareConfig& config, const Clock& clock);

// A joint's sim parameters from its optional `sim:` entry: as fast as its velocity limit,
// starting at 0 where 0 is strictly inside the limits, else at their middle.
SimJointParams parse_sim_joint(const YamlNode& joint, const JointLimits& limits);
// The `sim:` section (seed, noise, latency, injected faults) into `sim`, whose joints are
// `names`; nothing where the file has none.
void parse_sim_section(const std::optional<YamlNode>& node, const std::vector<std::string>& names,
                       SimConfig& sim);

}  // namespace jl2p::hw
