#include "jl2p/util/read_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "jl2p/util/error.hpp"

namespace jl2p {

std::string read_file(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(path.string(), "no such file");
  if (std::filesystem::is_directory(status)) {
    throw InputError(path.string(), "is a directory, expected a file");
  }
  // A device such as /dev/zero or /dev/urandom never ends: refused before anything is read.
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(path.string(), "is not a regular file (a device, a pipe or a socket)");
  }
  const auto too_big = [&](std::uintmax_t size) {
    return InputError(path.string(), "is " + std::to_string(size) + " bytes, over the " +
                                         std::to_string(max_bytes) + " bytes an input may have");
  };
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) throw too_big(size);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), std::string("cannot be read: ") + std::strerror(errno));
  // Read to the end in chunks, never past max_bytes: a file's size is only a hint (/proc files
  // say 0, a file may grow while it is read).
  std::string content;
  if (!ec) content.reserve(static_cast<std::size_t>(size));
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    const auto got = static_cast<std::size_t>(in.gcount());
    if (content.size() + got > max_bytes) throw too_big(content.size() + got);
    content.append(chunk, got);
  }
  if (in.bad()) throw InputError(path.string(), "read failed");
  return content;
}

}  // namespace jl2p
