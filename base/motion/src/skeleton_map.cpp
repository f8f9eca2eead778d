#include "jl2p/motion/skeleton_map.hpp"

#include <algorithm>

#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p {

SkeletonMap kit_skeleton_map() {
  SkeletonMap map;
  map.name = "kit";
  map.description = "the KIT-ML joint names (jl2p's own BVH), metres";
  for (int j = 0; j < kit::kJointCount; ++j) {
    map.joints[static_cast<std::size_t>(j)] = {
        std::string(kit::kJointNames[static_cast<std::size_t>(j)])};
  }
  return map;
}

SkeletonMap parse_skeleton_map(const std::string& yaml, const std::string& source) {
  const YamlNode root = YamlNode::load_string(yaml, source);
  if (!root.is_map()) root.fail("expected a map with name, mm_per_unit and joints");
  root.expect_keys({"name", "description", "mm_per_unit", "joints", "dropped"});
  SkeletonMap map;
  map.source = source;
  map.face_forward = true;
  map.name = root.get<std::string>("name");
  map.description = root.get_or<std::string>("description", "");
  const YamlNode units = root["mm_per_unit"];
  map.mm_per_unit = units.as<double>();
  // Up to a kilometre per unit: more is a mistake (a human would not fit in a double's frame).
  if (!(map.mm_per_unit > 0) || map.mm_per_unit > 1e6)
    units.fail("must be a number of millimetres per unit in (0, 1e6]");
  const YamlNode joints = root["joints"];
  if (!joints.is_map()) joints.fail("expected a map of KIT joint to BVH joint name(s)");
  for (const std::string& key : joints.keys()) {
    const YamlNode value = joints[key];
    const int j = kit::joint_index(key, value.where());
    std::vector<std::string> names;
    if (value.is_sequence()) {
      for (const YamlNode& name : value.elements()) names.push_back(name.as<std::string>());
    } else {
      names.push_back(value.as<std::string>());
    }
    if (names.empty() ||
        std::any_of(names.begin(), names.end(), [](const std::string& n) { return n.empty(); })) {
      value.fail("expected a BVH joint name or a list of them");
    }
    map.joints[static_cast<std::size_t>(j)] = std::move(names);
  }
  for (int j = 0; j < kit::kJointCount; ++j) {
    if (map.joints[static_cast<std::size_t>(j)].empty()) {
      joints.fail("KIT joint '" + std::string(kit::kJointNames[static_cast<std::size_t>(j)]) +
                  "' is missing");
    }
  }
  if (const auto dropped = root.find("dropped")) {
    for (const YamlNode& name : dropped->elements()) map.dropped.push_back(name.as<std::string>());
  }
  return map;
}

SkeletonMap load_skeleton_map(const std::filesystem::path& path) {
  return parse_skeleton_map(read_file(path), path.string());
}

std::vector<SkeletonMap> load_skeleton_maps(const std::filesystem::path& folder) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) return {};
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<SkeletonMap> maps;
  for (const auto& file : files) maps.push_back(load_skeleton_map(file));
  return maps;
}

std::string_view without_namespace(std::string_view joint_name) {
  const std::size_t colon = joint_name.rfind(':');
  return colon == std::string_view::npos ? joint_name : joint_name.substr(colon + 1);
}

}  // namespace jl2p
