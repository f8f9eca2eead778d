// Reading a whole input file, with the one error message every loader gives for a missing or
// unreadable file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace jl2p {

// The largest input file read whole (models and corpora included): 4 GiB.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{4} << 30;

// The file's bytes, checked before anything is allocated: InputError "PATH: no such file" /
// "PATH: is a directory" / "PATH: is not a regular file (a device, a pipe or a socket)" /
// "PATH: is N bytes, over the M bytes an input may have" / "PATH: cannot be read: REASON".
std::string read_file(const std::filesystem::path& path,
                      std::uintmax_t max_bytes = kMaxInputFileBytes);

}  // namespace jl2p
