#include "jl2p/retarget/start_pose.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p {
namespace {

// The joints a start pose names, checked one by one, then completed from the rest pose.
class StartPoseBuilder {
 public:
  explicit StartPoseBuilder(const Mapping& mapping)
      : model_(*mapping.ik_model),
        robot_(*mapping.robot),
        limits_(model_.dof_limits()),
        pose_(model_.rest_pose()),
        given_(static_cast<std::size_t>(model_.dof_count()), false) {}

  // `where` names the value in messages ("pose.yaml:3:1: r_elbow", "pose.csv: column 'x'").
  void set(const std::string& joint, double value, const std::string& where) {
    const std::optional<int> dof = model_.find_dof(joint);
    if (!dof) {
      throw InputError(where, "robot '" + robot_.name() + "' has no movable joint '" + joint +
                                  "' (joints: " + join(model_.dof_names()) + ")");
    }
    const auto index = static_cast<std::size_t>(*dof);
    if (given_[index]) throw InputError(where, "joint '" + joint + "' is given twice");
    const JointLimits& l = limits_[index];
    if (!l.contains(value)) {
      throw InputError(where, "joint '" + joint + "' = " + format_number(value) +
                                  " is outside its position limits [" + format_number(l.lower) +
                                  ", " + format_number(l.upper) + "]");
    }
    pose_[*dof] = value;
    given_[index] = true;
  }

  // Every joint of the robot itself must have been given (a moving base may stay at rest).
  Eigen::VectorXd finish(const std::string& where) const {
    std::vector<std::string> missing;
    const std::vector<std::string> names = model_.dof_names();
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (!given_[j] && robot_.find_dof(names[j])) missing.push_back(names[j]);
    }
    if (!missing.empty()) {
      throw InputError(where, "missing joint" + std::string(missing.size() > 1 ? "s " : " ") +
                                  join(missing) + " of robot '" + robot_.name() +
                                  "' (every joint needs a value: radians or metres)");
    }
    return pose_;
  }

 private:
  const RobotModel& model_;
  const RobotModel& robot_;
  std::vector<JointLimits> limits_;
  Eigen::VectorXd pose_;
  std::vector<bool> given_;
};

Eigen::VectorXd load_csv_pose(const std::filesystem::path& path, const Mapping& mapping) {
  const NumericTable table = read_numeric_csv(path);
  const std::string source = path.string();
  if (table.rows.size() != 1) {
    throw InputError(source, "a start pose has exactly one row of joint values, this file has " +
                                 std::to_string(table.rows.size()));
  }
  StartPoseBuilder pose(mapping);
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const std::string& name = table.columns[c];
    if (name == "time_s") continue;
    pose.set(name, table.rows[0][c], source + ": column '" + name + "'");
  }
  return pose.finish(source);
}

Eigen::VectorXd load_yaml_pose(const std::filesystem::path& path, const Mapping& mapping) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map()) root.fail("expected a map of joint name: value (radians or metres)");
  StartPoseBuilder pose(mapping);
  for (const std::string& name : root.keys()) {
    const YamlNode value = root[name];
    pose.set(name, value.as<double>(), value.where());
  }
  return pose.finish(root.location());
}

}  // namespace

Eigen::VectorXd load_start_pose(const std::filesystem::path& path, const Mapping& mapping) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".csv") return load_csv_pose(path, mapping);
  if (extension == ".yaml" || extension == ".yml") return load_yaml_pose(path, mapping);
  throw InputError(path.string(), "unknown start pose file type '" + extension +
                                      "' (expected .csv or .yaml, or 'rest')");
}

}  // namespace jl2p
