#include "servo_bus/dynamixel_protocol.hpp"

#include <array>
#include <stdexcept>

namespace jl2p::hw::dynamixel {
namespace {

constexpr std::array<std::uint8_t, 4> kHeader = {0xFF, 0xFF, 0xFD, 0x00};
constexpr std::size_t kHeaderIdLength = 7;  // header(4) + id(1) + length(2)
constexpr std::size_t kMaxLength = 4096;    // far beyond any control table read

constexpr std::array<std::uint16_t, 256> make_crc_table() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    std::uint16_t crc = static_cast<std::uint16_t>(i << 8);
    for (int bit = 0; bit < 8; ++bit) {
      crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x8005 : crc << 1);
    }
    table[i] = crc;
  }
  return table;
}
constexpr auto kCrcTable = make_crc_table();

void put16(Bytes& out, std::uint16_t value) {
  out.push_back(static_cast<std::uint8_t>(value & 0xFF));
  out.push_back(static_cast<std::uint8_t>(value >> 8));
}

bool ends_with_header_start(const Bytes& out, std::size_t region_begin) {
  const std::size_t n = out.size();
  return n - region_begin >= 3 && out[n - 3] == 0xFF && out[n - 2] == 0xFF && out[n - 1] == 0xFD;
}

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0;
  for (std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable[((crc >> 8) ^ b) & 0xFF]);
  }
  return crc;
}

Bytes encode_packet(std::uint8_t id, std::uint8_t instruction,
                    std::span<const std::uint8_t> params) {
  Bytes out;
  out.reserve(kHeaderIdLength + params.size() + params.size() / 8 + 3);
  for (std::uint8_t b : kHeader) out.push_back(b);
  out.push_back(id);
  put16(out, 0);  // length, filled in below
  // Stuffing runs over the instruction and the parameters as one sequence.
  const std::size_t region_begin = out.size();
  out.push_back(instruction);
  for (std::uint8_t b : params) {
    out.push_back(b);
    if (ends_with_header_start(out, region_begin)) out.push_back(0xFD);
  }
  const auto length = static_cast<std::uint16_t>(out.size() - region_begin + 2);
  out[5] = static_cast<std::uint8_t>(length & 0xFF);
  out[6] = static_cast<std::uint8_t>(length >> 8);
  put16(out, crc16(out));
  return out;
}

DecodeResult decode_packet(std::span<const std::uint8_t> buffer) {
  DecodeResult result;
  std::size_t start = 0;
  for (;; ++start) {
    if (start + kHeader.size() > buffer.size()) {
      // Keep a possible partial header at the end; the rest is garbage.
      result.consumed = buffer.size() >= 3 ? buffer.size() - 3 : 0;
      return result;
    }
    if (std::equal(kHeader.begin(), kHeader.end(), buffer.begin() + static_cast<long>(start)))
      break;
  }
  result.consumed = start;
  if (buffer.size() < start + kHeaderIdLength) return result;
  const std::size_t length = buffer[start + 5] | (static_cast<std::size_t>(buffer[start + 6]) << 8);
  if (length < 3 || length > kMaxLength) {
    result.status = DecodeStatus::kMalformed;
    result.consumed = start + kHeader.size();
    return result;
  }
  const std::size_t total = kHeaderIdLength + length;
  if (buffer.size() < start + total) return result;
  const auto packet = buffer.subspan(start, total);
  result.consumed = start + total;
  const std::uint16_t expected = crc16(packet.first(total - 2));
  const std::uint16_t received =
      static_cast<std::uint16_t>(packet[total - 2] | (packet[total - 1] << 8));
  if (expected != received) {
    result.status = DecodeStatus::kBadCheck;
    return result;
  }
  // De-stuff the instruction and parameters.
  Bytes region;
  region.reserve(length - 2);
  const auto stuffed = packet.subspan(kHeaderIdLength, length - 2);
  for (std::size_t i = 0; i < stuffed.size(); ++i) {
    region.push_back(stuffed[i]);
    if (ends_with_header_start(region, 0)) {
      if (i + 1 >= stuffed.size() || stuffed[i + 1] != 0xFD) {
        result.status = DecodeStatus::kMalformed;  // FF FF FD not stuffed by the sender
        return result;
      }
      ++i;
    }
  }
  result.status = DecodeStatus::kComplete;
  result.packet.id = packet[4];
  result.packet.code = region[0];
  result.packet.params.assign(region.begin() + 1, region.end());
  return result;
}

bool Protocol::to_reply(const ServoPacket& packet, ServoReply& reply) const {
  if (packet.code != kStatus || packet.params.empty()) return false;
  reply.id = packet.id;
  reply.error = packet.params[0];
  reply.data.assign(packet.params.begin() + 1, packet.params.end());
  return true;
}

std::string Protocol::describe_error(std::uint8_t error) const {
  static const char* const kNames[] = {"no error",         "result fail",      "instruction error",
                                       "CRC error",        "data range error", "data length error",
                                       "data limit error", "access error"};
  const int number = error & 0x7F;
  std::string text = number < 8 ? kNames[number] : "error " + std::to_string(number);
  if (error & kAlertBit) {
    text = (number == 0 ? std::string() : text + ", ") +
           "hardware error alert (see Hardware Error Status)";
  }
  return text;
}

std::int64_t Protocol::decode_value(const std::uint8_t* bytes, int size) const {
  switch (size) {
    case 1: return bytes[0];
    case 2: return static_cast<std::int16_t>(bytes[0] | (bytes[1] << 8));
    case 4:
      return static_cast<std::int32_t>(static_cast<std::uint32_t>(bytes[0]) |
                                       (static_cast<std::uint32_t>(bytes[1]) << 8) |
                                       (static_cast<std::uint32_t>(bytes[2]) << 16) |
                                       (static_cast<std::uint32_t>(bytes[3]) << 24));
    default: throw std::invalid_argument("dynamixel: register size must be 1, 2 or 4");
  }
}

void Protocol::encode_value(std::int64_t value, int size, std::uint8_t* out) const {
  if (size != 1 && size != 2 && size != 4) {
    throw std::invalid_argument("dynamixel: register size must be 1, 2 or 4");
  }
  const auto bits = static_cast<std::uint32_t>(static_cast<std::int32_t>(value));
  for (int i = 0; i < size; ++i) out[i] = static_cast<std::uint8_t>((bits >> (8 * i)) & 0xFF);
}

}  // namespace jl2p::hw::dynamixel
