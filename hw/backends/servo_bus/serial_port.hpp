// A serial line (RS-485/TTL adapter, or a pseudo-terminal in tests) through termios: raw
// 8N1, no flow control, non-blocking with poll() timeouts. Baud rates: the standard Linux
// rates from 9600 to 4000000 (57600, 115200, 1000000, 2000000, 3000000, 4000000, ...).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "jl2p/hw/hardware_interface.hpp"
#include "servo_bus/servo_protocol.hpp"

namespace jl2p::hw {

// Whether termios has a constant for `baud` on this system.
bool is_supported_baud_rate(int baud);

class SerialPort {
 public:
  // Opens and configures the line; RuntimeError naming the device and the reason.
  SerialPort(std::string device, int baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  const std::string& device() const { return device_; }
  // Writes every byte, waiting at most `timeout_s` for the line to take them.
  HardwareResult write_all(std::span<const std::uint8_t> bytes, double timeout_s);
  // Appends what arrives to `out`, waiting at most `timeout_s` for the first byte; nothing
  // appended means the time ran out.
  HardwareResult read_some(Bytes& out, double timeout_s);
  // Drops bytes received and not read yet (stale replies after a timeout).
  void discard_input();

 private:
  std::string device_;
  int fd_ = -1;
};

}  // namespace jl2p::hw
