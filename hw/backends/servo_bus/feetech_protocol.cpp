#include "servo_bus/feetech_protocol.hpp"

#include <stdexcept>
#include <string>

namespace jl2p::hw::feetech {
std::uint8_t checksum(std::span<const std::uint8_t> id_through_params) {
  unsigned sum = 0;
  for (std::uint8_t b : id_through_params) sum += b;
  return static_cast<std::uint8_t>(~sum & 0xFF);
}

Bytes encode_packet(std::uint8_t id, std::uint8_t instruction,
                    std::span<const std::uint8_t> params) {
  if (params.size() > 253) throw std::invalid_argument("feetech: at most 253 parameter bytes");
  Bytes out;
  out.reserve(6 + params.size());
  out.push_back(0xFF);
  out.push_back(0xFF);
  out.push_back(id);
  out.push_back(static_cast<std::uint8_t>(params.size() + 2));
  out.push_back(instruction);
  out.insert(out.end(), params.begin(), params.end());
  out.push_back(checksum(std::span<const std::uint8_t>(out).subspan(2)));
  return out;
}

DecodeResult decode_packet(std::span<const std::uint8_t> buffer) {
  DecodeResult result;
  std::size_t start = 0;
  // A header is FF FF followed by an id other than FF (FF FF FF ... is line noise or a longer
  // run of FF: slide by one).
  for (;; ++start) {
    if (start + 3 > buffer.size()) {
      result.consumed = buffer.size() >= 2 ? buffer.size() - 2 : 0;
      return result;
    }
    if (buffer[start] == 0xFF && buffer[start + 1] == 0xFF && buffer[start + 2] != 0xFF) break;
  }
  result.consumed = start;
  if (buffer.size() < start + 4) return result;
  const std::size_t length = buffer[start + 3];
  if (length < 2) {
    result.status = DecodeStatus::kMalformed;
    result.consumed = start + 2;
    return result;
  }
  const std::size_t total = 4 + length;
  if (buffer.size() < start + total) return result;
  const auto packet = buffer.subspan(start, total);
  result.consumed = start + total;
  if (checksum(packet.subspan(2, total - 3)) != packet[total - 1]) {
    result.status = DecodeStatus::kBadCheck;
    return result;
  }
  result.status = DecodeStatus::kComplete;
  result.packet.id = packet[2];
  result.packet.code = packet[4];
  result.packet.params.assign(packet.begin() + 5, packet.end() - 1);
  return result;
}

bool Protocol::to_reply(const ServoPacket& packet, ServoReply& reply) const {
  reply.id = packet.id;
  reply.error = packet.code;
  reply.data = packet.params;
  return true;
}

std::string Protocol::describe_error(std::uint8_t error) const {
  std::string text;
  const auto add = [&](std::uint8_t bit, const char* what) {
    if (error & bit) text += (text.empty() ? "" : ", ") + std::string(what);
  };
  add(kVoltage, "input voltage error");
  add(kAngle, "angle sensor error");
  add(kOverheat, "overheating");
  add(kOverCurrent, "over current");
  add(kOverload, "overload");
  const std::uint8_t other = error & ~(kVoltage | kAngle | kOverheat | kOverCurrent | kOverload);
  if (other != 0)
    text += (text.empty() ? "" : ", ") + std::string("error bits ") + std::to_string(other);
  return text.empty() ? "no error" : text;
}

std::int64_t Protocol::decode_value(const std::uint8_t* bytes, int size) const {
  if (size == 1) return bytes[0];
  if (size != 2) throw std::invalid_argument("feetech: register size must be 1 or 2");
  const unsigned raw =
      series_ == Series::kSts ? (bytes[0] | (bytes[1] << 8)) : ((bytes[0] << 8) | bytes[1]);
  const auto magnitude = static_cast<std::int64_t>(raw & 0x7FFF);
  return (raw & 0x8000) ? -magnitude : magnitude;
}

void Protocol::encode_value(std::int64_t value, int size, std::uint8_t* out) const {
  if (size == 1) {
    out[0] = static_cast<std::uint8_t>(value & 0xFF);
    return;
  }
  if (size != 2) throw std::invalid_argument("feetech: register size must be 1 or 2");
  const std::int64_t magnitude = value < 0 ? -value : value;
  if (magnitude > 0x7FFF) throw std::invalid_argument("feetech: value beyond 15 bits");
  const auto raw = static_cast<unsigned>(magnitude) | (value < 0 ? 0x8000u : 0u);
  const auto low = static_cast<std::uint8_t>(raw & 0xFF);
  const auto high = static_cast<std::uint8_t>(raw >> 8);
  out[0] = series_ == Series::kSts ? low : high;
  out[1] = series_ == Series::kSts ? high : low;
}

}  // namespace jl2p::hw::feetech
