#include "servo_bus/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "jl2p/util/error.hpp"

namespace jl2p::hw {
namespace {

struct BaudRate {
  int rate;
  speed_t constant;
};
constexpr BaudRate kBaudRates[] = {
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
    {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
    {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
    {3500000, B3500000}, {4000000, B4000000},
};

int timeout_ms(double timeout_s) {
  return timeout_s <= 0.0 ? 0 : static_cast<int>(std::ceil(timeout_s * 1000.0));
}

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

bool is_supported_baud_rate(int baud) {
  for (const auto& b : kBaudRates) {
    if (b.rate == baud) return true;
  }
  return false;
}

SerialPort::SerialPort(std::string device, int baud) : device_(std::move(device)) {
  const BaudRate* rate = nullptr;
  for (const auto& b : kBaudRates) {
    if (b.rate == baud) rate = &b;
  }
  if (rate == nullptr) {
    throw InputError(device_, "unsupported baud rate " + std::to_string(baud) +
                                  " (use a standard rate from 9600 to 4000000)");
  }
  fd_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw RuntimeError(device_, "cannot open the serial port: " + errno_text());
  termios tty{};
  if (tcgetattr(fd_, &tty) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    throw RuntimeError(device_, "not a serial port (tcgetattr: " + why + ")");
  }
  cfmakeraw(&tty);
  tty.c_cflag |= CLOCAL | CREAD;
  tty.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  tty.c_cc[VMIN] = 0;
  tty.c_cc[VTIME] = 0;
  cfsetispeed(&tty, rate->constant);
  cfsetospeed(&tty, rate->constant);
  if (tcsetattr(fd_, TCSANOW, &tty) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    throw RuntimeError(
        device_, "cannot configure the serial port at " + std::to_string(baud) + " baud: " + why);
  }
  ioctl(fd_, TIOCEXCL);  // no second program on the same bus (best effort)
  tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

HardwareResult SerialPort::write_all(std::span<const std::uint8_t> bytes, double timeout_s) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      return HardwareResult::failure(device_ + ": write failed: " + errno_text());
    }
    pollfd p{fd_, POLLOUT, 0};
    const int ready = ::poll(&p, 1, timeout_ms(timeout_s));
    if (ready == 0) return HardwareResult::failure(device_ + ": write timed out");
    if (ready < 0 && errno != EINTR) {
      return HardwareResult::failure(device_ + ": poll failed: " + errno_text());
    }
  }
  return HardwareResult::success();
}

HardwareResult SerialPort::read_some(Bytes& out, double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms(timeout_s));
  if (ready == 0) return HardwareResult::success();
  if (ready < 0) {
    if (errno == EINTR) return HardwareResult::success();
    return HardwareResult::failure(device_ + ": poll failed: " + errno_text());
  }
  std::uint8_t buffer[512];
  const ssize_t n = ::read(fd_, buffer, sizeof buffer);
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return HardwareResult::success();
    return HardwareResult::failure(device_ + ": read failed: " + errno_text());
  }
  if (n == 0 && (p.revents & POLLHUP)) {
    return HardwareResult::failure(device_ + ": the line hung up");
  }
  out.insert(out.end(), buffer, buffer + n);
  return HardwareResult::success();
}

void SerialPort::discard_input() {
  tcflush(fd_, TCIFLUSH);
}

}  // namespace jl2p::hw
