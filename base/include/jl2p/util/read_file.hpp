// Reading a whole input file, with the one error message every loader gives for a missing or
// unreadable file.
#pragma once

#include <filesystem>
#include <string>

namespace jl2p {

// The file's bytes. InputError "PATH: no such file" / "PATH: is a directory" /
// "PATH: cannot be read: REASON".
std::string read_file(const std::filesystem::path& path);

}  // namespace jl2p
