#include "jl2p/retarget/robot_catalog.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "jl2p/retarget/mapping.hpp"
#include "jl2p/util/data_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p {
namespace {

constexpr std::string_view kMappingSuffix = "_mapping.yaml";

}  // namespace

std::vector<std::filesystem::path> robot_search_dirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("JL2P_ROBOTS_DIR"); env && *env) dirs.emplace_back(env);
  dirs.emplace_back("config/robots");
  dirs.push_back(shipped_file("config/robots"));  // jl2p/util/data_dir.hpp
  return dirs;
}

std::string describe_robot_search_dirs() {
  std::vector<std::string> dirs;
  for (const auto& dir : robot_search_dirs()) dirs.push_back(dir.string());
  return join(dirs);
}

std::vector<std::string> known_robots() {
  std::set<std::string> names;
  for (const auto& dir : robot_search_dirs()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string file = entry.path().filename().string();
      if (file.size() > kMappingSuffix.size() &&
          file.compare(file.size() - kMappingSuffix.size(), kMappingSuffix.size(),
                       kMappingSuffix) == 0) {
        names.insert(file.substr(0, file.size() - kMappingSuffix.size()));
      }
    }
  }
  return {names.begin(), names.end()};
}

std::filesystem::path resolve_robot_mapping(const std::string& robot, const std::string& where) {
  const std::filesystem::path as_path(robot);
  if (as_path.extension() == ".yaml" || as_path.extension() == ".yml") {
    if (!std::filesystem::is_regular_file(as_path))
      throw InputError(where, robot + ": no such file");
    return as_path;
  }
  for (const auto& dir : robot_search_dirs()) {
    const auto candidate = dir / (robot + std::string(kMappingSuffix));
    if (std::filesystem::is_regular_file(candidate)) return candidate;
  }
  const std::string list = join(known_robots());
  if (list.empty()) {  // say where: an installed jl2p without its share folder, say
    throw InputError(where, "unknown robot '" + robot + "' (no robots found in " +
                                describe_robot_search_dirs() + "; give a mapping .yaml file)");
  }
  throw InputError(
      where, "unknown robot '" + robot + "' (known: " + list + "; or give a mapping .yaml file)");
}

RobotModel load_robot_model_or_name(const std::string& robot, const std::string& where,
                                    BaseJoints base) {
  const auto robot_of = [&](const Mapping& mapping) {
    return base == BaseJoints::kIncluded ? *mapping.ik_model : *mapping.robot;
  };
  const std::string extension = std::filesystem::path(robot).extension().string();
  if (extension == ".yaml" || extension == ".yml" || extension == ".urdf") {
    if (!std::filesystem::is_regular_file(robot)) throw InputError(where, robot + ": no such file");
    // A mapping names its robot file under `robot:`; a robot description has `joints:`.
    if (extension != ".urdf") {
      const YamlNode root = YamlNode::load_file(robot);
      if (root.is_map() && root.has("robot") && !root.has("joints"))
        return robot_of(load_mapping(robot));
    }
    return load_robot_model(robot);
  }
  return robot_of(load_mapping(resolve_robot_mapping(robot, where)));
}

}  // namespace jl2p
