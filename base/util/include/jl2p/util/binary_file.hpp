// The versioned, checksummed binary container of every file a user keeps (datasets, models,
// checkpoints). Layout, little-endian:
//
//   offset  size  field
//        0     8  magic: 8 ASCII bytes naming the kind of file, e.g. "JL2PDSET"
//        8     4  u32 format version of that kind
//       12     8  u64 payload size in bytes
//       20     4  u32 CRC-32 (zlib polynomial) of the payload
//       24     n  payload: fields in the order the kind's writer puts them
//
// Inside the payload, put_string/put_array write a u64 count before the elements. A reader
// checks magic, version, size and checksum before handing out a single field, so a truncated
// or corrupted file is one clear InputError, never garbage weights.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {

static_assert(std::endian::native == std::endian::little, "jl2p files are little-endian");

inline constexpr std::size_t kBinaryHeaderSize = 24;

class BinaryWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* bytes = reinterpret_cast<const char*>(&value);
    payload_.append(bytes, sizeof(T));
  }
  void put_string(std::string_view text) {
    put<std::uint64_t>(text.size());
    payload_.append(text.data(), text.size());
  }
  template <typename T>
  void put_array(std::span<const T> values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(values.size());
    payload_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
  }

  const std::string& payload() const { return payload_; }
  // Writes header + payload atomically (see AtomicFile). `magic` must be 8 characters.
  void write_file(const std::filesystem::path& path, std::string_view magic, std::uint32_t version,
                  Overwrite overwrite) const;

 private:
  std::string payload_;
};

class BinaryReader {
 public:
  // Reads and checks the whole file: InputError if it is missing, of another kind, of a
  // version newer than `max_version`, truncated, or fails its checksum.
  static BinaryReader open(const std::filesystem::path& path, std::string_view magic,
                           std::uint32_t max_version);

  std::uint32_t version() const { return version_; }
  const std::filesystem::path& path() const { return path_; }

  // Each read names the field it is for, so a short payload reports which field is missing.
  template <typename T>
  T get(std::string_view field) {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T), field), sizeof(T));
    return value;
  }
  std::string get_string(std::string_view field);
  template <typename T>
  std::vector<T> get_array(std::string_view field) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto count = get<std::uint64_t>(field);
    if (count > remaining() / sizeof(T)) fail_truncated(field);
    std::vector<T> values(static_cast<std::size_t>(count));
    if (values.empty()) return values;  // no memcpy from or to a null pointer, even of 0 bytes
    std::memcpy(values.data(), take(values.size() * sizeof(T), field), values.size() * sizeof(T));
    return values;
  }

  std::size_t remaining() const { return payload_.size() - offset_; }
  // Throws unless every payload byte was read (a writer/reader mismatch).
  void expect_end() const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  BinaryReader(std::filesystem::path path, std::uint32_t version, std::string payload);
  const char* take(std::size_t bytes, std::string_view field);
  [[noreturn]] void fail_truncated(std::string_view field) const;

  std::filesystem::path path_;
  std::uint32_t version_;
  std::string payload_;
  std::size_t offset_ = 0;
};

// CRC-32 (zlib's) of a byte range.
std::uint32_t crc32_of(std::string_view bytes);

}  // namespace jl2p
