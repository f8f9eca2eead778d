// Checking output names before any work, so a command with two outputs never writes the first
// and then fails on the second's name.
#pragma once

#include <filesystem>

namespace jl2p::viz {

// InputError naming `out` unless it ends in .png, .svg or .pdf (any case).
void check_picture_file_name(const std::filesystem::path& out);
// InputError naming `out` unless it ends in .html or .htm (any case).
void check_viewer_file_name(const std::filesystem::path& out);

}  // namespace jl2p::viz
