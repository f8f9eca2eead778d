// The KIT Motion-Language release: a folder (or a .zip of it) of NNNNN_mmm.xml motions with
// NNNNN_annotations.json (a JSON array of sentences) and NNNNN_meta.json (a JSON object).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/motion.hpp"

namespace jl2p {

struct KitReleaseSample {
  std::string id;                      // "00001"
  Motion motion;                       // 21 joints, mm, y up, facing +Z at frame 0, 100 Hz
  std::vector<std::string> sentences;  // NNNNN_annotations.json (may be empty)
  std::string meta_json;               // NNNNN_meta.json as written (a JSON object)
};

// The files of a release folder or zip, by base name ("00001_mmm.xml"), in any sub-folder.
class KitReleaseFiles {
 public:
  // InputError if `path` is neither a folder nor a readable zip, or holds no NNNNN_mmm.xml.
  static KitReleaseFiles open(const std::filesystem::path& path);
  ~KitReleaseFiles();
  KitReleaseFiles(KitReleaseFiles&&) noexcept;
  KitReleaseFiles& operator=(KitReleaseFiles&&) noexcept;

  const std::vector<std::string>& ids() const { return ids_; }  // sorted
  bool contains(const std::string& name) const;
  // The bytes of a file by base name; InputError naming release and file if absent.
  std::string read(const std::string& name) const;
  // "RELEASE/00001_mmm.xml" or "RELEASE.zip:00001_mmm.xml", for messages.
  std::string describe(const std::string& name) const;

 private:
  struct Impl;
  explicit KitReleaseFiles(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  std::vector<std::string> ids_;
};

// Calls `visit` for each motion of the release in id order: FK with `model` at `scale`.
// The first bad file stops the import with its InputError.
void for_each_kit_release_sample(const KitReleaseFiles& release, const MmmModel& model,
                                 KitScale scale,
                                 const std::function<void(KitReleaseSample&&)>& visit);

}  // namespace jl2p
