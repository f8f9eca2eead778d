// Texts of motions with their time spans, in the format of KIT-ML's `kitml_annotations.json`
// (the TMR annotation format), which jl2p also writes for its own corpora:
//
//   {"00001": {"path": "KIT/4/WalkingStraightForward01_poses", "duration": 3.78,
//              "annotations": [{"seg_id": "00001_0", "text": "A person is walking forwards.",
//                               "start": 0.0, "end": 3.78}]}, ...}
//
// Times are seconds from the start of the motion. jl2p adds an optional "labels" member per
// motion (the structured meaning of a synthetic sample, see jl2p/data/meaning.hpp).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/data/meaning.hpp"

namespace jl2p {

struct TextAnnotation {
  std::string seg_id;
  std::string text;
  double start_s = 0;
  double end_s = 0;
};

struct AnnotatedMotion {
  std::string path;  // where the motion comes from (dataset path, or file relative to the corpus)
  double duration_s = 0;
  std::vector<TextAnnotation> annotations;
  std::optional<Meaning> meaning;          // what the sentence states (synthetic samples)
  std::optional<Performance> performance;  // what the motion does (synthetic samples)
};

// Keyed by motion id, in id order.
using AnnotationTable = std::map<std::string, AnnotatedMotion>;

// InputError naming the file and the key path ("a.json: 00012.annotations[1].end: ...") for a
// malformed file, a missing or mistyped field, a negative or non-finite time, or end < start.
AnnotationTable parse_annotations(std::string_view json_text, const std::string& source);
AnnotationTable load_annotations(const std::filesystem::path& path);
std::string annotations_to_json(const AnnotationTable& table);

}  // namespace jl2p
