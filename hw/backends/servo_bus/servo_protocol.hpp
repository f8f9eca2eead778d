// Packet codecs of serial bus servos, apart from any port (as in DynamixelSDK): they turn
// requests into bytes and bytes into packets, so they are tested on byte vectors alone.
//
// Two protocols implement ServoProtocol: Dynamixel Protocol 2.0 (dynamixel_protocol.hpp) and
// Feetech SCS/STS (feetech_protocol.hpp), both through InstructionProtocol (below), which builds
// the requests they share. The bus servo backend speaks through the ServoProtocol interface.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace jl2p::hw {

using Bytes = std::vector<std::uint8_t>;

// One packet off the wire: `code` is the instruction of an instruction packet, or the status
// code (Dynamixel: 0x55, with the error byte first in `params`; Feetech: the error byte).
struct ServoPacket {
  std::uint8_t id = 0;
  std::uint8_t code = 0;
  Bytes params;  // Dynamixel: already de-stuffed
};

enum class DecodeStatus {
  kComplete,   // `packet` holds the packet; `consumed` bytes (garbage before it included) used
  kNeedMore,   // no complete packet yet; `consumed` leading bytes are garbage and may go
  kBadCheck,   // a whole packet whose CRC/checksum is wrong; `consumed` covers it
  kMalformed,  // a header with an impossible length; `consumed` skips the header
};

struct DecodeResult {
  DecodeStatus status = DecodeStatus::kNeedMore;
  std::size_t consumed = 0;
  ServoPacket packet;
};

// A servo's reply to one of our requests, as the backend needs it.
struct ServoReply {
  std::uint8_t id = 0;
  std::uint8_t error = 0;  // the status error byte; 0 = fine
  Bytes data;              // parameters after the error byte
};

class ServoProtocol {
 public:
  virtual ~ServoProtocol() = default;
  virtual const char* name() const = 0;  // "dynamixel", "feetech sts", ...
  virtual std::uint8_t broadcast_id() const = 0;

  virtual Bytes ping(std::uint8_t id) const = 0;
  virtual Bytes read(std::uint8_t id, std::uint16_t address, std::uint16_t length) const = 0;
  virtual Bytes write(std::uint8_t id, std::uint16_t address,
                      std::span<const std::uint8_t> data) const = 0;
  // `data` holds `length` bytes per id, in the order of `ids`. No servo replies.
  virtual Bytes sync_write(std::uint16_t address, std::uint16_t length,
                           std::span<const std::uint8_t> ids,
                           std::span<const std::uint8_t> data) const = 0;
  // Every listed servo replies with its own status packet, in the order of `ids`.
  virtual Bytes sync_read(std::uint16_t address, std::uint16_t length,
                          std::span<const std::uint8_t> ids) const = 0;

  // Finds the first packet in `buffer`.
  virtual DecodeResult decode(std::span<const std::uint8_t> buffer) const = 0;
  // A decoded status packet as a reply; false if it is not a status packet.
  virtual bool to_reply(const ServoPacket& packet, ServoReply& reply) const = 0;
  // Whether a status error byte means the reply cannot be trusted or the servo is faulty.
  virtual bool is_fault(std::uint8_t error) const = 0;
  virtual std::string describe_error(std::uint8_t error) const = 0;

  // Register values of `size` bytes (1, 2 or 4) in the protocol's byte order and sign
  // convention (Dynamixel: two's complement; Feetech: sign and magnitude, sign in bit 15).
  virtual std::int64_t decode_value(const std::uint8_t* bytes, int size) const = 0;
  virtual void encode_value(std::int64_t value, int size, std::uint8_t* out) const = 0;
};

// The instructions both protocols share, with the same codes and broadcast id.
namespace servo_instruction {
enum : std::uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kSyncRead = 0x82,
  kSyncWrite = 0x83,
};
inline constexpr std::uint8_t kBroadcastId = 0xFE;
}  // namespace servo_instruction

// The requests of both protocols: ping, read, write, sync write and sync read to the shared
// instruction codes, their parameters starting with the register address (and length). A
// protocol says how a packet is framed and how wide its address and length fields are.
class InstructionProtocol : public ServoProtocol {
 public:
  // How a protocol frames its packets: the whole packet of `code` with `params` to `id`, and
  // the first packet in a buffer.
  struct Framing {
    Bytes (*encode)(std::uint8_t id, std::uint8_t code,
                    std::span<const std::uint8_t> params) = nullptr;
    DecodeResult (*decode)(std::span<const std::uint8_t> buffer) = nullptr;
    int field_bytes = 2;  // width of the register address and length fields: 1 or 2 (little-endian)
  };
  explicit InstructionProtocol(Framing framing) : framing_(framing) {}

  std::uint8_t broadcast_id() const final { return servo_instruction::kBroadcastId; }
  Bytes ping(std::uint8_t id) const final;
  Bytes read(std::uint8_t id, std::uint16_t address, std::uint16_t length) const final;
  Bytes write(std::uint8_t id, std::uint16_t address,
              std::span<const std::uint8_t> data) const final;
  Bytes sync_write(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                   std::span<const std::uint8_t> data) const final;
  Bytes sync_read(std::uint16_t address, std::uint16_t length,
                  std::span<const std::uint8_t> ids) const final;
  DecodeResult decode(std::span<const std::uint8_t> buffer) const final {
    return framing_.decode(buffer);
  }
  bool is_fault(std::uint8_t error) const final { return error != 0; }

 private:
  // Appends a register address or length (`what`) in the protocol's width;
  // std::invalid_argument where it does not fit.
  void put_field(Bytes& params, std::uint16_t value, const char* what) const;

  Framing framing_;
};

}  // namespace jl2p::hw
