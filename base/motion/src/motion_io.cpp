#include "jl2p/motion/motion_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "jl2p/motion/bvh.hpp"
#include "jl2p/motion/joint_array.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/json.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p {
namespace {

constexpr std::array<char, 3> kAxisNames = {'x', 'y', 'z'};
constexpr const char* kJsonFormatName = "jl2p-motion";
constexpr int kJsonVersion = 1;
constexpr const char* kFpsKey = "fps:";
// Relative tolerance when a frame rate is derived from the time_s column.
constexpr double kTimeTolerance = 1e-6;

std::string lower_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// "fps: 12.5" anywhere in one of the comment lines, or nothing.
std::optional<double> fps_from_comments(const NumericTable& table) {
  for (const auto& comment : table.comments) {
    const auto at = comment.find(kFpsKey);
    if (at == std::string::npos) continue;
    std::string_view rest(comment);
    rest.remove_prefix(at + std::string_view(kFpsKey).size());
    while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
    double fps = 0;
    const auto result = std::from_chars(rest.data(), rest.data() + rest.size(), fps);
    if (result.ec != std::errc() || !std::isfinite(fps) || fps <= 0) {
      throw InputError(table.source, "comment '" + comment + "': fps is not a positive number");
    }
    return fps;
  }
  return std::nullopt;
}

// The frame rate a motion CSV states, or the one its time_s column implies.
double csv_fps(const NumericTable& table) {
  if (const auto fps = fps_from_comments(table)) return *fps;
  if (!table.has_column("time_s")) {
    throw InputError(table.source, "no 'fps: F' comment and no time_s column: frame rate unknown");
  }
  if (table.rows.size() < 2) {
    throw InputError(table.source,
                     "no 'fps: F' comment and fewer than 2 frames: frame rate unknown");
  }
  const std::size_t time = table.column_index("time_s");
  const double step = table.rows[1][time] - table.rows[0][time];
  if (step <= 0) throw InputError(table.source, "column 'time_s' does not increase");
  return 1.0 / step;
}

}  // namespace

std::string motion_csv_column(int joint, int axis) {
  return std::string(kit::kJointNames[static_cast<std::size_t>(joint)]) + "_" +
         kAxisNames[static_cast<std::size_t>(axis)];
}

MotionFileFormat motion_file_format(const std::filesystem::path& path) {
  const std::string extension = lower_extension(path);
  if (extension == ".csv") return MotionFileFormat::kCsv;
  if (extension == ".json") return MotionFileFormat::kJson;
  if (extension == ".bvh") return MotionFileFormat::kBvh;
  if (extension == ".xml") return MotionFileFormat::kMmmXml;
  if (extension == ".npy") return MotionFileFormat::kNpy;
  throw InputError(path.string(), "unknown motion file extension '" + path.extension().string() +
                                      "' (expected .csv, .json, .bvh, .xml (KIT-ML MMM) or .npy "
                                      "(HumanML3D joints))");
}

// ---- CSV ----

void write_motion_csv(std::ostream& out, const Motion& motion) {
  std::vector<std::string> columns = {"frame", "time_s"};
  for (int j = 0; j < kit::kJointCount; ++j) {
    for (int a = 0; a < 3; ++a) columns.push_back(motion_csv_column(j, a));
  }
  CsvWriter writer(out, std::move(columns),
                   {"jl2p motion; units: mm, seconds; y up, floor at y = 0; " +
                    std::string(kFpsKey) + " " + format_number(motion.fps())});
  std::array<double, 2 + 3 * kit::kJointCount> row{};
  for (int f = 0; f < motion.frame_count(); ++f) {
    row[0] = f;
    row[1] = motion.time_s(f);
    for (int c = 0; c < 3 * kit::kJointCount; ++c)
      row[static_cast<std::size_t>(2 + c)] = motion.positions()(f, c);
    writer.row(row);
  }
}

namespace {

// A "units: ..." part of a comment names millimetres and seconds, the units the columns are in:
// a file in other units (cm, m, furlongs) is refused, not read as millimetres.
void check_csv_units(const NumericTable& table) {
  for (const std::string& comment : table.comments) {
    const auto at = comment.find("units:");
    if (at == std::string::npos) continue;
    const std::string units = comment.substr(at + 6, comment.find(';', at) - (at + 6));
    for (const std::string& word : letter_words(units)) {
      if (word != "mm" && word != "seconds" && word != "s") {
        throw InputError(table.source, "unit '" + word + "' in '# " + comment +
                                           "': a motion CSV is in mm and seconds");
      }
    }
  }
}

}  // namespace

Motion parse_motion_csv(std::string_view text, const std::string& source) {
  const NumericTable table = parse_numeric_csv(text, source);
  check_csv_units(table);
  std::array<std::size_t, 3 * kit::kJointCount> columns{};
  for (int j = 0; j < kit::kJointCount; ++j) {
    for (int a = 0; a < 3; ++a)
      columns[static_cast<std::size_t>(3 * j + a)] = table.column_index(motion_csv_column(j, a));
  }
  const double fps = csv_fps(table);
  Motion motion(static_cast<int>(table.rows.size()), fps);
  if (table.has_column("time_s")) {
    // A time column that disagrees with the frame rate means the rows are not evenly spaced.
    const std::size_t time = table.column_index("time_s");
    const double t0 = table.rows.empty() ? 0.0 : table.rows[0][time];
    for (std::size_t f = 0; f < table.rows.size(); ++f) {
      const double expected = t0 + static_cast<double>(f) / fps;
      if (std::abs(table.rows[f][time] - expected) > kTimeTolerance * std::max(1.0, expected)) {
        throw InputError(source, "row " + std::to_string(f + 1) + ": time_s " +
                                     format_number(table.rows[f][time]) + " is not frame / fps = " +
                                     format_number(expected) + " (frames must be evenly spaced)");
      }
    }
  }
  for (std::size_t f = 0; f < table.rows.size(); ++f) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      motion.positions()(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(c)) =
          table.rows[f][columns[c]];
    }
  }
  motion.validate(source);
  return motion;
}

// ---- JSON ----

void write_motion_json(std::ostream& out, const Motion& motion) {
  nlohmann::json doc;
  doc["format"] = kJsonFormatName;
  doc["version"] = kJsonVersion;
  doc["units"] = "mm";
  doc["up_axis"] = "y";
  doc["fps"] = motion.fps();
  doc["joints"] = nlohmann::json::array();
  for (const auto name : kit::kJointNames) doc["joints"].push_back(std::string(name));
  nlohmann::json frames = nlohmann::json::array();
  for (int f = 0; f < motion.frame_count(); ++f) {
    nlohmann::json frame = nlohmann::json::array();
    for (int c = 0; c < 3 * kit::kJointCount; ++c) frame.push_back(motion.positions()(f, c));
    frames.push_back(std::move(frame));
  }
  doc["frames"] = std::move(frames);
  if (!motion.labels().empty()) doc["labels"] = motion.labels();
  out << doc.dump() << "\n";
}

namespace {

const nlohmann::json& json_member(const nlohmann::json& object, const char* key,
                                  const std::string& source) {
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(source, "missing key '" + std::string(key) + "'");
  return *it;
}

double json_number(const nlohmann::json& value, const std::string& where) {
  if (!value.is_number())
    throw InputError(where, "expected a number, got " + std::string(value.type_name()));
  const double number = value.get<double>();
  if (!std::isfinite(number)) throw InputError(where, "not a finite number");
  return number;
}

// The fixed header keys: format, version, units and up_axis.
void check_json_header(const nlohmann::json& doc, const std::string& source) {
  const auto& format = json_member(doc, "format", source);
  if (!format.is_string() || format.get<std::string>() != kJsonFormatName) {
    throw InputError(source + ": format", "expected \"" + std::string(kJsonFormatName) + "\"");
  }
  const auto& version = json_member(doc, "version", source);
  if (!version.is_number_integer() || version.get<int>() < 1 || version.get<int>() > kJsonVersion) {
    throw InputError(source + ": version", "unsupported version " + version.dump() +
                                               " (this build reads 1.." +
                                               std::to_string(kJsonVersion) + ")");
  }
  const auto& units = json_member(doc, "units", source);
  if (!units.is_string() || units.get<std::string>() != "mm") {
    throw InputError(source + ": units", "expected \"mm\", got " + units.dump());
  }
  const auto& up = json_member(doc, "up_axis", source);
  if (!up.is_string() || up.get<std::string>() != "y") {
    throw InputError(source + ": up_axis", "expected \"y\", got " + up.dump());
  }
}

// The KIT joint of each slot of "joints": every KIT joint once, in any order.
std::array<int, kit::kJointCount> json_joint_of_slot(const nlohmann::json& doc,
                                                     const std::string& source) {
  const auto& joints = json_member(doc, "joints", source);
  if (!joints.is_array() || joints.size() != kit::kJointCount) {
    throw InputError(
        source + ": joints",
        "expected an array of the " + std::to_string(kit::kJointCount) + " KIT joint names");
  }
  std::array<int, kit::kJointCount> joint_of_slot{};
  std::array<bool, kit::kJointCount> seen{};
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string where = source + ": joints[" + std::to_string(i) + "]";
    if (!joints[i].is_string()) throw InputError(where, "expected a joint name");
    const int joint = kit::joint_index(joints[i].get<std::string>(), where);
    if (seen[static_cast<std::size_t>(joint)])
      throw InputError(where, "joint '" + joints[i].get<std::string>() + "' listed twice");
    seen[static_cast<std::size_t>(joint)] = true;
    joint_of_slot[i] = joint;
  }
  return joint_of_slot;
}

// Copies "frames" (per frame 3 numbers per slot, mm) into the motion's positions.
void read_json_frames(const nlohmann::json& frames,
                      const std::array<int, kit::kJointCount>& joint_of_slot,
                      const std::string& source, Motion& motion) {
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::string where = source + ": frames[" + std::to_string(f) + "]";
    if (!frames[f].is_array() || frames[f].size() != 3 * kit::kJointCount) {
      throw InputError(where,
                       "expected an array of " + std::to_string(3 * kit::kJointCount) + " numbers");
    }
    for (std::size_t slot = 0; slot < kit::kJointCount; ++slot) {
      for (std::size_t a = 0; a < 3; ++a) {
        const std::size_t i = 3 * slot + a;
        motion.positions()(static_cast<Eigen::Index>(f),
                           3 * joint_of_slot[slot] + static_cast<Eigen::Index>(a)) =
            json_number(frames[f][i], where + "[" + std::to_string(i) + "]");
      }
    }
  }
}

// The optional "labels": one string per frame, appended to the motion's labels.
void read_json_labels(const nlohmann::json& doc, const std::string& source, Motion& motion) {
  if (const auto labels = doc.find("labels"); labels != doc.end()) {
    if (!labels->is_array()) throw InputError(source + ": labels", "expected an array of strings");
    for (std::size_t f = 0; f < labels->size(); ++f) {
      if (!(*labels)[f].is_string()) {
        throw InputError(source + ": labels[" + std::to_string(f) + "]", "expected a string");
      }
      motion.labels().push_back((*labels)[f].get<std::string>());
    }
  }
}

}  // namespace

Motion parse_motion_json(std::string_view text, const std::string& source) {
  const nlohmann::json doc = parse_json(text, source);
  if (!doc.is_object()) throw InputError(source, "expected a JSON object");
  check_json_header(doc, source);
  const double fps = json_number(json_member(doc, "fps", source), source + ": fps");
  const std::array<int, kit::kJointCount> joint_of_slot = json_joint_of_slot(doc, source);
  const auto& frames = json_member(doc, "frames", source);
  if (!frames.is_array()) throw InputError(source + ": frames", "expected an array of frames");
  Motion motion(static_cast<int>(frames.size()), fps);
  read_json_frames(frames, joint_of_slot, source, motion);
  read_json_labels(doc, source, motion);
  motion.validate(source);
  return motion;
}

// ---- dispatch ----

void check_writable_motion_file(const std::filesystem::path& path) {
  const MotionFileFormat format = motion_file_format(path);
  if (format == MotionFileFormat::kMmmXml || format == MotionFileFormat::kNpy) {
    throw InputError(path.string(), "jl2p reads " + lower_extension(path) +
                                        " motions but does not write them (write .csv, .json "
                                        "or .bvh)");
  }
}

Motion read_motion_file(const std::filesystem::path& path, const MotionReadOptions& options) {
  const MotionFileFormat format = motion_file_format(path);
  if (format == MotionFileFormat::kMmmXml) {
    if (options.mmm_model.empty()) {
      throw InputError(path.string(), "an MMM motion needs the MMM reference model");
    }
    const MmmModel model = load_mmm_model(options.mmm_model);
    return kit_motion_from_mmm(model, load_mmm_motion(path), KitScale::kSubjectHeight,
                               path.string());
  }
  const std::string text = read_file(path);
  switch (format) {
    case MotionFileFormat::kCsv: return parse_motion_csv(text, path.string());
    case MotionFileFormat::kJson: return parse_motion_json(text, path.string());
    case MotionFileFormat::kBvh:
      return parse_motion_bvh(text, path.string(), options.bvh_skeletons);
    case MotionFileFormat::kNpy:
      return motion_from_joint_array(parse_npy(text, path.string()), path.string(),
                                     {.fps = options.npy_fps});
    case MotionFileFormat::kMmmXml: break;
  }
  throw InputError(path.string(), "unknown motion file format");
}

void write_motion_file(const std::filesystem::path& path, const Motion& motion,
                       Overwrite overwrite) {
  check_writable_motion_file(path);
  const MotionFileFormat format = motion_file_format(path);
  motion.validate("motion for " + path.string());
  write_file_atomically(path, overwrite, [&](std::ostream& out) {
    switch (format) {
      case MotionFileFormat::kCsv: write_motion_csv(out, motion); break;
      case MotionFileFormat::kJson: write_motion_json(out, motion); break;
      case MotionFileFormat::kBvh: {
        const BvhExportStats stats = write_motion_bvh(out, motion);
        if (stats.max_error_mm > 1.0) {
          log_warn(path.string(), ": the BVH reproduces the motion only within ",
                   stats.max_error_mm, " mm (its bone lengths vary over time)");
        }
        break;
      }
      case MotionFileFormat::kMmmXml:
      case MotionFileFormat::kNpy: break;  // refused above
    }
  });
}

}  // namespace jl2p
