#include "jl2p/data/corpus_files.hpp"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "jl2p/motion/normaliser.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/json.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {

std::filesystem::path CorpusManifest::split_file(const std::string& split) const {
  const auto it = split_files.find(split);
  if (it == split_files.end()) {
    std::string known;
    for (const auto& [name, file] : split_files) known += (known.empty() ? "" : ", ") + name;
    throw InputError((dir / kCorpusFile).string(),
                     "the corpus has no '" + split + "' split (it has: " + known + ")");
  }
  return it->second;
}

DatasetSplit CorpusManifest::load_split(const std::string& split) const {
  DatasetSplit data = DatasetSplit::load(split_file(split));
  const std::string where = (dir / kCorpusFile).string() + ": splits." + split;
  if (fps && std::abs(*fps - data.fps) > 1e-9 * data.fps) {
    throw InputError((dir / kCorpusFile).string() + ": fps",
                     "says " + format_number(*fps) + " frames per second, but " +
                         split_file(split).filename().string() + " is at " +
                         format_number(data.fps));
  }
  const auto it = split_counts.find(split);
  const Counts said = it == split_counts.end() ? Counts{} : it->second;
  const auto check = [&](const char* what, const std::optional<long long>& expected,
                         std::size_t found) {
    if (expected && *expected != static_cast<long long>(found)) {
      throw InputError(where + "." + what, "says " + std::to_string(*expected) + ", but " +
                                               split_file(split).filename().string() + " holds " +
                                               std::to_string(found));
    }
  };
  check("motions", said.motions, data.motions.size());
  check("sentences", said.sentences, data.sentences.size());
  check("frames", said.frames, static_cast<std::size_t>(data.frame_count()));
  if (vocabulary_size && *vocabulary_size != static_cast<long long>(data.vocabulary.size())) {
    throw InputError((dir / kCorpusFile).string() + ": vocabulary_size",
                     "says " + std::to_string(*vocabulary_size) + ", but " +
                         split_file(split).filename().string() + " has " +
                         std::to_string(data.vocabulary.size()) + " words");
  }
  return data;
}

namespace {

// corpus.json of `dir`, parsed: InputError unless it is a jl2p corpus manifest with splits.
nlohmann::json load_manifest(const std::filesystem::path& dir, const std::string& manifest_path) {
  if (!std::filesystem::exists(dir / kCorpusFile)) {
    throw InputError(
        dir.string(),
        "not a corpus folder (no corpus.json; make one with jl2p data synth or import-kit)");
  }
  nlohmann::json manifest = parse_json(read_file(dir / kCorpusFile), manifest_path);
  if (!manifest.is_object() || !manifest.contains("format") || !manifest["format"].is_string() ||
      manifest["format"].get<std::string>() != kCorpusFormat) {
    throw InputError(manifest_path, "not a jl2p corpus manifest");
  }
  if (!manifest.contains("splits") || !manifest["splits"].is_object())
    throw InputError(manifest_path, "missing key 'splits'");
  return manifest;
}

// What the manifest says of the corpus as a whole: its frame rate, vocabulary size and source.
void read_manifest_settings(const nlohmann::json& manifest, const std::string& manifest_path,
                            CorpusManifest& out) {
  if (manifest.contains("fps") && manifest["fps"].is_number())
    out.fps = manifest["fps"].get<double>();
  if (manifest.contains("vocabulary_size")) {
    const nlohmann::json& size = manifest["vocabulary_size"];
    if (!size.is_number_integer() || size.get<long long>() < 1) {
      throw InputError(manifest_path + ": vocabulary_size",
                       "expected a whole number of words, got " + size.dump());
    }
    out.vocabulary_size = size.get<long long>();
  }
  if (manifest.contains("source") && manifest["source"].is_string())
    out.source = manifest["source"].get<std::string>();
}

// The manifest's version and what its files hold (features, units, axis, the normaliser, the
// frame rate): InputError where it is another kind of corpus or names what is not there.
void check_manifest_contents(const nlohmann::json& manifest, const std::string& manifest_path,
                             const std::filesystem::path& dir) {
  if (!manifest.contains("version") || !manifest["version"].is_number_integer() ||
      manifest["version"].get<long long>() != kCorpusVersion) {
    throw InputError(
        manifest_path + ": version",
        "expected " + std::to_string(kCorpusVersion) +
            " (the corpus version this jl2p "
            "reads), got " +
            (manifest.contains("version") ? manifest["version"].dump() : std::string("nothing")));
  }
  // What the files hold, where the manifest says it: anything else is another kind of corpus.
  for (const auto& [key, expected] : {std::pair<const char*, const char*>{"features", "jl2p-68"},
                                      {"units", "mm"},
                                      {"up_axis", "y"}}) {
    if (manifest.contains(key) &&
        (!manifest[key].is_string() || manifest[key].get<std::string>() != expected)) {
      throw InputError(manifest_path + ": " + key,
                       std::string("expected \"") + expected + "\", got " + manifest[key].dump());
    }
  }
  if (manifest.contains("normaliser")) {
    const nlohmann::json& name = manifest["normaliser"];
    if (!name.is_string() || name.get<std::string>().empty() ||
        std::filesystem::path(name.get<std::string>()).has_parent_path() ||
        !std::filesystem::is_regular_file(dir / name.get<std::string>())) {
      throw InputError(manifest_path + ": normaliser",
                       "must name a file in the corpus folder, got " + name.dump());
    }
  }
  if (manifest.contains("fps")) {  // the splits carry their own; a manifest that disagrees lies
    const nlohmann::json& fps = manifest["fps"];
    if (!fps.is_number() || !(fps.get<double>() >= 1.0 && fps.get<double>() <= 1000.0))
      throw InputError(manifest_path + ": fps",
                       "must be 1 to 1000 frames per second, got " + fps.dump());
  }
}

// One entry of `splits`: its file (a name in the folder, no other split's) and its counts.
void read_split(const std::string& name, const nlohmann::json& entry,
                const std::string& manifest_path,
                std::map<std::filesystem::path, std::string>& split_of_file, CorpusManifest& out) {
  const std::filesystem::path& dir = out.dir;
  if (!entry.is_object() || !entry.contains("file") || !entry["file"].is_string()) {
    throw InputError(manifest_path + ": splits." + name, "missing key 'file'");
  }
  const std::filesystem::path file = entry["file"].get<std::string>();
  if (file.empty() || file.has_parent_path() || file.is_absolute()) {
    throw InputError(manifest_path + ": splits." + name + ".file",
                     "must be a file name in the corpus folder");
  }
  for (const char* count : {"motions", "sentences", "frames"}) {
    if (entry.contains(count) &&
        (!entry[count].is_number_integer() || entry[count].get<long long>() < 0 ||
         (std::string_view(count) == "motions" && entry[count].get<long long>() == 0))) {
      throw InputError(manifest_path + ": splits." + name + "." + count,
                       "expected a whole number of them, got " + entry[count].dump());
    }
  }
  CorpusManifest::Counts& counts = out.split_counts[name];
  if (entry.contains("motions")) counts.motions = entry["motions"].get<long long>();
  if (entry.contains("sentences")) counts.sentences = entry["sentences"].get<long long>();
  if (entry.contains("frames")) counts.frames = entry["frames"].get<long long>();
  // One file read as two splits (train as val) would validate a model on what it trained on.
  if (const auto [other, fresh] = split_of_file.emplace(file, name); !fresh) {
    throw InputError(manifest_path + ": splits." + name + ".file",
                     "is the file of split '" + other->second + "' too (" + file.string() +
                         "): every split needs its own");
  }
  // The same file under another name (a symlink, a hard link) is the same split too.
  for (const auto& [other, other_file] : out.split_files) {
    std::error_code ignored;
    if (std::filesystem::equivalent(dir / file, other_file, ignored)) {
      throw InputError(manifest_path + ": splits." + name + ".file",
                       "is the file of split '" + other + "' too (" + file.string() + " is " +
                           other_file.filename().string() + "): every split needs its own");
    }
  }
  out.split_files[name] = dir / file;
}

}  // namespace

CorpusManifest read_corpus_manifest(const std::filesystem::path& dir) {
  const std::string manifest_path = (dir / kCorpusFile).string();
  const nlohmann::json manifest = load_manifest(dir, manifest_path);
  CorpusManifest out;
  out.dir = dir;
  read_manifest_settings(manifest, manifest_path, out);
  check_manifest_contents(manifest, manifest_path, dir);
  std::map<std::filesystem::path, std::string> split_of_file;
  for (const auto& [name, entry] : manifest["splits"].items())
    read_split(name, entry, manifest_path, split_of_file, out);
  return out;
}

std::string corpus_stats(const std::filesystem::path& dir) {
  const CorpusManifest manifest = read_corpus_manifest(dir);
  std::ostringstream out;
  out << "corpus " << dir.string() << ": " << (manifest.source.empty() ? "?" : manifest.source)
      << "\n";
  std::optional<DatasetSplit> train;
  std::size_t vocabulary = 0;
  out << std::left << std::setw(20) << "split" << std::right << std::setw(9) << "motions"
      << std::setw(11) << "sentences" << std::setw(10) << "frames" << std::setw(12) << "hours"
      << std::setw(10) << "mean s"
      << "\n";
  for (const auto& [name, file] : manifest.split_files) {
    DatasetSplit split = manifest.load_split(name);
    vocabulary = split.vocabulary.size();
    const double seconds = static_cast<double>(split.frame_count()) / split.fps;
    out << std::left << std::setw(20) << name << std::right << std::setw(9) << split.motions.size()
        << std::setw(11) << split.sentences.size() << std::setw(10) << split.frame_count()
        << std::setw(12) << std::fixed << std::setprecision(3) << seconds / 3600 << std::setw(10)
        << std::setprecision(2)
        << (split.motions.empty() ? 0.0 : seconds / static_cast<double>(split.motions.size()))
        << "\n";
    out.unsetf(std::ios::fixed);
    if (name == "train") train = std::move(split);
  }
  out << "vocabulary: " << vocabulary << " tokens (built on train)\n";
  if (train && train->frame_count() > 0) {
    std::vector<FeatureMatrix> frames;
    for (std::size_t m = 0; m < train->motions.size(); ++m)
      frames.push_back(train->motion_features(m).cast<double>());
    const FeatureNormaliser stats = FeatureNormaliser::fit(frames);
    out << "train feature mean / std (" << format_number(train->fps)
        << " Hz; mm, mm per frame, rad per frame):\n";
    for (int d = 0; d < kFeatureDim; ++d) {
      out << "  " << std::left << std::setw(10) << feature_names()[static_cast<std::size_t>(d)]
          << std::right << std::setw(12)
          << format_number(std::round(stats.mean()(d) * 1000) / 1000 + 0.0) << std::setw(12)
          << format_number(std::round(std::sqrt(stats.variance()(d)) * 1000) / 1000 + 0.0)
          << (d % 2 == 1 ? "\n" : "");
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace jl2p
