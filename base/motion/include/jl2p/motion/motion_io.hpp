// Reading and writing Motions as files a user or another tool keeps.
//
// The format follows the file's extension (case-insensitive):
//   .csv   one row per frame: frame,time_s,root_x,root_y,root_z,BP_x,...,RF_z; millimetres,
//          y up; a "# " comment line states the units and "fps: F". Written with CsvWriter,
//          read with read_numeric_csv. Per-frame labels are not stored (use .json for them).
//   .json  {"format": "jl2p-motion", "version": 1, "units": "mm", "up_axis": "y", "fps": F,
//          "joints": [21 names], "frames": [[x0,y0,z0, x1,...], ...] (3 numbers per joint in
//          the order of "joints"), "labels": [one string per frame] (optional)}
//   .bvh   metres, y up, rotations per joint (see jl2p/motion/bvh.hpp); a warning is logged
//          when the BVH reproduces the positions less well than 1 mm. No labels. Read with
//          the KIT joint names or another skeleton's through a skeleton map
//          (jl2p/motion/skeleton_map.hpp).
// Read only:
//   .xml   a KIT-ML MMM motion (NNNNN_mmm.xml), through the MMM reference model's forward
//          kinematics at the subject's height (jl2p/motion/mmm.hpp).
//   .npy   a HumanML3D joint array (jl2p/motion/joint_array.hpp).
// Every reader validates the result (Motion::validate): a file with no frames, a NaN, a
// missing column or joint is one InputError naming the file and the field.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/motion/motion.hpp"
#include "jl2p/motion/skeleton_map.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p {

enum class MotionFileFormat { kCsv, kJson, kBvh, kMmmXml, kNpy };

// The format of a file by its extension; InputError naming the file for any other extension.
MotionFileFormat motion_file_format(const std::filesystem::path& path);
// InputError naming the file unless jl2p can write it (.csv, .json, .bvh): check before work.
void check_writable_motion_file(const std::filesystem::path& path);

// What reading the formats that need more than the file takes.
struct MotionReadOptions {
  std::filesystem::path mmm_model;  // the MMM reference model (.xml motions need it)
  // Skeletons a .bvh may be written in; the one whose joints the file has is used.
  std::vector<SkeletonMap> bvh_skeletons = {kit_skeleton_map()};
  double npy_fps = 0.0;  // frame rate of a .npy joint array; 0: its skeleton's usual rate
};

Motion read_motion_file(const std::filesystem::path& path, const MotionReadOptions& options = {});
// Validates `motion` first, then writes atomically (see AtomicFile; kRefuse keeps an existing
// file and throws InputError).
void write_motion_file(const std::filesystem::path& path, const Motion& motion,
                       Overwrite overwrite);

// The formats on streams and strings; `source` names the input in error messages.
void write_motion_csv(std::ostream& out, const Motion& motion);
Motion parse_motion_csv(std::string_view text, const std::string& source);
void write_motion_json(std::ostream& out, const Motion& motion);
Motion parse_motion_json(std::string_view text, const std::string& source);

// Names of the CSV position columns: "root_x", "root_y", ..., "RF_z" (63 of them).
std::string motion_csv_column(int joint, int axis);

}  // namespace jl2p
