// Drives on Modbus (libmodbus): RTU over a serial line (RS-232 or RS-485) or TCP.
//
// Per joint: slave id, a goal (holding) register and a present register (holding or input),
// each of type int16, uint16 (one register) or int32, uint32, float32 (two registers, word
// order big = high word first "ABCD", or little = low word first "CDAB"), and
//   counts = offset + direction * scale * radians      (scale: counts per radian)
// Registers of one slave at consecutive addresses travel in one request (FC16 write, FC03 /
// FC04 read). configure connects and reads every present register (every slave answers);
// activate writes each goal := its present value, then the enable sequence; deactivate
// writes the disable sequence. A failed request is retried `retries` times; errors name the
// slave, the registers and the joints. After a failure that is not an exception reply (a
// timeout, a dropped connection, a garbled or stale reply), the link is renewed before the
// next request: TCP reconnects (a late reply stays with the old socket; reconnects that fail in
// a row back off, with jitter), RTU waits until the line has been quiet for a whole response
// timeout and flushes it (RTU has no transaction id: a late reply must never be read as the
// answer to the next request); so a retry can succeed, and the disable sequence of a fault
// goes out on a fresh connection. The executor counts these retries against its own
// (attempts_per_call).
// Each renewal is a notice (take_notices) for the execution log.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "jl2p/hw/hardware_interface.hpp"
#include "jl2p/trajectory/joint_limits.hpp"

using modbus_t = struct _modbus;

namespace jl2p::hw {

enum class RegisterType { kInt16, kUint16, kInt32, kUint32, kFloat32 };
enum class WordOrder { kBig, kLittle };
enum class RegisterTable { kHolding, kInput };

RegisterType parse_register_type(const std::string& name);  // std::invalid_argument if unknown
const char* to_string(RegisterType type);
int register_count(RegisterType type);  // 1 or 2
// The range of values a register type holds (float32: +-FLT_MAX).
double register_min(RegisterType type);
double register_max(RegisterType type);
// Encodes/decodes one value (rounded to an integer for the integer types) into 1 or 2
// registers; encode returns false if the value does not fit the type.
bool encode_register_value(double value, RegisterType type, WordOrder order, std::uint16_t* out);
double decode_register_value(const std::uint16_t* registers, RegisterType type, WordOrder order);

struct ModbusRegister {
  int address = 0;  // 0-based protocol address
  RegisterType type = RegisterType::kInt32;
  WordOrder word_order = WordOrder::kBig;
  RegisterTable table = RegisterTable::kHolding;  // goal registers are always holding
};

struct ModbusJointConfig {
  int slave = 1;
  ModbusRegister goal;
  ModbusRegister present;
  double scale = 1000.0;  // counts per radian (per metre for prismatic joints), != 0
  double offset = 0.0;    // counts at 0 rad
  int direction = 1;      // +1 or -1

  double to_counts(double radians) const { return offset + direction * scale * radians; }
  double to_radians(double counts) const { return (counts - offset) / (direction * scale); }
};

struct ModbusRegisterWrite {
  int slave = 1;
  int address = 0;
  std::uint16_t value = 0;
};

enum class ModbusTransport { kTcp, kRtu };

struct ModbusConfig {
  ModbusTransport transport = ModbusTransport::kTcp;
  std::string host = "127.0.0.1";  // tcp
  int port = 502;                  // tcp
  std::string device;              // rtu
  int baud = 115200;               // rtu
  char parity = 'N';               // rtu: 'N', 'E' or 'O'
  int data_bits = 8;               // rtu
  int stop_bits = 1;               // rtu
  bool rs485 = false;              // rtu: switch the port to RS-485 mode (TIOCSRS485)
  double response_timeout_s = 0.05;
  int retries = 1;                                    // extra attempts of a failed request
  std::vector<ModbusRegisterWrite> enable_sequence;   // written in order at activate
  std::vector<ModbusRegisterWrite> disable_sequence;  // written in order at deactivate
  std::vector<ModbusJointConfig> joints;              // one per joint name
};

// InputError unless the joint's limits map to counts its goal register type can hold.
void check_modbus_limits(const ModbusJointConfig& joint, const JointLimits& limits,
                         const std::string& where);

class ModbusHardware final : public HardwareInterface {
 public:
  // InputError on a config that does not fit (sizes, overlapping registers, scale 0, ...).
  ModbusHardware(std::vector<std::string> joint_names, ModbusConfig config);
  ~ModbusHardware() override;
  std::string describe() const override;
  int attempts_per_call() const override { return config_.retries + 1; }

  // One request per block: the number of read/write requests a cycle costs.
  std::size_t read_request_count() const { return read_blocks_.size(); }
  std::size_t write_request_count() const { return write_blocks_.size(); }

 protected:
  HardwareResult on_configure() override;
  HardwareResult on_activate() override;
  HardwareResult on_read(JointState& state) override;
  HardwareResult on_write(const std::vector<double>& positions) override;
  HardwareResult on_deactivate() override;

 private:
  // Consecutive registers of one slave and table, read or written in one request.
  struct Block {
    int slave = 0;
    int address = 0;
    int count = 0;
    RegisterTable table = RegisterTable::kHolding;
    std::vector<std::pair<std::size_t, int>> joints;  // (joint, register offset in block)
    std::string what;  // "slave 2, holding registers 10-13 (joints 'a', 'b')"
  };
  static std::vector<Block> make_blocks(const std::vector<std::string>& names,
                                        const std::vector<ModbusJointConfig>& joints, bool goal);
  HardwareResult read_block(const Block& block, std::uint16_t* out);
  HardwareResult write_block(const Block& block, const std::uint16_t* values);
  HardwareResult write_sequence(const std::vector<ModbusRegisterWrite>& sequence, const char* what);
  HardwareResult request_failed(int error, const std::string& what, const char* action) const;
  // Runs `request` (true on success) up to retries + 1 times, renewing the link as above;
  // returns 0, or the errno of the last failure.
  template <typename Request>
  int transact(Request&& request);
  // Reconnects (TCP) or flushes (RTU) after `error`; false when a reconnect failed.
  bool renew_link(int error);
  HardwareResult read_present(std::vector<double>& counts);

  ModbusConfig config_;
  modbus_t* ctx_ = nullptr;
  bool connected_ = false;     // false after a failure that may have left the stream out of step
  int failed_reconnects_ = 0;  // TCP: in a row, for the backoff before the next one
  std::minstd_rand jitter_{std::random_device{}()};
  std::vector<Block> read_blocks_;
  std::vector<Block> write_blocks_;
  std::vector<std::uint16_t> buffer_;
  std::vector<double> counts_;
};

}  // namespace jl2p::hw
