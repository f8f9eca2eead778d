#include "jl2p/util/binary_file.hpp"

#include <zlib.h>

#include <algorithm>

#include "jl2p/util/read_file.hpp"

namespace jl2p {

std::uint32_t crc32_of(std::string_view bytes) {
  uLong crc = ::crc32(0L, Z_NULL, 0);
  const auto* data = reinterpret_cast<const Bytef*>(bytes.data());
  std::size_t left = bytes.size();
  while (left > 0) {  // zlib takes uInt lengths
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
    crc = ::crc32(crc, data, chunk);
    data += chunk;
    left -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

void BinaryWriter::write_file(const std::filesystem::path& path, std::string_view magic,
                              std::uint32_t version, Overwrite overwrite) const {
  if (magic.size() != 8) throw std::logic_error("binary file magic must be 8 bytes");
  BinaryWriter header;
  header.payload_.append(magic);
  header.put<std::uint32_t>(version);
  header.put<std::uint64_t>(payload_.size());
  header.put<std::uint32_t>(crc32_of(payload_));
  write_file_atomically(path, overwrite, [&](std::ostream& out) {
    out.write(header.payload_.data(), static_cast<std::streamsize>(header.payload_.size()));
    out.write(payload_.data(), static_cast<std::streamsize>(payload_.size()));
  });
}

BinaryReader::BinaryReader(std::filesystem::path path, std::uint32_t version, std::string payload)
    : path_(std::move(path)), version_(version), payload_(std::move(payload)) {}

BinaryReader BinaryReader::open(const std::filesystem::path& path, std::string_view magic,
                                std::uint32_t max_version) {
  const std::string content = read_file(path);
  if (content.size() < kBinaryHeaderSize || content.compare(0, 8, magic) != 0) {
    throw InputError(path.string(), "not a jl2p '" + std::string(magic) + "' file (wrong magic)");
  }
  BinaryReader header(path, 0, content.substr(8, kBinaryHeaderSize - 8));
  const auto version = header.get<std::uint32_t>("version");
  const auto payload_size = header.get<std::uint64_t>("payload size");
  const auto checksum = header.get<std::uint32_t>("checksum");
  if (version == 0 || version > max_version) {
    throw InputError(path.string(), "format version " + std::to_string(version) +
                                        " is not supported (this jl2p reads versions 1 to " +
                                        std::to_string(max_version) + ")");
  }
  const std::size_t actual = content.size() - kBinaryHeaderSize;
  if (payload_size != actual) {
    throw InputError(path.string(), "truncated or padded: header says " +
                                        std::to_string(payload_size) + " payload bytes, file has " +
                                        std::to_string(actual));
  }
  std::string payload = content.substr(kBinaryHeaderSize);
  if (crc32_of(payload) != checksum) {
    throw InputError(path.string(), "checksum mismatch: the file is corrupted");
  }
  return BinaryReader(path, version, std::move(payload));
}

std::string BinaryReader::get_string(std::string_view field) {
  const auto size = get<std::uint64_t>(field);
  if (size > remaining()) fail_truncated(field);
  return std::string(take(static_cast<std::size_t>(size), field), static_cast<std::size_t>(size));
}

const char* BinaryReader::take(std::size_t bytes, std::string_view field) {
  if (bytes > remaining()) fail_truncated(field);
  const char* data = payload_.data() + offset_;
  offset_ += bytes;
  return data;
}

void BinaryReader::expect_end() const {
  if (remaining() != 0) {
    fail(std::to_string(remaining()) + " unexpected bytes after the last field");
  }
}

void BinaryReader::fail(const std::string& message) const {
  throw InputError(path_.string(), message);
}

void BinaryReader::fail_truncated(std::string_view field) const {
  fail("payload ends before field '" + std::string(field) + "' (file from another version?)");
}

}  // namespace jl2p
