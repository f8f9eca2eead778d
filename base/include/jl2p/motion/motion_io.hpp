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
//          when the BVH reproduces the positions less well than 1 mm. No labels.
// Every reader validates the result (Motion::validate): a file with no frames, a NaN, a
// missing column or joint is one InputError naming the file and the field.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>

#include "jl2p/motion/motion.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p {

enum class MotionFileFormat { kCsv, kJson, kBvh };

// The format of a file by its extension; InputError naming the file for any other extension.
MotionFileFormat motion_file_format(const std::filesystem::path& path);

Motion read_motion_file(const std::filesystem::path& path);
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
