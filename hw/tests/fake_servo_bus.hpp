// A bus of simulated servos behind a pseudo-terminal (openpty): the backend opens
// device_path() like a real USB adapter, and a thread answers its packets the way Dynamixel
// X-series or Feetech STS servos do (ping, read, write, sync read, sync write, against a
// 256-byte control table per servo; with torque on, present position follows goal at once).
// On request it drops replies or corrupts their CRC/checksum, for the fault tests.
//
// The instruction parameters are parsed here from the protocol documents, independently of
// the codecs' request builders; framing (header, CRC, stuffing) uses the codecs under test,
// which are pinned to the published byte vectors separately.
#pragma once

#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "servo_bus/servo_bus_hardware.hpp"

namespace jl2p::hw::testing {

class FakeServoBus {
 public:
  FakeServoBus(ServoBusKind kind, std::vector<std::uint8_t> ids);
  ~FakeServoBus();
  FakeServoBus(const FakeServoBus&) = delete;
  FakeServoBus& operator=(const FakeServoBus&) = delete;

  const std::string& device_path() const { return device_path_; }

  // Control table access (little-endian on Dynamixel and STS, big-endian on SCS).
  void set_register(std::uint8_t id, std::uint16_t address, std::int64_t value, int size);
  std::int64_t get_register(std::uint8_t id, std::uint16_t address, int size) const;

  // Faults: the next `count` replies of `id` are not sent; the next `count` replies (any
  // servo) carry a wrong CRC/checksum; `id` stops answering altogether (count < 0); every
  // reply of `id` carries `error` in its status error byte.
  void drop_replies(std::uint8_t id, int count);
  void corrupt_replies(int count);
  void set_status_error(std::uint8_t id, std::uint8_t error);
  // Every packet the backend sends comes back to it first, as from an adapter whose TX is
  // joined to its RX.
  void echo_requests(bool echo);

  // What the bus saw: instruction code -> number of packets.
  int packets(std::uint8_t instruction) const;
  // Goal positions written by sync write, one entry per packet, per id in order.
  std::vector<std::vector<std::int64_t>> sync_written_goals() const;

 private:
  struct Servo {
    std::array<std::uint8_t, 256> table{};
    int drop = 0;
    std::uint8_t error = 0;
  };
  void serve();
  void handle(const ServoPacket& packet);
  void reply(std::uint8_t id, const Bytes& data);
  void after_write(Servo& servo);
  std::uint16_t address_at(const Bytes& params, std::size_t offset) const;

  ServoBusKind kind_;
  std::unique_ptr<ServoProtocol> protocol_;
  ControlTable table_;
  int master_fd_ = -1;
  int slave_fd_ = -1;
  int stop_fd_ = -1;
  std::string device_path_;
  mutable std::mutex mutex_;
  std::map<std::uint8_t, Servo> servos_;
  int corrupt_ = 0;
  bool echo_ = false;
  std::map<std::uint8_t, int> packet_counts_;
  std::vector<std::vector<std::int64_t>> sync_goals_;
  std::thread thread_;
};

}  // namespace jl2p::hw::testing
