#include "jl2p/util/npy.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

constexpr std::string_view kMagic = "\x93NUMPY";
constexpr std::size_t kMaxDimensions = 8;

// The value of `key` in the header dictionary text, up to the next top-level ',' or '}'.
std::string_view header_value(std::string_view header, std::string_view key,
                              const std::string& source) {
  const std::string quoted = "'" + std::string(key) + "'";
  const auto at = header.find(quoted);
  if (at == std::string_view::npos)
    throw InputError(source, "npy header has no '" + std::string(key) + "'");
  std::size_t i = at + quoted.size();
  while (i < header.size() && header[i] == ' ') ++i;
  if (i >= header.size() || header[i] != ':')
    throw InputError(source, "npy header: no ':' after '" + std::string(key) + "'");
  ++i;
  while (i < header.size() && header[i] == ' ') ++i;
  const std::size_t start = i;
  int depth = 0;
  for (; i < header.size(); ++i) {
    const char c = header[i];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth == 0 && (c == ',' || c == '}')) break;
    if (depth < 0) break;
  }
  if (depth != 0 || i >= header.size())
    throw InputError(source, "npy header: malformed value of '" + std::string(key) + "'");
  std::string_view value = header.substr(start, i - start);
  while (!value.empty() && value.back() == ' ') value.remove_suffix(1);
  return value;
}

std::vector<std::size_t> parse_shape(std::string_view text, const std::string& source) {
  if (text.size() < 2 || text.front() != '(' || text.back() != ')') {
    throw InputError(source, "npy header: shape '" + std::string(text) + "' is not a tuple");
  }
  text = text.substr(1, text.size() - 2);
  std::vector<std::size_t> shape;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    if (i >= text.size()) break;
    std::size_t value = 0;
    const auto result = std::from_chars(text.data() + i, text.data() + text.size(), value);
    if (result.ec != std::errc()) throw InputError(source, "npy header: shape has a bad dimension");
    shape.push_back(value);
    i = static_cast<std::size_t>(result.ptr - text.data());
    while (i < text.size() && text[i] == ' ') ++i;
    if (i < text.size()) {
      if (text[i] != ',') throw InputError(source, "npy header: shape has a bad dimension");
      ++i;
    }
    if (shape.size() > kMaxDimensions)
      throw InputError(source, "npy header: more than 8 dimensions");
  }
  return shape;
}

// Where the header dictionary is in the file (after the magic, version and header length).
struct NpyHeaderSpan {
  std::size_t start = 0;   // bytes from the file's start
  std::size_t length = 0;  // bytes, within the file
};

// Reads the magic, the format version (1, 2 or 3) and the header length.
NpyHeaderSpan npy_header_span(std::string_view bytes, const std::string& source) {
  if (bytes.size() < 10 || bytes.substr(0, kMagic.size()) != kMagic)
    throw InputError(source, "not a .npy file (bad magic)");
  const auto major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_length = 0;
  std::size_t header_start = 0;
  if (major == 1) {
    header_length = static_cast<unsigned char>(bytes[8]) |
                    (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw InputError(source, "truncated .npy header");
    for (int b = 3; b >= 0; --b)
      header_length =
          (header_length << 8) | static_cast<unsigned char>(bytes[8 + static_cast<std::size_t>(b)]);
    header_start = 12;
  } else {
    throw InputError(source, "unsupported .npy format version " + std::to_string(major));
  }
  if (header_length > bytes.size() - header_start)
    throw InputError(source, "truncated .npy header");
  return {header_start, header_length};
}

// Bytes per value of the header's dtype: little-endian float32 or float64 only.
std::size_t npy_item_size(std::string_view header, const std::string& source) {
  const std::string_view descr = header_value(header, "descr", source);
  if (descr == "'<f4'") return 4;
  if (descr == "'<f8'") return 8;
  throw InputError(
      source, "npy dtype " + std::string(descr) + " is not supported (expected '<f4' or '<f8')");
}

// The number of values of `shape`; InputError when their bytes would overflow a size_t.
std::size_t npy_value_count(const std::vector<std::size_t>& shape, std::size_t item_size,
                            const std::string& source) {
  std::size_t count = 1;
  for (const std::size_t d : shape) {
    if (d != 0 && count > std::numeric_limits<std::size_t>::max() / d / item_size) {
      throw InputError(source, "npy shape is too large");
    }
    count *= d;
  }
  return count;
}

// Decodes `count` little-endian values of `item_size` bytes from `data` into `values`, each a
// finite number.
void decode_npy_values(std::string_view data, std::size_t count, std::size_t item_size,
                       const std::string& source, std::vector<double>& values) {
  values.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    double value = 0;
    if (item_size == 4) {
      float f = 0;
      std::memcpy(&f, data.data() + 4 * i, 4);
      value = f;
    } else {
      std::memcpy(&value, data.data() + 8 * i, 8);
    }
    if (!std::isfinite(value))
      throw InputError(source, "npy value " + std::to_string(i) + " is not a finite number");
    values[i] = value;
  }
}

}  // namespace

NpyArray parse_npy(std::string_view bytes, const std::string& source) {
  const NpyHeaderSpan span = npy_header_span(bytes, source);
  const std::string_view header = bytes.substr(span.start, span.length);
  if (header.empty() || header.back() != '\n' || header.front() != '{') {
    throw InputError(source, "npy header is not a dictionary ending in a newline");
  }
  const std::size_t item_size = npy_item_size(header, source);
  const std::string_view fortran = header_value(header, "fortran_order", source);
  if (fortran != "False") throw InputError(source, "npy array in Fortran order is not supported");
  NpyArray array;
  array.shape = parse_shape(header_value(header, "shape", source), source);
  const std::size_t count = npy_value_count(array.shape, item_size, source);
  const std::string_view data = bytes.substr(span.start + span.length);
  if (data.size() != count * item_size) {
    throw InputError(source, "npy data has " + std::to_string(data.size()) +
                                 " bytes, shape needs " + std::to_string(count * item_size));
  }
  decode_npy_values(data, count, item_size, source, array.values);
  return array;
}

NpyArray load_npy(const std::filesystem::path& path) {
  return parse_npy(read_file(path), path.string());
}

std::string npy_bytes(const std::vector<std::size_t>& shape, const std::vector<double>& values,
                      bool float32) {
  std::string header = std::string("{'descr': '") + (float32 ? "<f4" : "<f8") +
                       "', 'fortran_order': False, 'shape': (";
  for (std::size_t i = 0; i < shape.size(); ++i)
    header += std::to_string(shape[i]) + (shape.size() == 1 || i + 1 < shape.size() ? "," : "");
  header += "), }";
  // Pad with spaces so that the data starts at a multiple of 64 bytes, as NumPy does.
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string bytes(kMagic);
  bytes += '\x01';
  bytes += '\x00';
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>((header.size() >> 8) & 0xff);
  bytes += header;
  for (const double v : values) {
    if (float32) {
      const auto f = static_cast<float>(v);
      bytes.append(reinterpret_cast<const char*>(&f), 4);
    } else {
      bytes.append(reinterpret_cast<const char*>(&v), 8);
    }
  }
  return bytes;
}

}  // namespace jl2p
