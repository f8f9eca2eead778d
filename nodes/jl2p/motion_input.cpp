#include "motion_input.hpp"

#include <filesystem>

#include "jl2p/motion/skeleton_map.hpp"
#include "jl2p/run/defaults.hpp"
#include "jl2p/util/data_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {

void add_motion_input_options(CLI::App& app, MotionInputArgs& args) {
  app.add_option("--skeleton", args.skeleton,
                 "Skeleton of a .bvh motion: a name (kit, lafan1, cmu, mixamo) or a skeleton "
                 "map .yaml (default: found from the file's joint names)");
  app.add_option("--npy-fps", args.npy_fps,
                 "Frame rate of a .npy joint array, 1 to 1000 (default: 20 for HumanML3D's 22 "
                 "joints, 12.5 for KIT's 21)")
      ->check(number_in(1, kMaxFps, "frames per second"));
}

MotionReadOptions motion_read_options(const MotionInputArgs& args) {
  MotionReadOptions options;
  options.mmm_model = shipped_file(run::kMmmModelFile);
  options.npy_fps = args.npy_fps.value_or(0.0);
  const std::filesystem::path skeleton(args.skeleton);
  const std::string extension = skeleton.extension().string();
  if (extension == ".yaml" || extension == ".yml") {
    options.bvh_skeletons = {load_skeleton_map(skeleton)};
    return options;
  }
  for (SkeletonMap& map : load_skeleton_maps(shipped_file(run::kSkeletonsFolder)))
    options.bvh_skeletons.push_back(std::move(map));
  if (args.skeleton.empty()) return options;
  std::vector<std::string> names;
  for (const SkeletonMap& map : options.bvh_skeletons) {
    if (map.name == args.skeleton) {
      SkeletonMap chosen = map;  // copied: the list it lives in is replaced
      options.bvh_skeletons = {std::move(chosen)};
      return options;
    }
    names.push_back(map.name);
  }
  throw InputError("--skeleton", "unknown skeleton '" + args.skeleton + "' (known: " + join(names) +
                                     ", or a skeleton map .yaml file)");
}

}  // namespace jl2p::cli
