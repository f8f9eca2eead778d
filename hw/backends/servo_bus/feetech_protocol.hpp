// Feetech SCS/STS serial bus servo protocol (FTServo SDK, "SCS/STS communication protocol").
//
//   instruction: FF FF | ID | LEN | INST | PARAM... | CHK
//   status:      FF FF | ID | LEN | ERR  | PARAM... | CHK
// LEN = number of parameters + 2; CHK = ~(ID + LEN + INST + sum of PARAM) & 0xFF. Addresses
// and lengths are one byte. Two-byte values are little-endian on STS/SMS servos (STS3215) and
// big-endian on SCS servos; negative positions and speeds are sign and magnitude with the
// sign in bit 15. E.g. ping of ID 1: FF FF 01 02 01 FB.
#pragma once

#include "servo_bus/servo_protocol.hpp"

namespace jl2p::hw::feetech {

enum Instruction : std::uint8_t {
  kPing = servo_instruction::kPing,
  kRead = servo_instruction::kRead,
  kWrite = servo_instruction::kWrite,
  kSyncRead = servo_instruction::kSyncRead,
  kSyncWrite = servo_instruction::kSyncWrite,
};
constexpr std::uint8_t kBroadcastId = servo_instruction::kBroadcastId;
// Status error bits.
enum ErrorBit : std::uint8_t {
  kVoltage = 0x01,
  kAngle = 0x02,
  kOverheat = 0x04,
  kOverCurrent = 0x08,
  kOverload = 0x20,
};

enum class Series { kSts, kScs };  // STS/SMS: little-endian; SCS: big-endian

std::uint8_t checksum(std::span<const std::uint8_t> id_through_params);
Bytes encode_packet(std::uint8_t id, std::uint8_t instruction,
                    std::span<const std::uint8_t> params);
DecodeResult decode_packet(std::span<const std::uint8_t> buffer);

class Protocol final : public InstructionProtocol {
 public:
  explicit Protocol(Series series)
      : InstructionProtocol({encode_packet, decode_packet, 1}), series_(series) {}
  const char* name() const override {
    return series_ == Series::kSts ? "feetech sts" : "feetech scs";
  }
  bool to_reply(const ServoPacket& packet, ServoReply& reply) const override;
  std::string describe_error(std::uint8_t error) const override;
  std::int64_t decode_value(const std::uint8_t* bytes, int size) const override;
  void encode_value(std::int64_t value, int size, std::uint8_t* out) const override;

 private:
  Series series_;
};

}  // namespace jl2p::hw::feetech
