#include "servo_bus/servo_bus_hardware.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "jl2p/hw/clock.hpp"
#include "jl2p/util/error.hpp"
#include "servo_bus/dynamixel_protocol.hpp"
#include "servo_bus/feetech_protocol.hpp"

namespace jl2p::hw {
namespace {

// No servo answers from the broadcast id: a packet from it is an echo of a broadcast request.
constexpr std::uint8_t kBroadcastServoId = 0xFE;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::uint16_t kMaxReadSpan = 32;  // bytes: position and velocity in one request

bool valid_size(ServoBusKind kind, int size) {
  return size == 1 || size == 2 || (size == 4 && kind == ServoBusKind::kDynamixel);
}

}  // namespace

ControlTable default_control_table(ServoBusKind kind) {
  ControlTable t;
  if (kind == ServoBusKind::kDynamixel) {
    // X-series: Torque Enable 64, Goal Position 116, Present Velocity 128, Present Position 132.
    t.torque_enable = 64;
    t.goal_position = 116;
    t.goal_position_size = 4;
    t.present_position = 132;
    t.present_position_size = 4;
    t.present_velocity = 128;
    t.present_velocity_size = 4;
    t.velocity_unit_rpm = 0.229;
  } else {
    // STS3215 (and SCS): Torque Enable 40, Goal Position 42, Present Position 56, Present
    // Speed 58 (steps per second: 4096 steps a revolution).
    t.torque_enable = 40;
    t.goal_position = 42;
    t.goal_position_size = 2;
    t.present_position = 56;
    t.present_position_size = 2;
    t.present_velocity = 58;
    t.present_velocity_size = 2;
    t.velocity_unit_rpm = 60.0 / 4096.0;
  }
  return t;
}

std::unique_ptr<ServoProtocol> make_servo_protocol(ServoBusKind kind) {
  switch (kind) {
    case ServoBusKind::kDynamixel: return std::make_unique<dynamixel::Protocol>();
    case ServoBusKind::kFeetechSts:
      return std::make_unique<feetech::Protocol>(feetech::Series::kSts);
    case ServoBusKind::kFeetechScs:
      return std::make_unique<feetech::Protocol>(feetech::Series::kScs);
  }
  return nullptr;
}

double ServoJointConfig::to_radians(std::int64_t counts) const {
  return direction * (static_cast<double>(counts) - zero_offset) * kTwoPi / counts_per_revolution;
}

std::int64_t ServoJointConfig::to_counts(double radians) const {
  return std::llround(zero_offset + direction * radians * counts_per_revolution / kTwoPi);
}

ServoBusHardware::ServoBusHardware(std::vector<std::string> names, ServoBusConfig config)
    : HardwareInterface(std::move(names)),
      config_(std::move(config)),
      protocol_(make_servo_protocol(config_.kind)) {
  const std::string where = describe();
  if (config_.joints.size() != joint_count()) {
    throw InputError(where, "got servo settings for " + std::to_string(config_.joints.size()) +
                                " joints, expected " + std::to_string(joint_count()));
  }
  std::set<std::uint8_t> seen;
  for (std::size_t j = 0; j < joint_count(); ++j) {
    const ServoJointConfig& s = config_.joints[j];
    const std::string joint = where + ": joint '" + joint_names()[j] + "'";
    if (s.id >= protocol_->broadcast_id()) throw InputError(joint, "servo id must be below 254");
    if (!seen.insert(s.id).second)
      throw InputError(joint, "servo id " + std::to_string(s.id) + " is used twice");
    if (s.direction != 1 && s.direction != -1) throw InputError(joint, "direction must be 1 or -1");
    if (!(s.counts_per_revolution > 0.0))
      throw InputError(joint, "counts_per_revolution must be > 0");
    if (s.min_counts > s.max_counts) throw InputError(joint, "position range is empty");
    ids_.push_back(s.id);
  }
  const ControlTable& t = config_.table;
  if (!valid_size(config_.kind, t.goal_position_size) ||
      !valid_size(config_.kind, t.present_position_size) ||
      (t.present_velocity && !valid_size(config_.kind, t.present_velocity_size))) {
    throw InputError(where, "register sizes must be 1, 2 (or 4 on Dynamixel) bytes");
  }
  read_address_ = t.present_position;
  auto end = static_cast<std::uint16_t>(t.present_position + t.present_position_size);
  if (t.present_velocity) {
    read_address_ = std::min(read_address_, *t.present_velocity);
    end = std::max(end, static_cast<std::uint16_t>(*t.present_velocity + t.present_velocity_size));
  }
  read_length_ = static_cast<std::uint16_t>(end - read_address_);
  if (read_length_ > kMaxReadSpan) {
    throw InputError(where,
                     "present_velocity is too far from present_position to read both at once");
  }
}

ServoBusHardware::~ServoBusHardware() = default;

std::string ServoBusHardware::describe() const {
  return std::string(protocol_->name()) + " " + config_.device;
}

std::string ServoBusHardware::servo_name(std::uint8_t id) const {
  const auto it = std::find(ids_.begin(), ids_.end(), id);
  std::string name = "servo id " + std::to_string(id);
  if (it != ids_.end())
    name += " (joint '" + joint_names()[static_cast<std::size_t>(it - ids_.begin())] + "')";
  return name;
}

HardwareResult ServoBusHardware::send(const Bytes& request, const char* what) {
  const HardwareResult r = port_->write_all(request, config_.reply_timeout_s);
  if (!r) return HardwareResult::failure(describe() + ": " + what + ": " + r.message);
  return r;
}

HardwareResult ServoBusHardware::transact(const Bytes& request, std::span<const std::uint8_t> ids,
                                          const char* what, std::vector<ServoReply>& replies) {
  port_->discard_input();  // stale replies of an earlier timeout must not answer this request
  rx_.clear();
  replies.resize(ids.size());
  if (HardwareResult r = send(request, what); !r) return r;
  SteadyClock clock;
  bool echoed = false;  // the request came back: an adapter that echoes what it sends
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const double deadline_s = clock.now_s() + config_.reply_timeout_s;
    if (HardwareResult r =
            await_reply(request, ids[i], i == 0, deadline_s, clock, what, echoed, replies[i]);
        !r) {
      return r;
    }
  }
  return HardwareResult::success();
}

bool ServoBusHardware::is_echo(const DecodeResult& d, const Bytes& request) const {
  return d.status == DecodeStatus::kComplete && d.consumed >= request.size() &&
         std::equal(request.begin(), request.end(),
                    rx_.begin() + static_cast<long>(d.consumed - request.size()));
}

HardwareResult ServoBusHardware::await_reply(const Bytes& request, std::uint8_t id, bool first,
                                             double deadline_s, const Clock& clock,
                                             const char* what, bool& echoed, ServoReply& reply) {
  for (;;) {
    const DecodeResult d = protocol_->decode(rx_);
    // The request's own bytes, as the first packet: its echo. (Feetech status packets have
    // the instruction packets' form, so the echo would read as a reply with an error.)
    const bool echo = !echoed && first && is_echo(d, request);
    rx_.erase(rx_.begin(), rx_.begin() + static_cast<long>(d.consumed));
    if (echo) {
      echoed = true;
      if (!echo_noticed_)
        notice(describe() + ": the adapter echoes what it sends; echoes are skipped");
      echo_noticed_ = true;
      continue;
    }
    if (d.status == DecodeStatus::kComplete) {
      if (!protocol_->to_reply(d.packet, reply)) continue;  // an instruction packet
      if (reply.id == kBroadcastServoId) continue;  // a late echo of a broadcast (sync write)
      if (reply.id != id) {
        return HardwareResult::failure(describe() + ": " + what + ": expected a reply from " +
                                       servo_name(id) + ", got one from id " +
                                       std::to_string(reply.id));
      }
      if (protocol_->is_fault(reply.error)) {
        return HardwareResult::failure(describe() + ": " + what + ": " + servo_name(id) +
                                       " reports " + protocol_->describe_error(reply.error));
      }
      return HardwareResult::success();
    }
    if (d.status == DecodeStatus::kBadCheck) {
      return HardwareResult::failure(describe() + ": " + what + ": the reply of " + servo_name(id) +
                                     (config_.kind == ServoBusKind::kDynamixel
                                          ? " failed its CRC check"
                                          : " failed its checksum"));
    }
    if (d.status == DecodeStatus::kMalformed) continue;
    const double remaining_s = deadline_s - clock.now_s();
    const std::size_t before = rx_.size();
    if (remaining_s > 0.0) {
      if (HardwareResult r = port_->read_some(rx_, remaining_s); !r) {
        return HardwareResult::failure(describe() + ": " + what + ": " + r.message);
      }
    }
    if (rx_.size() == before && clock.now_s() >= deadline_s) {
      return HardwareResult::failure(
          describe() + ": " + what + ": " + servo_name(id) + " did not reply within " +
          std::to_string(static_cast<int>(config_.reply_timeout_s * 1000)) + " ms" +
          (echoed ? " (only the request's own echo came back: TX wired to RX, or an adapter "
                    "not in half-duplex mode; a wiring or adapter problem, not a servo fault)"
                  : ""));
    }
  }
}

HardwareResult ServoBusHardware::write_register(std::size_t joint, std::uint16_t address,
                                                std::int64_t value, int size, const char* what) {
  std::uint8_t bytes[4];
  protocol_->encode_value(value, size, bytes);
  const std::uint8_t id = ids_[joint];
  return transact(protocol_->write(id, address, std::span(bytes, static_cast<std::size_t>(size))),
                  std::span(&ids_[joint], 1), what, replies_);
}

HardwareResult ServoBusHardware::on_configure() {
  try {
    port_ = std::make_unique<SerialPort>(config_.device, config_.baud);
  } catch (const Error& e) {
    // The port's message starts with the device: "/dev/ttyUSB0: cannot open ...".
    return HardwareResult::failure(std::string(protocol_->name()) + " " + e.what());
  }
  for (std::size_t j = 0; j < ids_.size(); ++j) {
    if (HardwareResult r =
            transact(protocol_->ping(ids_[j]), std::span(&ids_[j], 1), "ping", replies_);
        !r) {
      port_.reset();
      return r;
    }
  }
  return HardwareResult::success();
}

HardwareResult ServoBusHardware::on_activate() {
  // A failure part-way leaves no servo on: those already switched on are switched off again.
  HardwareResult result = activate_servos();
  if (!result) on_deactivate();
  return result;
}

HardwareResult ServoBusHardware::activate_servos() {
  const ControlTable& t = config_.table;
  for (std::size_t j = 0; j < ids_.size(); ++j) {
    // Goal := present position before torque on, so that enabling never moves the joint.
    const Bytes request = protocol_->read(ids_[j], t.present_position,
                                          static_cast<std::uint16_t>(t.present_position_size));
    if (HardwareResult r =
            transact(request, std::span(&ids_[j], 1), "read present position", replies_);
        !r)
      return r;
    if (replies_[0].data.size() != static_cast<std::size_t>(t.present_position_size)) {
      return HardwareResult::failure(describe() + ": " + servo_name(ids_[j]) + " returned " +
                                     std::to_string(replies_[0].data.size()) +
                                     " bytes of present position");
    }
    const std::int64_t present =
        protocol_->decode_value(replies_[0].data.data(), t.present_position_size);
    if (HardwareResult r = write_register(j, t.goal_position, present, t.goal_position_size,
                                          "set goal to present position");
        !r)
      return r;
    if (HardwareResult r = write_register(j, t.torque_enable, 1, 1, "torque on"); !r) return r;
  }
  return HardwareResult::success();
}

HardwareResult ServoBusHardware::on_read(JointState& state) {
  const ControlTable& t = config_.table;
  if (config_.use_sync_read) {
    if (HardwareResult r = transact(protocol_->sync_read(read_address_, read_length_, ids_), ids_,
                                    "sync read", replies_);
        !r)
      return r;
  } else {
    std::vector<ServoReply> all(ids_.size());
    for (std::size_t j = 0; j < ids_.size(); ++j) {
      if (HardwareResult r = transact(protocol_->read(ids_[j], read_address_, read_length_),
                                      std::span(&ids_[j], 1), "read", replies_);
          !r)
        return r;
      all[j] = std::move(replies_[0]);
    }
    replies_ = std::move(all);
  }
  if (t.present_velocity) state.velocities.resize(ids_.size());
  for (std::size_t j = 0; j < ids_.size(); ++j) {
    const Bytes& data = replies_[j].data;
    if (data.size() != read_length_) {
      return HardwareResult::failure(describe() + ": " + servo_name(ids_[j]) + " returned " +
                                     std::to_string(data.size()) + " bytes, expected " +
                                     std::to_string(read_length_));
    }
    const ServoJointConfig& s = config_.joints[j];
    const std::int64_t counts = protocol_->decode_value(
        data.data() + (t.present_position - read_address_), t.present_position_size);
    state.positions[j] = s.to_radians(counts);
    if (t.present_velocity) {
      const std::int64_t v = protocol_->decode_value(
          data.data() + (*t.present_velocity - read_address_), t.present_velocity_size);
      state.velocities[j] =
          s.direction * static_cast<double>(v) * t.velocity_unit_rpm * kTwoPi / 60.0;
    }
  }
  return HardwareResult::success();
}

HardwareResult ServoBusHardware::on_write(const std::vector<double>& positions) {
  const int size = config_.table.goal_position_size;
  goal_bytes_.resize(ids_.size() * static_cast<std::size_t>(size));
  for (std::size_t j = 0; j < ids_.size(); ++j) {
    const ServoJointConfig& s = config_.joints[j];
    const std::int64_t counts = s.to_counts(positions[j]);
    if (counts < s.min_counts || counts > s.max_counts) {
      return HardwareResult::failure(
          describe() + ": joint '" + joint_names()[j] + "': command " +
          std::to_string(positions[j]) + " rad is " + std::to_string(counts) +
          " counts, outside the servo's range [" + std::to_string(s.min_counts) + ", " +
          std::to_string(s.max_counts) + "]; nothing written");
    }
    protocol_->encode_value(counts, size, goal_bytes_.data() + j * static_cast<std::size_t>(size));
  }
  return send(protocol_->sync_write(config_.table.goal_position, static_cast<std::uint16_t>(size),
                                    ids_, goal_bytes_),
              "sync write");
}

HardwareResult ServoBusHardware::on_deactivate() {
  // Torque off every servo, even when one fails, and report all failures.
  std::string failures;
  for (std::size_t j = 0; j < ids_.size(); ++j) {
    if (HardwareResult r = write_register(j, config_.table.torque_enable, 0, 1, "torque off"); !r) {
      failures += (failures.empty() ? "" : "; ") + r.message;
    }
  }
  return failures.empty() ? HardwareResult::success() : HardwareResult::failure(failures);
}

}  // namespace jl2p::hw
