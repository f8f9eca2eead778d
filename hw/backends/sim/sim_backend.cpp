#include "sim/sim_backend.hpp"

#include <algorithm>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/text.hpp"
#include "sim/sim_hardware.hpp"

namespace jl2p::hw {
namespace {

class SimSettings final : public BackendSettings {
 public:
  std::unique_ptr<HardwareInterface> make(const HardwareConfig& config,
                                          const Clock& clock) const override {
    return make_simulated(config, clock);
  }
};

std::size_t fault_joint(const YamlNode& fault, const std::vector<std::string>& names) {
  const YamlNode node = fault["joint"];
  const auto name = node.as<std::string>();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) node.fail("unknown joint '" + name + "' (joints: " + join(names) + ")");
  return static_cast<std::size_t>(it - names.begin());
}

long non_negative_cycles(const YamlNode& node, std::string_view key) {
  const YamlNode value = node[key];
  const auto cycles = value.as<long>();
  if (cycles < 0) value.fail("must be >= 0");
  return cycles;
}

}  // namespace

void parse_sim_section(const std::optional<YamlNode>& node, const std::vector<std::string>& names,
                       SimConfig& sim) {
  if (!node) return;
  node->expect_keys({"seed", "noise_stddev", "latency_s", "faults"});
  sim.seed = node->get_or<std::uint64_t>("seed", sim.seed);
  sim.noise_stddev = node->get_or<double>("noise_stddev", sim.noise_stddev);
  if (sim.noise_stddev < 0.0) (*node)["noise_stddev"].fail("must be >= 0");
  sim.latency_s = node->get_or<double>("latency_s", sim.latency_s);
  if (sim.latency_s < 0.0) (*node)["latency_s"].fail("must be >= 0");
  const auto faults = node->find("faults");
  if (!faults) return;
  faults->expect_keys(
      {"stop_answering_after_cycles", "transient_failure", "stuck_joint", "drifting_joint"});
  if (faults->has("stop_answering_after_cycles")) {
    sim.faults.stop_answering_after_cycles =
        non_negative_cycles(*faults, "stop_answering_after_cycles");
  }
  if (const auto f = faults->find("transient_failure")) {
    f->expect_keys({"after_cycles", "count"});
    SimFaults::Transient t;
    t.after_cycles = non_negative_cycles(*f, "after_cycles");
    t.count = f->get<int>("count");
    if (t.count < 1) (*f)["count"].fail("must be >= 1");
    sim.faults.transient_failure = t;
  }
  if (const auto f = faults->find("stuck_joint")) {
    f->expect_keys({"joint", "after_cycles"});
    sim.faults.stuck_joint =
        SimFaults::Stuck{fault_joint(*f, names), non_negative_cycles(*f, "after_cycles")};
  }
  if (const auto f = faults->find("drifting_joint")) {
    f->expect_keys({"joint", "rate", "after_cycles"});
    sim.faults.drifting_joint = SimFaults::Drift{fault_joint(*f, names), f->get<double>("rate"),
                                                 non_negative_cycles(*f, "after_cycles")};
  }
}

SimJointParams parse_sim_joint(const YamlNode& joint, const JointLimits& limits) {
  SimJointParams params;
  params.max_velocity = limits.velocity;
  // 0 where it is strictly inside the limits, else their middle (never on a limit, where
  // noise alone would put the measured start outside and the executor would refuse).
  params.initial_position =
      limits.lower < 0.0 && 0.0 < limits.upper ? 0.0 : 0.5 * (limits.lower + limits.upper);
  const auto node = joint.find("sim");
  if (!node) return params;
  node->expect_keys({"time_constant_s", "max_velocity", "initial_position"});
  params.time_constant_s = node->get_or<double>("time_constant_s", params.time_constant_s);
  if (params.time_constant_s < 0.0) (*node)["time_constant_s"].fail("must be >= 0");
  params.max_velocity = node->get_or<double>("max_velocity", params.max_velocity);
  if (!(params.max_velocity > 0.0)) (*node)["max_velocity"].fail("must be > 0");
  params.initial_position = node->get_or<double>("initial_position", params.initial_position);
  if (!limits.contains(params.initial_position)) {
    (*node)["initial_position"].fail("must be within the joint's limits [" +
                                     format_number(limits.lower) + ", " +
                                     format_number(limits.upper) + "]");
  }
  return params;
}

BackendType sim_backend_type() {
  return {"sim", {}, [](const BackendYaml&) { return sim_backend_settings(); }};
}

std::shared_ptr<const BackendSettings> sim_backend_settings() {
  static const auto settings = std::make_shared<const SimSettings>();
  return settings;
}

std::unique_ptr<HardwareInterface> make_simulated(const HardwareConfig& config,
                                                  const Clock& clock) {
  return std::make_unique<SimHardware>(config.joint_names, config.sim, clock);
}

}  // namespace jl2p::hw
