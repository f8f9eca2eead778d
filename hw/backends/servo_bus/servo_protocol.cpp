#include "servo_bus/servo_protocol.hpp"

#include <stdexcept>
#include <string>

namespace jl2p::hw {

using namespace servo_instruction;

void InstructionProtocol::put_field(Bytes& params, std::uint16_t value, const char* what) const {
  if (framing_.field_bytes == 1 && value > 0xFF) {
    throw std::invalid_argument(std::string(name()) + ": a register " + what +
                                " is one byte, got " + std::to_string(value));
  }
  params.push_back(static_cast<std::uint8_t>(value & 0xFF));
  if (framing_.field_bytes == 2) params.push_back(static_cast<std::uint8_t>(value >> 8));
}

Bytes InstructionProtocol::ping(std::uint8_t id) const {
  return framing_.encode(id, kPing, {});
}

Bytes InstructionProtocol::read(std::uint8_t id, std::uint16_t address,
                                std::uint16_t length) const {
  Bytes params;
  put_field(params, address, "address");
  put_field(params, length, "length");
  return framing_.encode(id, kRead, params);
}

Bytes InstructionProtocol::write(std::uint8_t id, std::uint16_t address,
                                 std::span<const std::uint8_t> data) const {
  Bytes params;
  params.reserve(2 + data.size());
  put_field(params, address, "address");
  params.insert(params.end(), data.begin(), data.end());
  return framing_.encode(id, kWrite, params);
}

Bytes InstructionProtocol::sync_write(std::uint16_t address, std::uint16_t length,
                                      std::span<const std::uint8_t> ids,
                                      std::span<const std::uint8_t> data) const {
  if (data.size() != ids.size() * length)
    throw std::invalid_argument(std::string(name()) + ": sync_write data size");
  Bytes params;
  params.reserve(4 + ids.size() * (1u + length));
  put_field(params, address, "address");
  put_field(params, length, "length");
  for (std::size_t i = 0; i < ids.size(); ++i) {
    params.push_back(ids[i]);
    const auto chunk = data.subspan(i * length, length);
    params.insert(params.end(), chunk.begin(), chunk.end());
  }
  return framing_.encode(kBroadcastId, kSyncWrite, params);
}

Bytes InstructionProtocol::sync_read(std::uint16_t address, std::uint16_t length,
                                     std::span<const std::uint8_t> ids) const {
  Bytes params;
  params.reserve(4 + ids.size());
  put_field(params, address, "address");
  put_field(params, length, "length");
  params.insert(params.end(), ids.begin(), ids.end());
  return framing_.encode(kBroadcastId, kSyncRead, params);
}

}  // namespace jl2p::hw
