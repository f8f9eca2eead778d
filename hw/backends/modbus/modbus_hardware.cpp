#include "modbus/modbus_hardware.hpp"

#include <modbus.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::hw {
namespace {

constexpr int kMaxBlockRegisters = 120;  // below FC16's 123 and FC03's 125

void put_words(std::uint32_t bits, WordOrder order, std::uint16_t* out) {
  const auto high = static_cast<std::uint16_t>(bits >> 16);
  const auto low = static_cast<std::uint16_t>(bits & 0xFFFF);
  out[0] = order == WordOrder::kBig ? high : low;
  out[1] = order == WordOrder::kBig ? low : high;
}

// An exception reply: the drive answered, so the byte stream is still in step.
bool is_exception_reply(int error) {
  return error >= EMBXILFUN && error <= EMBXGTAR;
}

std::uint32_t get_words(const std::uint16_t* in, WordOrder order) {
  const std::uint32_t high = order == WordOrder::kBig ? in[0] : in[1];
  const std::uint32_t low = order == WordOrder::kBig ? in[1] : in[0];
  return (high << 16) | low;
}

}  // namespace

RegisterType parse_register_type(const std::string& name) {
  if (name == "int16") return RegisterType::kInt16;
  if (name == "uint16") return RegisterType::kUint16;
  if (name == "int32") return RegisterType::kInt32;
  if (name == "uint32") return RegisterType::kUint32;
  if (name == "float32") return RegisterType::kFloat32;
  throw std::invalid_argument("unknown register type '" + name +
                              "' (expected int16, uint16, int32, uint32 or float32)");
}

const char* to_string(RegisterType type) {
  switch (type) {
    case RegisterType::kInt16: return "int16";
    case RegisterType::kUint16: return "uint16";
    case RegisterType::kInt32: return "int32";
    case RegisterType::kUint32: return "uint32";
    case RegisterType::kFloat32: return "float32";
  }
  return "unknown";
}

int register_count(RegisterType type) {
  return type == RegisterType::kInt16 || type == RegisterType::kUint16 ? 1 : 2;
}

double register_min(RegisterType type) {
  switch (type) {
    case RegisterType::kInt16: return -32768.0;
    case RegisterType::kUint16: return 0.0;
    case RegisterType::kInt32: return -2147483648.0;
    case RegisterType::kUint32: return 0.0;
    case RegisterType::kFloat32: return -FLT_MAX;
  }
  return 0.0;
}

double register_max(RegisterType type) {
  switch (type) {
    case RegisterType::kInt16: return 32767.0;
    case RegisterType::kUint16: return 65535.0;
    case RegisterType::kInt32: return 2147483647.0;
    case RegisterType::kUint32: return 4294967295.0;
    case RegisterType::kFloat32: return FLT_MAX;
  }
  return 0.0;
}

bool encode_register_value(double value, RegisterType type, WordOrder order, std::uint16_t* out) {
  if (!std::isfinite(value)) return false;
  if (type == RegisterType::kFloat32) {
    if (std::abs(value) > FLT_MAX) return false;
    const auto f = static_cast<float>(value);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    put_words(bits, order, out);
    return true;
  }
  const double rounded = std::nearbyint(value);
  if (rounded < register_min(type) || rounded > register_max(type)) return false;
  const auto integer = static_cast<std::int64_t>(rounded);
  switch (type) {
    case RegisterType::kInt16:
    case RegisterType::kUint16: out[0] = static_cast<std::uint16_t>(integer & 0xFFFF); return true;
    default: put_words(static_cast<std::uint32_t>(integer & 0xFFFFFFFF), order, out); return true;
  }
}

double decode_register_value(const std::uint16_t* registers, RegisterType type, WordOrder order) {
  switch (type) {
    case RegisterType::kInt16: return static_cast<std::int16_t>(registers[0]);
    case RegisterType::kUint16: return registers[0];
    case RegisterType::kInt32: return static_cast<std::int32_t>(get_words(registers, order));
    case RegisterType::kUint32: return get_words(registers, order);
    case RegisterType::kFloat32: {
      const std::uint32_t bits = get_words(registers, order);
      float f = 0.0f;
      std::memcpy(&f, &bits, sizeof f);
      return f;
    }
  }
  return 0.0;
}

void check_modbus_limits(const ModbusJointConfig& joint, const JointLimits& limits,
                         const std::string& where) {
  for (const double bound : {limits.lower, limits.upper}) {
    const double counts = joint.to_counts(bound);
    std::uint16_t scratch[2];
    if (!encode_register_value(counts, joint.goal.type, joint.goal.word_order, scratch)) {
      throw InputError(where, "limit " + format_number(bound) + " rad is " + format_number(counts) +
                                  " counts, beyond what the " + to_string(joint.goal.type) +
                                  " goal register holds");
    }
  }
}

ModbusHardware::ModbusHardware(std::vector<std::string> names, ModbusConfig config)
    : HardwareInterface(std::move(names)), config_(std::move(config)) {
  const std::string where = describe();
  if (config_.joints.size() != joint_count()) {
    throw InputError(where, "got register maps for " + std::to_string(config_.joints.size()) +
                                " joints, expected " + std::to_string(joint_count()));
  }
  for (std::size_t j = 0; j < joint_count(); ++j) {
    const ModbusJointConfig& m = config_.joints[j];
    const std::string joint = where + ": joint '" + joint_names()[j] + "'";
    if (m.slave < 0 || m.slave > 247) throw InputError(joint, "slave id must be in [0, 247]");
    if (!(m.scale != 0.0) || !std::isfinite(m.scale))
      throw InputError(joint, "scale must be a finite number other than 0");
    if (m.direction != 1 && m.direction != -1) throw InputError(joint, "direction must be 1 or -1");
    if (m.goal.table != RegisterTable::kHolding)
      throw InputError(joint, "goal must be a holding register");
    for (const ModbusRegister* r : {&m.goal, &m.present}) {
      if (r->address < 0 || r->address + register_count(r->type) > 65536) {
        throw InputError(joint, "register address must be in [0, 65535]");
      }
    }
  }
  if (config_.retries < 0) throw InputError(where, "retries must be >= 0");
  if (!(config_.response_timeout_s > 0.0))
    throw InputError(where, "response_timeout_s must be > 0");
  read_blocks_ = make_blocks(joint_names(), config_.joints, false);
  write_blocks_ = make_blocks(joint_names(), config_.joints, true);
  counts_.resize(joint_count());
}

ModbusHardware::~ModbusHardware() {
  if (ctx_ != nullptr) {
    modbus_close(ctx_);
    modbus_free(ctx_);
  }
}

std::string ModbusHardware::describe() const {
  if (config_.transport == ModbusTransport::kTcp) {
    return "modbus tcp " + config_.host + ":" + std::to_string(config_.port);
  }
  return "modbus rtu " + config_.device;
}

std::vector<ModbusHardware::Block> ModbusHardware::make_blocks(
    const std::vector<std::string>& names, const std::vector<ModbusJointConfig>& joints,
    bool goal) {
  struct Entry {
    std::size_t joint;
    int slave, address, count;
    RegisterTable table;
  };
  std::vector<Entry> entries;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const ModbusRegister& r = goal ? joints[j].goal : joints[j].present;
    entries.push_back({j, joints[j].slave, r.address, register_count(r.type), r.table});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.slave, a.table, a.address) < std::tie(b.slave, b.table, b.address);
  });
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    if (i > 0) {
      const Entry& p = entries[i - 1];
      if (p.slave == e.slave && p.table == e.table && e.address < p.address + p.count) {
        throw InputError("modbus", std::string("joints '") + names[p.joint] + "' and '" +
                                       names[e.joint] + "' share " + (goal ? "goal" : "present") +
                                       " register " + std::to_string(e.address) + " of slave " +
                                       std::to_string(e.slave));
      }
    }
    Block* block = blocks.empty() ? nullptr : &blocks.back();
    const bool extends = block != nullptr && block->slave == e.slave && block->table == e.table &&
                         block->address + block->count == e.address &&
                         block->count + e.count <= kMaxBlockRegisters;
    if (!extends) {
      blocks.push_back(Block{e.slave, e.address, 0, e.table, {}, {}});
      block = &blocks.back();
    }
    block->joints.emplace_back(e.joint, e.address - block->address);
    block->count = e.address + e.count - block->address;
  }
  for (Block& b : blocks) {
    std::string joint_list;
    for (const auto& [j, offset] : b.joints)
      joint_list += (joint_list.empty() ? "'" : ", '") + names[j] + "'";
    b.what = "slave " + std::to_string(b.slave) + ", " +
             (b.table == RegisterTable::kHolding ? "holding" : "input") + " register" +
             (b.count > 1
                  ? "s " + std::to_string(b.address) + "-" + std::to_string(b.address + b.count - 1)
                  : " " + std::to_string(b.address)) +
             " (joint" + (b.joints.size() > 1 ? "s " : " ") + joint_list + ")";
  }
  return blocks;
}

HardwareResult ModbusHardware::request_failed(int error, const std::string& what,
                                              const char* action) const {
  return HardwareResult::failure(describe() + ": " + what + ": " + action + " failed after " +
                                 std::to_string(config_.retries + 1) + " attempt" +
                                 (config_.retries > 0 ? "s" : "") + ": " + modbus_strerror(error));
}

bool ModbusHardware::renew_link(int error) {
  if (config_.transport == ModbusTransport::kRtu) {
    // RTU replies carry no transaction id: a reply that comes after the timeout would be read
    // as the answer to the retry, and every later request would read the one before it. So the
    // line must fall quiet for a whole response timeout (what arrives meanwhile is dropped)
    // before anything is sent again; kMaxQuietWaits bounds the wait on a line that never does.
    constexpr int kMaxQuietWaits = 4;
    const int fd = modbus_get_socket(ctx_);
    const int timeout_ms = static_cast<int>(std::ceil(config_.response_timeout_s * 1000.0));
    long dropped = 0;
    for (int wait = 0; wait < kMaxQuietWaits && fd >= 0; ++wait) {
      pollfd line{fd, POLLIN, 0};
      if (::poll(&line, 1, timeout_ms) <= 0) break;  // quiet (an error shows on the retry)
      std::array<char, 256> bytes{};
      const ssize_t n = ::read(fd, bytes.data(), bytes.size());
      if (n <= 0) break;
      dropped += n;
    }
    dropped += std::max(0, modbus_flush(ctx_));
    notice(describe() + ": waited for the line to fall quiet (dropped " + std::to_string(dropped) +
           " stale bytes) after: " + modbus_strerror(error));
    connected_ = true;
    return true;
  }
  // TCP: a fresh connection, so that a late or garbled reply stays with the old one. After
  // reconnects that failed in a row, back off (20 ms doubling to 320 ms, +-25% jitter so that
  // several clients of one drive do not retry in step).
  if (failed_reconnects_ > 0) {
    const double backoff_s = 0.02 * std::pow(2.0, std::min(failed_reconnects_ - 1, 4));
    std::uniform_real_distribution<double> jitter(0.75, 1.25);
    std::this_thread::sleep_for(std::chrono::duration<double>(backoff_s * jitter(jitter_)));
  }
  modbus_close(ctx_);
  connected_ = modbus_connect(ctx_) == 0;
  failed_reconnects_ = connected_ ? 0 : failed_reconnects_ + 1;
  if (connected_) {
    notice(describe() + ": reconnected after: " + modbus_strerror(error));
  } else {
    notice(describe() + ": could not reconnect after: " + std::string(modbus_strerror(error)) +
           " (" + modbus_strerror(errno) + ")");
  }
  return connected_;
}

template <typename Request>
int ModbusHardware::transact(Request&& request) {
  int error = 0;
  for (int attempt = 0; attempt <= config_.retries; ++attempt) {
    if (!connected_ && !renew_link(error != 0 ? error : ENOTCONN)) {
      error = errno != 0 ? errno : ENOTCONN;
      continue;
    }
    errno = 0;
    if (request()) return 0;
    error = errno != 0 ? errno : EMBBADDATA;
    // After anything but an exception reply the stream may be out of step: renew it before
    // the next attempt and, after the last one, before whatever comes next (the disable
    // sequence of a fault goes out on a fresh connection).
    if (!is_exception_reply(error)) connected_ = false;
  }
  return error;
}

HardwareResult ModbusHardware::read_block(const Block& block, std::uint16_t* out) {
  const int error = transact([&] {
    modbus_set_slave(ctx_, block.slave);
    const int rc = block.table == RegisterTable::kHolding
                       ? modbus_read_registers(ctx_, block.address, block.count, out)
                       : modbus_read_input_registers(ctx_, block.address, block.count, out);
    return rc == block.count;
  });
  return error == 0 ? HardwareResult::success() : request_failed(error, block.what, "read");
}

HardwareResult ModbusHardware::write_block(const Block& block, const std::uint16_t* values) {
  const int error = transact([&] {
    modbus_set_slave(ctx_, block.slave);
    return modbus_write_registers(ctx_, block.address, block.count, values) == block.count;
  });
  return error == 0 ? HardwareResult::success() : request_failed(error, block.what, "write");
}

HardwareResult ModbusHardware::write_sequence(const std::vector<ModbusRegisterWrite>& sequence,
                                              const char* what) {
  std::string failures;
  for (const ModbusRegisterWrite& w : sequence) {
    const int error = transact([&] {
      modbus_set_slave(ctx_, w.slave);
      return modbus_write_register(ctx_, w.address, w.value) == 1;
    });
    if (error != 0) {
      failures += (failures.empty() ? "" : "; ") +
                  request_failed(error,
                                 "slave " + std::to_string(w.slave) + ", holding register " +
                                     std::to_string(w.address) + " (" + what + ")",
                                 "write")
                      .message;
    }
  }
  return failures.empty() ? HardwareResult::success() : HardwareResult::failure(failures);
}

HardwareResult ModbusHardware::read_present(std::vector<double>& counts) {
  for (const Block& block : read_blocks_) {
    buffer_.resize(static_cast<std::size_t>(block.count));
    if (HardwareResult r = read_block(block, buffer_.data()); !r) return r;
    for (const auto& [j, offset] : block.joints) {
      const ModbusRegister& reg = config_.joints[j].present;
      counts[j] = decode_register_value(buffer_.data() + offset, reg.type, reg.word_order);
    }
  }
  return HardwareResult::success();
}

HardwareResult ModbusHardware::on_configure() {
  ctx_ = config_.transport == ModbusTransport::kTcp
             ? modbus_new_tcp(config_.host.c_str(), config_.port)
             : modbus_new_rtu(config_.device.c_str(), config_.baud, config_.parity,
                              config_.data_bits, config_.stop_bits);
  if (ctx_ == nullptr) {
    return HardwareResult::failure(describe() +
                                   ": cannot create the context: " + modbus_strerror(errno));
  }
  const double whole = std::floor(config_.response_timeout_s);
  modbus_set_response_timeout(
      ctx_, static_cast<std::uint32_t>(whole),
      static_cast<std::uint32_t>((config_.response_timeout_s - whole) * 1e6));
  const auto fail = [&](const std::string& why) {
    const std::string message = describe() + ": " + why + ": " + modbus_strerror(errno);
    modbus_close(ctx_);
    modbus_free(ctx_);
    ctx_ = nullptr;
    return HardwareResult::failure(message);
  };
  if (modbus_connect(ctx_) != 0) return fail("cannot connect");
  connected_ = true;
  if (config_.transport == ModbusTransport::kRtu && config_.rs485 &&
      modbus_rtu_set_serial_mode(ctx_, MODBUS_RTU_RS485) != 0) {
    return fail("cannot switch the port to RS-485 mode");
  }
  if (HardwareResult r = read_present(counts_); !r) {
    modbus_close(ctx_);
    modbus_free(ctx_);
    ctx_ = nullptr;
    return r;
  }
  return HardwareResult::success();
}

HardwareResult ModbusHardware::on_activate() {
  // Goal := present before enabling, so that enabling never moves a joint.
  if (HardwareResult r = read_present(counts_); !r) return r;
  for (const Block& block : write_blocks_) {
    buffer_.assign(static_cast<std::size_t>(block.count), 0);
    for (const auto& [j, offset] : block.joints) {
      const ModbusRegister& reg = config_.joints[j].goal;
      if (!encode_register_value(counts_[j], reg.type, reg.word_order, buffer_.data() + offset)) {
        return HardwareResult::failure(describe() + ": joint '" + joint_names()[j] +
                                       "': present value " + format_number(counts_[j]) +
                                       " does not fit its " + to_string(reg.type) +
                                       " goal register");
      }
    }
    if (HardwareResult r = write_block(block, buffer_.data()); !r) return r;
  }
  HardwareResult enabled = write_sequence(config_.enable_sequence, "enable sequence");
  // A sequence that failed part-way may have enabled some drives: disable them all again.
  if (!enabled) write_sequence(config_.disable_sequence, "disable sequence");
  return enabled;
}

HardwareResult ModbusHardware::on_read(JointState& state) {
  if (HardwareResult r = read_present(counts_); !r) return r;
  for (std::size_t j = 0; j < joint_count(); ++j)
    state.positions[j] = config_.joints[j].to_radians(counts_[j]);
  return HardwareResult::success();
}

HardwareResult ModbusHardware::on_write(const std::vector<double>& positions) {
  // Encode everything first: a command that does not fit writes nothing at all.
  std::vector<std::uint16_t>& all = buffer_;
  std::size_t total = 0;
  for (const Block& block : write_blocks_) total += static_cast<std::size_t>(block.count);
  all.assign(total, 0);
  std::size_t base = 0;
  for (const Block& block : write_blocks_) {
    for (const auto& [j, offset] : block.joints) {
      const ModbusJointConfig& m = config_.joints[j];
      const double counts = m.to_counts(positions[j]);
      if (!encode_register_value(counts, m.goal.type, m.goal.word_order,
                                 all.data() + base + static_cast<std::size_t>(offset))) {
        return HardwareResult::failure(describe() + ": joint '" + joint_names()[j] + "': command " +
                                       format_number(positions[j]) + " rad is " +
                                       format_number(counts) + " counts, beyond its " +
                                       to_string(m.goal.type) + " goal register; nothing written");
      }
    }
    base += static_cast<std::size_t>(block.count);
  }
  base = 0;
  for (const Block& block : write_blocks_) {
    if (HardwareResult r = write_block(block, all.data() + base); !r) return r;
    base += static_cast<std::size_t>(block.count);
  }
  return HardwareResult::success();
}

HardwareResult ModbusHardware::on_deactivate() {
  if (ctx_ == nullptr) return HardwareResult::success();
  return write_sequence(config_.disable_sequence, "disable sequence");
}

}  // namespace jl2p::hw
