// libFuzzer targets for the readers of untrusted files: MMM motion and model XML, NumPy .npy,
// BVH, annotation JSON, jl2p's own motion CSV/JSON and joint trajectories, and the YAML
// readers (robot models and hardware configs; the training config's keys). Each reader must either
// return or throw jl2p::InputError; anything else (a crash, a sanitizer report, another exception)
// is a bug.
//
// Built only with -DJL2P_FUZZ=ON and clang (see CMakeLists.txt beside this file); the target is
// chosen at compile time by JL2P_FUZZ_TARGET.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "jl2p/data/annotations.hpp"
#include "jl2p/data/humanml3d.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/motion/bvh.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/robot_model.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/npy.hpp"
#include "jl2p/util/yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
#if JL2P_FUZZ_TARGET == 1
    const jl2p::MmmMotion motion = jl2p::parse_mmm_motion(bytes, "fuzz_mmm.xml");
    (void)motion.frame_count();
#elif JL2P_FUZZ_TARGET == 2
    (void)jl2p::parse_mmm_model(bytes, "fuzz_model.xml").nodes.size();
#elif JL2P_FUZZ_TARGET == 3
    (void)jl2p::parse_npy(bytes, "fuzz.npy").values.size();
#elif JL2P_FUZZ_TARGET == 4
    (void)jl2p::parse_motion_bvh(bytes, "fuzz.bvh").frame_count();
#elif JL2P_FUZZ_TARGET == 5
    (void)jl2p::parse_annotations(bytes, "fuzz.json").size();
    (void)jl2p::parse_humanml3d_texts(bytes, "id", 1.0, "fuzz.txt").size();
#elif JL2P_FUZZ_TARGET == 6
    (void)jl2p::parse_motion_csv(bytes, "fuzz.csv").frame_count();
    (void)jl2p::parse_motion_json(bytes, "fuzz.json").frame_count();
#elif JL2P_FUZZ_TARGET == 7
    const std::string text(bytes);
    (void)jl2p::hw::parse_hardware_config(jl2p::YamlNode::load_string(text, "fuzz_hw.yaml"))
        .joint_names.size();
    (void)jl2p::parse_robot_yaml(text, "fuzz_robot.yaml").dof_count();
#elif JL2P_FUZZ_TARGET == 8
    (void)jl2p::parse_trajectory_csv(bytes, "fuzz.csv").step_count();
    (void)jl2p::parse_trajectory_json(bytes, "fuzz.json").step_count();
#else
#error "JL2P_FUZZ_TARGET must be 1..8"
#endif
  } catch (const jl2p::InputError&) {
    // Expected for bad input.
  }
  return 0;
}
