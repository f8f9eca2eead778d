#include "jl2p/data/humanml3d.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "jl2p/motion/joint_array.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/npy.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
  }
  return lines;
}

double parse_seconds(std::string_view text, const std::string& where) {
  double value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
      !std::isfinite(value) || value < 0) {
    throw InputError(where, "'" + std::string(text) + "' is not a time in seconds >= 0");
  }
  return value;
}

}  // namespace

std::vector<TextAnnotation> parse_humanml3d_texts(std::string_view text, const std::string& id,
                                                  double duration_s, const std::string& source) {
  std::vector<TextAnnotation> annotations;
  const auto lines = split_lines(text);
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string_view line = lines[n];
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    const std::string where = source + ":" + std::to_string(n + 1);
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
      const auto hash = line.find('#', start);
      fields.push_back(line.substr(start, hash - start));
      if (hash == std::string_view::npos) break;
      start = hash + 1;
    }
    if (fields.size() != 4) {
      throw InputError(where, "expected 'caption#tokens#start#end', got " +
                                  std::to_string(fields.size()) + " '#'-separated fields");
    }
    if (fields[0].find_first_not_of(" \t") == std::string_view::npos)
      throw InputError(where, "empty caption");
    TextAnnotation annotation;
    annotation.seg_id = id + "_" + std::to_string(annotations.size());
    annotation.text = std::string(fields[0]);
    annotation.start_s = parse_seconds(fields[2], where + ": start");
    annotation.end_s = parse_seconds(fields[3], where + ": end");
    if (annotation.start_s == 0 && annotation.end_s == 0) annotation.end_s = duration_s;
    if (annotation.end_s < annotation.start_s) throw InputError(where, "end is before start");
    annotations.push_back(std::move(annotation));
  }
  return annotations;
}

std::vector<std::string> humanml3d_ids(const std::filesystem::path& dir) {
  const auto joints = dir / "new_joints";
  std::error_code error;
  if (!std::filesystem::is_directory(joints, error))
    throw InputError(joints.string(), "no such folder (expected new_joints/*.npy)");
  std::vector<std::string> ids;
  for (const auto& entry : std::filesystem::directory_iterator(joints)) {
    if (entry.is_regular_file() && entry.path().extension() == ".npy")
      ids.push_back(entry.path().stem().string());
  }
  std::sort(ids.begin(), ids.end());
  if (ids.empty()) throw InputError(joints.string(), "no .npy files");
  return ids;
}

Humanml3dSample load_humanml3d_sample(const std::filesystem::path& dir, const std::string& id,
                                      const Humanml3dOptions& options) {
  const auto npy_path = dir / "new_joints" / (id + ".npy");
  const NpyArray array = load_npy(npy_path);
  if (array.shape.size() != 3 || array.shape[0] < 1 || array.shape[1] != kit::kJointCount ||
      array.shape[2] != 3) {
    std::string shape;
    for (const auto d : array.shape) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    throw InputError(npy_path.string(), "shape (" + shape + ") is not (frames >= 1, 21, 3)");
  }
  Humanml3dSample sample;
  sample.id = id;
  sample.motion = motion_from_joint_array(array, npy_path.string(),
                                          {.fps = options.fps, .mm_per_unit = options.mm_per_unit});
  const auto text_path = dir / "texts" / (id + ".txt");
  sample.annotations = parse_humanml3d_texts(read_file(text_path), id, sample.motion.duration_s(),
                                             text_path.string());
  return sample;
}

std::map<std::string, std::vector<std::string>> read_split_files(
    const std::filesystem::path& dir, const std::vector<std::string>& names) {
  std::map<std::string, std::vector<std::string>> splits;
  std::set<std::string> seen;
  for (const std::string& name : names) {
    const auto path = dir / (name + ".txt");
    std::error_code error;
    if (!std::filesystem::exists(path, error)) continue;
    const std::string text = read_file(path);
    auto& ids = splits[name];
    const auto lines = split_lines(text);
    for (std::size_t n = 0; n < lines.size(); ++n) {
      std::string_view id = lines[n];
      while (!id.empty() && (id.back() == ' ' || id.back() == '\t')) id.remove_suffix(1);
      while (!id.empty() && (id.front() == ' ' || id.front() == '\t')) id.remove_prefix(1);
      if (id.empty()) continue;
      if (!seen.emplace(id).second) {
        throw InputError(path.string() + ":" + std::to_string(n + 1),
                         "id '" + std::string(id) + "' is in more than one split (or twice)");
      }
      ids.emplace_back(id);
    }
  }
  return splits;
}

}  // namespace jl2p
