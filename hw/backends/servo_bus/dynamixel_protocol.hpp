// Dynamixel Protocol 2.0 (ROBOTIS e-Manual, "Protocol 2.0").
//
//   instruction: FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAM... | CRC_L CRC_H
//   status:      FF FF FD 00 | ID | LEN_L LEN_H | 55   | ERR | PARAM... | CRC_L CRC_H
// LEN counts INST (or 55) through CRC, after byte stuffing: inside INST..PARAM every
// FF FF FD is sent as FF FF FD FD, so the header never appears in a packet. CRC-16 with
// polynomial 0x8005 (initial 0, no reflection) over header through the last parameter.
// Multi-byte values are little-endian. E.g. ping of ID 1: FF FF FD 00 01 03 00 01 19 4E.
#pragma once

#include "servo_bus/servo_protocol.hpp"

namespace jl2p::hw::dynamixel {

enum Instruction : std::uint8_t {
  kPing = servo_instruction::kPing,
  kRead = servo_instruction::kRead,
  kWrite = servo_instruction::kWrite,
  kStatus = 0x55,
  kSyncRead = servo_instruction::kSyncRead,
  kSyncWrite = servo_instruction::kSyncWrite,
};
constexpr std::uint8_t kBroadcastId = servo_instruction::kBroadcastId;
constexpr std::uint8_t kAlertBit = 0x80;  // status error: hardware error alert

// CRC-16/BUYPASS (poly 0x8005, init 0) as the protocol uses it.
std::uint16_t crc16(std::span<const std::uint8_t> bytes);

// A whole packet: header, id, length, the stuffed instruction and parameters, CRC.
Bytes encode_packet(std::uint8_t id, std::uint8_t instruction,
                    std::span<const std::uint8_t> params);
DecodeResult decode_packet(std::span<const std::uint8_t> buffer);

class Protocol final : public InstructionProtocol {
 public:
  Protocol() : InstructionProtocol({encode_packet, decode_packet, 2}) {}
  const char* name() const override { return "dynamixel"; }
  bool to_reply(const ServoPacket& packet, ServoReply& reply) const override;
  std::string describe_error(std::uint8_t error) const override;
  std::int64_t decode_value(const std::uint8_t* bytes, int size) const override;
  void encode_value(std::int64_t value, int size, std::uint8_t* out) const override;
};

}  // namespace jl2p::hw::dynamixel
