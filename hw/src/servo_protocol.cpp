#include "jl2p/hw/servo_protocol.hpp"

#include <stdexcept>
#include <string>

namespace jl2p::hw {

using namespace servo_instruction;

Bytes InstructionProtocol::ping(std::uint8_t id) const {
  return frame(id, kPing, {});
}

Bytes InstructionProtocol::read(std::uint8_t id, std::uint16_t address,
                                std::uint16_t length) const {
  Bytes params;
  put_field(params, address, "address");
  put_field(params, length, "length");
  return frame(id, kRead, params);
}

Bytes InstructionProtocol::write(std::uint8_t id, std::uint16_t address,
                                 std::span<const std::uint8_t> data) const {
  Bytes params;
  params.reserve(2 + data.size());
  put_field(params, address, "address");
  params.insert(params.end(), data.begin(), data.end());
  return frame(id, kWrite, params);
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
  return frame(kBroadcastId, kSyncWrite, params);
}

Bytes InstructionProtocol::sync_read(std::uint16_t address, std::uint16_t length,
                                     std::span<const std::uint8_t> ids) const {
  Bytes params;
  params.reserve(4 + ids.size());
  put_field(params, address, "address");
  put_field(params, length, "length");
  params.insert(params.end(), ids.begin(), ids.end());
  return frame(kBroadcastId, kSyncRead, params);
}

}  // namespace jl2p::hw
