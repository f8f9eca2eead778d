#include "jl2p/trajectory/trajectory_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/json.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/stop_signal.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p {
namespace {

constexpr int kFormatVersion = 1;
constexpr std::string_view kCsvTitle = "jl2p joint trajectory, format ";
constexpr std::string_view kJsonFormat = "jl2p joint trajectory";
constexpr std::string_view kVelocitySuffix = "_velocity";
constexpr std::string_view kAccelerationSuffix = "_acceleration";
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// File value = in-memory value (radians, metres) * scale of the joint's column.
std::vector<double> file_scales(const JointTrajectory& t, AngleUnit unit) {
  std::vector<double> scales(static_cast<std::size_t>(t.joint_count()), 1.0);
  if (unit == AngleUnit::kDegrees) {
    for (int j = 0; j < t.joint_count(); ++j) {
      if (t.joint_kind(j) == JointKind::kRevolute)
        scales[static_cast<std::size_t>(j)] = kDegreesPerRadian;
    }
  }
  return scales;
}

void check_writable(const JointTrajectory& t, const TrajectoryFileOptions& options) {
  t.validate("trajectory");
  if (options.include_velocities && t.velocities.size() == 0) {
    throw InputError("trajectory", "has no velocities to write");
  }
  if (options.include_accelerations && t.accelerations.size() == 0) {
    throw InputError("trajectory", "has no accelerations to write");
  }
}

std::vector<std::string> prismatic_names(const JointTrajectory& t) {
  std::vector<std::string> names;
  for (int j = 0; j < t.joint_count(); ++j) {
    if (t.joint_kind(j) == JointKind::kPrismatic)
      names.push_back(t.joint_names[static_cast<std::size_t>(j)]);
  }
  return names;
}

// The units of the columns the file has ("rad, rad/s, rad/s^2" with both derivatives).
std::string units_comment(const TrajectoryFileOptions& options) {
  const std::string angle = options.angle_unit == AngleUnit::kDegrees ? "deg" : "rad";
  const auto units = [&](const std::string& base) {
    return base + (options.include_velocities ? ", " + base + "/s" : "") +
           (options.include_accelerations ? ", " + base + "/s^2" : "");
  };
  return "units: time s; revolute joints " + units(angle) + "; prismatic joints " + units("m");
}

std::string extension_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void unknown_extension(const std::filesystem::path& path) {
  throw InputError(path.string(), "unknown trajectory file type '" + path.extension().string() +
                                      "' (expected .csv or .json)");
}

// ---- CSV reading ----

struct CsvLayout {
  std::size_t joints = 0;
  bool velocities = false;
  bool accelerations = false;
};

// True when columns[first + j] == columns[1 + j] + suffix for every joint j.
bool block_matches(const std::vector<std::string>& columns, std::size_t joints, std::size_t first,
                   std::string_view suffix) {
  for (std::size_t j = 0; j < joints; ++j) {
    if (columns[first + j] != columns[1 + j] + std::string(suffix)) return false;
  }
  return true;
}

// Splits the columns after time_s into positions [, velocities] [, accelerations] by their
// names: the derivative blocks repeat the position names with a suffix, in the same order.
CsvLayout csv_layout(const std::vector<std::string>& columns) {
  const std::size_t n = columns.size() - 1;
  if (n % 3 == 0 && n > 0) {
    const std::size_t k = n / 3;
    if (block_matches(columns, k, 1 + k, kVelocitySuffix) &&
        block_matches(columns, k, 1 + 2 * k, kAccelerationSuffix)) {
      return {k, true, true};
    }
  }
  if (n % 2 == 0 && n > 0) {
    const std::size_t k = n / 2;
    if (block_matches(columns, k, 1 + k, kVelocitySuffix)) return {k, true, false};
    if (block_matches(columns, k, 1 + k, kAccelerationSuffix)) return {k, false, true};
  }
  return {n, false, false};
}

AngleUnit csv_angle_unit(const NumericTable& table) {
  for (const auto& comment : table.comments) {
    if (comment.rfind("units:", 0) != 0) continue;
    // Every word must be a unit jl2p knows, or a word of its own units line: a file in
    // gradians or turns is refused, not read as radians.
    static const std::set<std::string, std::less<>> kWords = {
        "units",  "time", "s",   "revolute", "prismatic", "joint",
        "joints", "rad",  "deg", "m",        "radians",   "degrees"};
    bool deg = false, rad = false;
    for (const std::string& word : letter_words(comment)) {
      if (!kWords.contains(word)) {
        throw InputError(table.source, "unknown unit '" + word + "' in '# " + comment +
                                           "' (revolute joints are in rad or deg, prismatic in "
                                           "m, time in s)");
      }
      deg = deg || word.starts_with("deg");
      rad = rad || word.starts_with("rad");
    }
    if (deg && rad) {
      throw InputError(table.source,
                       "the units comment names both degrees and radians: '# " + comment + "'");
    }
    return deg ? AngleUnit::kDegrees : AngleUnit::kRadians;
  }
  return AngleUnit::kRadians;
}

void check_csv_version(const NumericTable& table) {
  for (const auto& comment : table.comments) {
    if (comment.rfind(kCsvTitle, 0) != 0) continue;
    const std::string version = comment.substr(kCsvTitle.size());
    if (version != std::to_string(kFormatVersion)) {
      throw InputError(table.source, "trajectory format '" + version +
                                         "' is not supported (this jl2p reads format " +
                                         std::to_string(kFormatVersion) + ")");
    }
  }
}

std::vector<JointKind> csv_joint_kinds(const NumericTable& table,
                                       const std::vector<std::string>& names) {
  constexpr std::string_view kPrefix = "prismatic joints:";
  std::vector<JointKind> kinds(names.size(), JointKind::kRevolute);
  bool any = false;
  for (const auto& comment : table.comments) {
    if (comment.rfind(kPrefix, 0) != 0) continue;
    std::istringstream words(comment.substr(kPrefix.size()));
    std::string name;
    while (words >> name) {
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) {
        throw InputError(table.source, "prismatic joint '" + name +
                                           "' named in the comments has no position column");
      }
      kinds[static_cast<std::size_t>(it - names.begin())] = JointKind::kPrismatic;
      any = true;
    }
  }
  return any ? kinds : std::vector<JointKind>{};
}

// ---- JSON helpers ----

using Json = nlohmann::json;

class JsonField {
 public:
  JsonField(const Json& value, std::string source, std::string path)
      : value_(value), source_(std::move(source)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source_ + ": " + (path_.empty() ? "(document)" : path_), message);
  }
  const Json& value() const { return value_; }
  bool has(const char* key) const { return value_.is_object() && value_.contains(key); }
  JsonField operator[](const char* key) const {
    if (!value_.is_object()) fail("expected an object");
    const auto it = value_.find(key);
    if (it == value_.end()) fail(std::string("missing key '") + key + "'");
    return {*it, source_, path_.empty() ? key : path_ + "." + key};
  }
  JsonField at(std::size_t i) const {
    return {value_[i], source_, path_ + "[" + std::to_string(i) + "]"};
  }
  std::size_t array_size() const {
    if (!value_.is_array()) fail("expected an array");
    return value_.size();
  }
  std::string string() const {
    if (!value_.is_string()) fail("expected a string");
    return value_.get<std::string>();
  }
  double number() const {
    if (!value_.is_number()) fail("expected a number");
    const double v = value_.get<double>();
    if (!std::isfinite(v)) fail("expected a finite number");
    return v;
  }
  // A limit: a number, or null for "no limit" (returned as `none`).
  double number_or(double none) const { return value_.is_null() ? none : number(); }

 private:
  const Json& value_;
  std::string source_;
  std::string path_;
};

Json limit_value(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Eigen::MatrixXd json_matrix(const JsonField& field, std::size_t rows, std::size_t cols,
                            const std::vector<double>& scales) {
  if (field.array_size() != rows) {
    field.fail("has " + std::to_string(field.array_size()) + " rows, expected one per time (" +
               std::to_string(rows) + ")");
  }
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (std::size_t k = 0; k < rows; ++k) {
    const JsonField row = field.at(k);
    if (row.array_size() != cols) {
      row.fail("has " + std::to_string(row.array_size()) + " values, expected one per joint (" +
               std::to_string(cols) + ")");
    }
    for (std::size_t j = 0; j < cols; ++j) {
      m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) =
          row.at(j).number() / scales[j];
    }
  }
  return m;
}

Json json_matrix_value(const Eigen::MatrixXd& m, const std::vector<double>& scales) {
  Json rows = Json::array();
  for (Eigen::Index k = 0; k < m.rows(); ++k) {
    if (k % 4096 == 0) stop_point("writing the trajectory");
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      row.push_back(m(k, j) * scales[static_cast<std::size_t>(j)]);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

void write_trajectory_csv(std::ostream& out, const JointTrajectory& trajectory,
                          const TrajectoryFileOptions& options) {
  check_writable(trajectory, options);
  const auto scales = file_scales(trajectory, options.angle_unit);
  std::vector<std::string> columns = {"time_s"};
  for (const auto& name : trajectory.joint_names) columns.push_back(name);
  if (options.include_velocities) {
    for (const auto& name : trajectory.joint_names)
      columns.push_back(name + std::string(kVelocitySuffix));
  }
  if (options.include_accelerations) {
    for (const auto& name : trajectory.joint_names)
      columns.push_back(name + std::string(kAccelerationSuffix));
  }
  std::vector<std::string> comments = {std::string(kCsvTitle) + std::to_string(kFormatVersion),
                                       units_comment(options)};
  const auto prismatic = prismatic_names(trajectory);
  if (!prismatic.empty()) {
    std::string line = "prismatic joints:";
    for (const auto& name : prismatic) line += " " + name;
    comments.push_back(line);
  }
  CsvWriter writer(out, columns, comments);
  std::vector<double> row(columns.size());
  const auto n = static_cast<std::size_t>(trajectory.joint_count());
  for (int k = 0; k < trajectory.step_count(); ++k) {
    if (k % 4096 == 0) stop_point("writing the trajectory");
    row[0] = trajectory.times_s[static_cast<std::size_t>(k)];
    std::size_t c = 1;
    const auto put = [&](const Eigen::MatrixXd& m) {
      for (std::size_t j = 0; j < n; ++j) row[c++] = m(k, static_cast<Eigen::Index>(j)) * scales[j];
    };
    put(trajectory.positions);
    if (options.include_velocities) put(trajectory.velocities);
    if (options.include_accelerations) put(trajectory.accelerations);
    writer.row(row);
  }
}

void write_trajectory_json(std::ostream& out, const JointTrajectory& trajectory,
                           const TrajectoryFileOptions& options) {
  check_writable(trajectory, options);
  const auto scales = file_scales(trajectory, options.angle_unit);
  Json doc;
  doc["format"] = kJsonFormat;
  doc["version"] = kFormatVersion;
  doc["units"] = {{"time", "s"},
                  {"revolute", options.angle_unit == AngleUnit::kDegrees ? "deg" : "rad"},
                  {"prismatic", "m"}};
  Json joints = Json::array();
  for (int j = 0; j < trajectory.joint_count(); ++j) {
    const auto uj = static_cast<std::size_t>(j);
    Json joint = {{"name", trajectory.joint_names[uj]},
                  {"type", std::string(joint_kind_name(trajectory.joint_kind(j)))}};
    if (!trajectory.limits.empty()) {
      const JointLimits& l = trajectory.limits[uj];
      joint["limits"] = {{"lower", limit_value(l.lower * scales[uj])},
                         {"upper", limit_value(l.upper * scales[uj])},
                         {"velocity", limit_value(l.velocity * scales[uj])},
                         {"acceleration", limit_value(l.acceleration * scales[uj])}};
    }
    joints.push_back(std::move(joint));
  }
  doc["joints"] = std::move(joints);
  doc["times_s"] = trajectory.times_s;
  doc["positions"] = json_matrix_value(trajectory.positions, scales);
  if (options.include_velocities)
    doc["velocities"] = json_matrix_value(trajectory.velocities, scales);
  if (options.include_accelerations) {
    doc["accelerations"] = json_matrix_value(trajectory.accelerations, scales);
  }
  out << doc.dump(1) << "\n";
}

void check_trajectory_file_type(const std::filesystem::path& path) {
  const std::string ext = extension_of(path);
  if (ext != ".csv" && ext != ".json") unknown_extension(path);
}

void write_trajectory_file(AtomicFile& file, const JointTrajectory& trajectory,
                           const TrajectoryFileOptions& options) {
  check_trajectory_file_type(file.target());
  if (extension_of(file.target()) == ".csv") {
    write_trajectory_csv(file.stream(), trajectory, options);
  } else {
    write_trajectory_json(file.stream(), trajectory, options);
  }
}

void write_trajectory_file(const std::filesystem::path& path, const JointTrajectory& trajectory,
                           const TrajectoryFileOptions& options, Overwrite overwrite) {
  check_trajectory_file_type(path);
  check_writable(trajectory, options);  // before any file is created
  AtomicFile file(path, overwrite);
  write_trajectory_file(file, trajectory, options);
  file.commit();
}

JointTrajectory parse_trajectory_csv(std::string_view text, const std::string& source_name) {
  const NumericTable table = parse_numeric_csv(text, source_name);
  check_csv_version(table);
  if (table.columns.empty() || table.columns.front() != "time_s") {
    throw InputError(source_name,
                     "the first column must be 'time_s', got '" +
                         (table.columns.empty() ? std::string() : table.columns.front()) + "'");
  }
  if (table.columns.size() < 2) throw InputError(source_name, "no joint columns after 'time_s'");
  const CsvLayout layout = csv_layout(table.columns);
  JointTrajectory t;
  t.joint_names.assign(table.columns.begin() + 1,
                       table.columns.begin() + 1 + static_cast<std::ptrdiff_t>(layout.joints));
  t.joint_kinds = csv_joint_kinds(table, t.joint_names);
  const auto scales = file_scales(t, csv_angle_unit(table));
  const auto steps = static_cast<Eigen::Index>(table.rows.size());
  const auto n = static_cast<Eigen::Index>(layout.joints);
  t.positions.resize(steps, n);
  if (layout.velocities) t.velocities.resize(steps, n);
  if (layout.accelerations) t.accelerations.resize(steps, n);
  for (Eigen::Index k = 0; k < steps; ++k) {
    const auto& row = table.rows[static_cast<std::size_t>(k)];
    t.times_s.push_back(row[0]);
    std::size_t c = 1;
    const auto take = [&](Eigen::MatrixXd& m) {
      for (Eigen::Index j = 0; j < n; ++j) m(k, j) = row[c++] / scales[static_cast<std::size_t>(j)];
    };
    take(t.positions);
    if (layout.velocities) take(t.velocities);
    if (layout.accelerations) take(t.accelerations);
  }
  t.validate(source_name);
  return t;
}

JointTrajectory parse_trajectory_json(std::string_view text, const std::string& source_name) {
  const Json doc = parse_json(text, source_name);
  const JsonField root(doc, source_name, "");
  if (!doc.is_object()) root.fail("expected a JSON object");
  if (root["format"].string() != kJsonFormat) {
    root["format"].fail("expected \"" + std::string(kJsonFormat) + "\"");
  }
  const JsonField version = root["version"];
  if (!version.value().is_number_integer() || version.value().get<long long>() != kFormatVersion) {
    version.fail("version " + version.value().dump() +
                 " is not supported (this jl2p reads version " + std::to_string(kFormatVersion) +
                 ")");
  }
  const JsonField units = root["units"];
  const std::string angle = units["revolute"].string();
  if (angle != "rad" && angle != "deg")
    units["revolute"].fail("expected \"rad\" or \"deg\", got \"" + angle + "\"");
  if (units["time"].string() != "s") units["time"].fail("expected \"s\"");
  if (units["prismatic"].string() != "m") units["prismatic"].fail("expected \"m\"");

  JointTrajectory t;
  const JsonField joints = root["joints"];
  bool any_limits = false;
  for (std::size_t j = 0; j < joints.array_size(); ++j) {
    const JsonField joint = joints.at(j);
    t.joint_names.push_back(joint["name"].string());
    const std::string type = joint["type"].string();
    const auto kind = parse_joint_kind(type);
    if (!kind || *kind == JointKind::kFixed) {
      joint["type"].fail("expected \"revolute\" or \"prismatic\", got \"" + type + "\"");
    }
    t.joint_kinds.push_back(*kind);
    if (joint.has("limits")) any_limits = true;
  }
  const auto scales = file_scales(t, angle == "deg" ? AngleUnit::kDegrees : AngleUnit::kRadians);
  if (any_limits) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < joints.array_size(); ++j) {
      const JsonField limits = joints.at(j)["limits"];  // all joints or none
      t.limits.push_back({limits["lower"].number_or(-kInf) / scales[j],
                          limits["upper"].number_or(kInf) / scales[j],
                          limits["velocity"].number_or(kInf) / scales[j],
                          limits["acceleration"].number_or(kInf) / scales[j]});
    }
  }
  const JsonField times = root["times_s"];
  for (std::size_t k = 0; k < times.array_size(); ++k) t.times_s.push_back(times.at(k).number());
  const std::size_t steps = t.times_s.size();
  const std::size_t n = t.joint_names.size();
  t.positions = json_matrix(root["positions"], steps, n, scales);
  if (root.has("velocities")) t.velocities = json_matrix(root["velocities"], steps, n, scales);
  if (root.has("accelerations"))
    t.accelerations = json_matrix(root["accelerations"], steps, n, scales);
  t.validate(source_name);
  return t;
}

JointTrajectory read_trajectory_file(const std::filesystem::path& path) {
  const std::string ext = extension_of(path);
  if (ext == ".csv") return parse_trajectory_csv(read_file(path), path.string());
  if (ext == ".json") return parse_trajectory_json(read_file(path), path.string());
  unknown_extension(path);
}

}  // namespace jl2p
