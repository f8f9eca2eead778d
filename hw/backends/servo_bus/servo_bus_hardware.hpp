// Serial bus servos: Dynamixel (Protocol 2.0, X-series control table by default) and Feetech
// (SCS/STS, STS3215 control table by default), one backend over the ServoProtocol codecs and
// a SerialPort.
//
// Per joint: servo id, counts per revolution, zero offset (counts at 0 rad), direction (+1/-1)
// and the range of counts the goal register accepts:
//   counts = zero_offset + direction * radians * counts_per_revolution / (2 pi)   (rounded)
// configure pings every servo; activate sets each goal to its present position, then torque
// on (so nothing jumps); read is one sync read (or one read per servo); write is one sync
// write (no reply, as the protocols define); deactivate is torque off for every servo.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/hw/clock.hpp"
#include "jl2p/hw/hardware_interface.hpp"
#include "servo_bus/serial_port.hpp"
#include "servo_bus/servo_protocol.hpp"

namespace jl2p::hw {

enum class ServoBusKind { kDynamixel, kFeetechSts, kFeetechScs };

// Where the backend finds its registers. Sizes are in bytes (1, 2 or 4).
struct ControlTable {
  std::uint16_t torque_enable = 0;
  std::uint16_t goal_position = 0;
  int goal_position_size = 4;
  std::uint16_t present_position = 0;
  int present_position_size = 4;
  std::optional<std::uint16_t> present_velocity;  // absent: read() reports no velocities
  int present_velocity_size = 4;
  double velocity_unit_rpm = 0.229;  // revolutions per minute per count of present_velocity
};
// Dynamixel X-series (XM430, XL430, ...) or Feetech STS3215 / SCS defaults.
ControlTable default_control_table(ServoBusKind kind);
std::unique_ptr<ServoProtocol> make_servo_protocol(ServoBusKind kind);

struct ServoJointConfig {
  std::uint8_t id = 1;
  double counts_per_revolution = 4096.0;
  double zero_offset = 2048.0;  // counts at 0 rad
  int direction = 1;            // +1 or -1
  std::int64_t min_counts = 0;  // the goal register's accepted range
  std::int64_t max_counts = 4095;

  double to_radians(std::int64_t counts) const;
  std::int64_t to_counts(double radians) const;
};

struct ServoBusConfig {
  ServoBusKind kind = ServoBusKind::kDynamixel;
  std::string device;
  int baud = 1000000;
  double reply_timeout_s = 0.02;  // per status packet
  bool use_sync_read = true;      // false: one read per servo (old firmware, mixed buses)
  ControlTable table;
  std::vector<ServoJointConfig> joints;  // one per joint name
};

class ServoBusHardware final : public HardwareInterface {
 public:
  // InputError if the config does not fit the names (sizes, duplicate ids, register sizes).
  ServoBusHardware(std::vector<std::string> joint_names, ServoBusConfig config);
  ~ServoBusHardware() override;
  std::string describe() const override;

 protected:
  HardwareResult on_configure() override;
  HardwareResult on_activate() override;
  HardwareResult on_read(JointState& state) override;
  HardwareResult on_write(const std::vector<double>& positions) override;
  HardwareResult on_deactivate() override;

 private:
  // Sends `request` and collects one status packet from each of `ids`, in order.
  HardwareResult transact(const Bytes& request, std::span<const std::uint8_t> ids, const char* what,
                          std::vector<ServoReply>& replies);
  // The reply of servo `id` (the first of the request's when `first`) by `deadline_s` on
  // `clock`, skipping the request's echo (`echoed` is set when it came back) and packets that
  // are not replies.
  HardwareResult await_reply(const Bytes& request, std::uint8_t id, bool first, double deadline_s,
                             const Clock& clock, const char* what, bool& echoed, ServoReply& reply);
  // Whether the packet `d` found at the front of rx_ is `request` come back (its echo).
  bool is_echo(const DecodeResult& d, const Bytes& request) const;
  HardwareResult send(const Bytes& request, const char* what);
  std::string servo_name(std::uint8_t id) const;
  HardwareResult activate_servos();  // goal := present, torque on, servo by servo
  HardwareResult write_register(std::size_t joint, std::uint16_t address, std::int64_t value,
                                int size, const char* what);

  ServoBusConfig config_;
  std::unique_ptr<ServoProtocol> protocol_;
  std::unique_ptr<SerialPort> port_;
  std::vector<std::uint8_t> ids_;
  // The register span one read covers: present position (and velocity, when adjacent).
  std::uint16_t read_address_ = 0;
  std::uint16_t read_length_ = 0;
  Bytes rx_;                   // receive buffer, reused
  bool echo_noticed_ = false;  // the adapter was seen echoing requests (one notice)
  std::vector<ServoReply> replies_;
  Bytes goal_bytes_;
};

}  // namespace jl2p::hw
