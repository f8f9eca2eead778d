// HumanML3D-style KIT-ML folders: new_joints/ID.npy (frames x 21 x 3 joint positions, float32
// or float64), texts/ID.txt (one "caption#tagged tokens#start#end" line per sentence; start and
// end in seconds, both 0 meaning the whole motion) and split files train.txt, val.txt, test.txt
// (one id per line).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/data/annotations.hpp"
#include "jl2p/motion/motion.hpp"

namespace jl2p {

struct Humanml3dOptions {
  double fps = 12.5;         // KIT in HumanML3D is stored at 12.5 Hz
  double mm_per_unit = 1.0;  // the joints' units (1 for mm, 1000 for metres)
};

struct Humanml3dSample {
  std::string id;
  Motion motion;  // mm, y up, turned to face +Z at frame 0
  std::vector<TextAnnotation> annotations;
};

// One texts/ID.txt file; InputError naming file:line for a line without 4 '#' fields or with
// bad times. Times 0#0 become 0..duration_s.
std::vector<TextAnnotation> parse_humanml3d_texts(std::string_view text, const std::string& id,
                                                  double duration_s, const std::string& source);

// The ids of new_joints/*.npy, sorted; InputError if the folder has no new_joints/.
std::vector<std::string> humanml3d_ids(const std::filesystem::path& dir);
// Loads one sample (new_joints/ID.npy must have shape (T >= 1, 21, 3); texts/ID.txt must exist).
Humanml3dSample load_humanml3d_sample(const std::filesystem::path& dir, const std::string& id,
                                      const Humanml3dOptions& options);

// Split files of a dataset folder: name ("train") -> ids, for every NAME.txt of `names` that
// exists. InputError naming file:line for an empty or duplicate id.
std::map<std::string, std::vector<std::string>> read_split_files(
    const std::filesystem::path& dir, const std::vector<std::string>& names);

}  // namespace jl2p
