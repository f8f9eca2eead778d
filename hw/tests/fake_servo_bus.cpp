#include "fake_servo_bus.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/eventfd.h>
#include <termios.h>
#include <unistd.h>

#include <stdexcept>

#include "servo_bus/dynamixel_protocol.hpp"
#include "servo_bus/feetech_protocol.hpp"

namespace jl2p::hw::testing {
namespace {

constexpr std::uint8_t kPing = 0x01, kRead = 0x02, kWrite = 0x03, kSyncRead = 0x82,
                       kSyncWrite = 0x83;

}  // namespace

FakeServoBus::FakeServoBus(ServoBusKind kind, std::vector<std::uint8_t> ids)
    : kind_(kind), protocol_(make_servo_protocol(kind)), table_(default_control_table(kind)) {
  char name[256] = {};
  if (openpty(&master_fd_, &slave_fd_, name, nullptr, nullptr) != 0) {
    throw std::runtime_error("openpty failed");
  }
  device_path_ = name;
  termios tty{};
  tcgetattr(slave_fd_, &tty);
  cfmakeraw(&tty);
  tcsetattr(slave_fd_, TCSANOW, &tty);
  fcntl(master_fd_, F_SETFL, fcntl(master_fd_, F_GETFL) | O_NONBLOCK);
  stop_fd_ = eventfd(0, EFD_CLOEXEC);
  for (std::uint8_t id : ids) {
    Servo& s = servos_[id];
    s.table.fill(0);
    // Model number at 0 (Dynamixel XM430-W350: 1020; the STS reply carries none).
    s.table[0] = 0xFC;
    s.table[1] = 0x03;
  }
  for (std::uint8_t id : ids) {
    set_register(id, table_.present_position, 2048, table_.present_position_size);
    set_register(id, table_.goal_position, 2048, table_.goal_position_size);
  }
  thread_ = std::thread([this] { serve(); });
}

FakeServoBus::~FakeServoBus() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(stop_fd_, &one, sizeof one);
  thread_.join();
  ::close(stop_fd_);
  ::close(slave_fd_);
  ::close(master_fd_);
}

void FakeServoBus::set_register(std::uint8_t id, std::uint16_t address, std::int64_t value,
                                int size) {
  std::lock_guard lock(mutex_);
  protocol_->encode_value(value, size, servos_.at(id).table.data() + address);
}

std::int64_t FakeServoBus::get_register(std::uint8_t id, std::uint16_t address, int size) const {
  std::lock_guard lock(mutex_);
  return protocol_->decode_value(servos_.at(id).table.data() + address, size);
}

void FakeServoBus::drop_replies(std::uint8_t id, int count) {
  std::lock_guard lock(mutex_);
  servos_.at(id).drop = count;
}

void FakeServoBus::corrupt_replies(int count) {
  std::lock_guard lock(mutex_);
  corrupt_ = count;
}

void FakeServoBus::set_status_error(std::uint8_t id, std::uint8_t error) {
  std::lock_guard lock(mutex_);
  servos_.at(id).error = error;
}

void FakeServoBus::echo_requests(bool echo) {
  std::lock_guard lock(mutex_);
  echo_ = echo;
}

int FakeServoBus::packets(std::uint8_t instruction) const {
  std::lock_guard lock(mutex_);
  const auto it = packet_counts_.find(instruction);
  return it == packet_counts_.end() ? 0 : it->second;
}

std::vector<std::vector<std::int64_t>> FakeServoBus::sync_written_goals() const {
  std::lock_guard lock(mutex_);
  return sync_goals_;
}

void FakeServoBus::serve() {
  Bytes buffer;
  for (;;) {
    pollfd fds[2] = {{master_fd_, POLLIN, 0}, {stop_fd_, POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0) continue;
    if (fds[1].revents & POLLIN) return;
    std::uint8_t chunk[512];
    const ssize_t n = ::read(master_fd_, chunk, sizeof chunk);
    if (n <= 0) continue;
    buffer.insert(buffer.end(), chunk, chunk + n);
    for (;;) {
      const DecodeResult d = protocol_->decode(buffer);
      const ServoPacket packet = d.packet;
      const Bytes raw(buffer.begin(), buffer.begin() + static_cast<long>(d.consumed));
      buffer.erase(buffer.begin(), buffer.begin() + static_cast<long>(d.consumed));
      if (d.status == DecodeStatus::kComplete) {
        std::lock_guard lock(mutex_);
        if (echo_) {
          [[maybe_unused]] const ssize_t echoed = ::write(master_fd_, raw.data(), raw.size());
        }
        handle(packet);
      } else if (d.status == DecodeStatus::kNeedMore) {
        break;
      }
    }
  }
}

std::uint16_t FakeServoBus::address_at(const Bytes& params, std::size_t offset) const {
  // Dynamixel: 2-byte little-endian addresses and lengths; Feetech: 1 byte.
  if (kind_ == ServoBusKind::kDynamixel) {
    return static_cast<std::uint16_t>(params.at(offset) | (params.at(offset + 1) << 8));
  }
  return params.at(offset);
}

void FakeServoBus::after_write(Servo& servo) {
  // With torque on, the servo is at its goal by the next request (an ideal servo).
  if (servo.table[table_.torque_enable] == 0) return;
  const std::int64_t goal =
      protocol_->decode_value(servo.table.data() + table_.goal_position, table_.goal_position_size);
  protocol_->encode_value(goal, table_.present_position_size,
                          servo.table.data() + table_.present_position);
}

void FakeServoBus::reply(std::uint8_t id, const Bytes& data) {
  Servo& servo = servos_.at(id);
  if (servo.drop != 0) {
    if (servo.drop > 0) --servo.drop;
    return;
  }
  Bytes packet;
  if (kind_ == ServoBusKind::kDynamixel) {
    Bytes params = {servo.error};
    params.insert(params.end(), data.begin(), data.end());
    packet = dynamixel::encode_packet(id, dynamixel::kStatus, params);
  } else {
    packet = feetech::encode_packet(id, servo.error, data);
  }
  if (corrupt_ > 0) {
    --corrupt_;
    packet.back() ^= 0x5A;
  }
  std::size_t done = 0;
  while (done < packet.size()) {
    const ssize_t n = ::write(master_fd_, packet.data() + done, packet.size() - done);
    if (n > 0) done += static_cast<std::size_t>(n);
  }
}

void FakeServoBus::handle(const ServoPacket& packet) {
  ++packet_counts_[packet.code];
  const std::size_t a = kind_ == ServoBusKind::kDynamixel ? 2 : 1;  // address/length width
  const Bytes& p = packet.params;
  const bool addressed = servos_.count(packet.id) != 0;
  switch (packet.code) {
    case kPing:
      if (addressed)
        reply(packet.id, kind_ == ServoBusKind::kDynamixel ? Bytes{0xFC, 0x03, 0x2E} : Bytes{});
      break;
    case kRead: {
      if (!addressed) break;
      const std::uint16_t address = address_at(p, 0), length = address_at(p, a);
      const auto& table = servos_.at(packet.id).table;
      reply(packet.id, Bytes(table.begin() + address, table.begin() + address + length));
      break;
    }
    case kWrite: {
      if (!addressed) break;
      Servo& servo = servos_.at(packet.id);
      const std::uint16_t address = address_at(p, 0);
      std::copy(p.begin() + static_cast<long>(a), p.end(), servo.table.begin() + address);
      after_write(servo);
      reply(packet.id, {});
      break;
    }
    case kSyncWrite: {
      const std::uint16_t address = address_at(p, 0), length = address_at(p, a);
      std::vector<std::int64_t> goals;
      for (std::size_t i = 2 * a; i + length < p.size() + 1; i += 1u + length) {
        const auto it = servos_.find(p[i]);
        if (it == servos_.end()) continue;
        std::copy(p.begin() + static_cast<long>(i + 1),
                  p.begin() + static_cast<long>(i + 1 + length),
                  it->second.table.begin() + address);
        if (address == table_.goal_position) {
          goals.push_back(protocol_->decode_value(p.data() + i + 1, table_.goal_position_size));
        }
        after_write(it->second);
      }
      sync_goals_.push_back(goals);
      break;
    }
    case kSyncRead: {
      const std::uint16_t address = address_at(p, 0), length = address_at(p, a);
      for (std::size_t i = 2 * a; i < p.size(); ++i) {
        const auto it = servos_.find(p[i]);
        if (it == servos_.end()) continue;
        const auto& table = it->second.table;
        reply(p[i], Bytes(table.begin() + address, table.begin() + address + length));
      }
      break;
    }
    default: break;
  }
}

}  // namespace jl2p::hw::testing
