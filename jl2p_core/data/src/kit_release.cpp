#include "jl2p/data/kit_release.hpp"

#include <zip.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "jl2p/util/error.hpp"
#include "jl2p/util/json.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

constexpr std::string_view kMotionSuffix = "_mmm.xml";

// "00001" for "00001_mmm.xml" (five or more digits), otherwise empty.
std::string motion_id(const std::string& base_name) {
  if (base_name.size() <= kMotionSuffix.size() || !base_name.ends_with(kMotionSuffix)) return {};
  const std::string id = base_name.substr(0, base_name.size() - kMotionSuffix.size());
  if (id.size() < 5 ||
      !std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return {};
  return id;
}

}  // namespace

struct KitReleaseFiles::Impl {
  std::filesystem::path path;
  zip_t* archive = nullptr;                            // null for a folder
  std::map<std::string, std::filesystem::path> files;  // folder: base name -> path
  std::map<std::string, zip_uint64_t> entries;         // zip: base name -> entry index
  ~Impl() {
    if (archive != nullptr) zip_discard(archive);
  }
};

KitReleaseFiles::KitReleaseFiles(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  std::vector<std::string> names;
  for (const auto& [name, path] : impl_->files) names.push_back(name);
  for (const auto& [name, index] : impl_->entries) names.push_back(name);
  for (const auto& name : names) {
    if (const std::string id = motion_id(name); !id.empty()) ids_.push_back(id);
  }
  std::sort(ids_.begin(), ids_.end());
  if (ids_.empty())
    throw InputError(impl_->path.string(), "no NNNNN_mmm.xml motion files in the KIT-ML release");
}

KitReleaseFiles::~KitReleaseFiles() = default;
KitReleaseFiles::KitReleaseFiles(KitReleaseFiles&&) noexcept = default;
KitReleaseFiles& KitReleaseFiles::operator=(KitReleaseFiles&&) noexcept = default;

KitReleaseFiles KitReleaseFiles::open(const std::filesystem::path& path) {
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(path)) {
      if (!entry.is_regular_file()) continue;
      const std::string name = entry.path().filename().string();
      if (!impl->files.emplace(name, entry.path()).second) {
        throw InputError(path.string(), "two files named '" + name + "' in the release");
      }
    }
    return KitReleaseFiles(std::move(impl));
  }
  if (!std::filesystem::exists(path, error))
    throw InputError(path.string(), "no such file or directory");
  int code = 0;
  impl->archive = zip_open(path.c_str(), ZIP_RDONLY, &code);
  if (impl->archive == nullptr) {
    zip_error_t zip_error;
    zip_error_init_with_code(&zip_error, code);
    const std::string reason = zip_error_strerror(&zip_error);
    zip_error_fini(&zip_error);
    throw InputError(path.string(), "not a KIT-ML release folder or readable zip: " + reason);
  }
  const zip_int64_t count = zip_get_num_entries(impl->archive, 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    const char* entry_name = zip_get_name(impl->archive, static_cast<zip_uint64_t>(i), 0);
    if (entry_name == nullptr) continue;
    const std::string full(entry_name);
    if (full.empty() || full.back() == '/') continue;
    const std::string name = full.substr(full.find_last_of('/') + 1);
    if (!impl->entries.emplace(name, static_cast<zip_uint64_t>(i)).second) {
      throw InputError(path.string(), "two entries named '" + name + "' in the zip");
    }
  }
  return KitReleaseFiles(std::move(impl));
}

bool KitReleaseFiles::contains(const std::string& name) const {
  return impl_->files.contains(name) || impl_->entries.contains(name);
}

std::string KitReleaseFiles::describe(const std::string& name) const {
  if (const auto it = impl_->files.find(name); it != impl_->files.end()) return it->second.string();
  return impl_->path.string() + (impl_->archive != nullptr ? ":" : "/") + name;
}

std::string KitReleaseFiles::read(const std::string& name) const {
  if (const auto it = impl_->files.find(name); it != impl_->files.end())
    return read_file(it->second);
  const auto it = impl_->entries.find(name);
  if (it == impl_->entries.end())
    throw InputError(describe(name), "missing from the KIT-ML release");
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat_index(impl_->archive, it->second, 0, &stat) != 0 ||
      (stat.valid & ZIP_STAT_SIZE) == 0) {
    throw InputError(describe(name), "cannot read the zip entry's size");
  }
  zip_file_t* file = zip_fopen_index(impl_->archive, it->second, 0);
  if (file == nullptr)
    throw InputError(describe(name),
                     std::string("cannot open the zip entry: ") + zip_strerror(impl_->archive));
  std::string bytes(static_cast<std::size_t>(stat.size), '\0');
  const zip_int64_t got = zip_fread(file, bytes.data(), stat.size);
  zip_fclose(file);
  if (got < 0 || static_cast<zip_uint64_t>(got) != stat.size)
    throw InputError(describe(name), "truncated or corrupt zip entry");
  return bytes;
}

void for_each_kit_release_sample(const KitReleaseFiles& release, const MmmModel& model,
                                 KitScale scale,
                                 const std::function<void(KitReleaseSample&&)>& visit) {
  for (const std::string& id : release.ids()) {
    KitReleaseSample sample;
    sample.id = id;
    const std::string motion_name = id + "_mmm.xml";
    const MmmMotion mmm =
        parse_mmm_motion(release.read(motion_name), release.describe(motion_name));
    sample.motion = kit_motion_from_mmm(model, mmm, scale, release.describe(motion_name));

    const std::string annotations_name = id + "_annotations.json";
    const std::string where = release.describe(annotations_name);
    const nlohmann::json sentences = parse_json(release.read(annotations_name), where);
    if (!sentences.is_array()) throw InputError(where, "expected a JSON array of sentences");
    for (std::size_t i = 0; i < sentences.size(); ++i) {
      if (!sentences[i].is_string())
        throw InputError(where + ": [" + std::to_string(i) + "]", "expected a string");
      sample.sentences.push_back(sentences[i].get<std::string>());
    }

    const std::string meta_name = id + "_meta.json";
    sample.meta_json = release.read(meta_name);
    if (!parse_json(sample.meta_json, release.describe(meta_name)).is_object())
      throw InputError(release.describe(meta_name), "expected a JSON object");
    visit(std::move(sample));
  }
}

}  // namespace jl2p
