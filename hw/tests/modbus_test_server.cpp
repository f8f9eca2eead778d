#include "modbus_test_server.hpp"

#include <arpa/inet.h>
#include <modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>

namespace jl2p::hw::testing {

ModbusTestServer::ModbusTestServer(std::vector<int> unit_ids) {
  add_units(unit_ids);
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int yes = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;  // the kernel picks a free port
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(listen_fd_, 4) != 0) {
    throw std::runtime_error("modbus test server: cannot listen on 127.0.0.1");
  }
  socklen_t length = sizeof address;
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  ctx_ = modbus_new_tcp("127.0.0.1", port_);
  stop_fd_ = eventfd(0, EFD_CLOEXEC);
  thread_ = std::thread([this] { serve_tcp(); });
}

ModbusTestServer::ModbusTestServer(const std::string& device, int baud, int unit_id) {
  add_units({unit_id});
  ctx_ = modbus_new_rtu(device.c_str(), baud, 'N', 8, 1);
  if (ctx_ == nullptr || modbus_set_slave(ctx_, unit_id) != 0 || modbus_connect(ctx_) != 0) {
    throw std::runtime_error("modbus test server: cannot open " + device);
  }
  stop_fd_ = eventfd(0, EFD_CLOEXEC);
  thread_ = std::thread([this] { serve_rtu(); });
}

ModbusTestServer::~ModbusTestServer() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(stop_fd_, &one, sizeof one);
  thread_.join();
  modbus_close(ctx_);
  modbus_free(ctx_);
  if (listen_fd_ >= 0) ::close(listen_fd_);
  ::close(stop_fd_);
  for (auto& [id, unit] : units_) modbus_mapping_free(unit.mapping);
}

void ModbusTestServer::add_units(const std::vector<int>& unit_ids) {
  for (int id : unit_ids) units_[id].mapping = modbus_mapping_new(0, 0, 1000, 1000);
}

void ModbusTestServer::set_register(int unit, RegisterTable table, int address,
                                    std::uint16_t value) {
  std::lock_guard lock(mutex_);
  _modbus_mapping_t* m = units_.at(unit).mapping;
  (table == RegisterTable::kHolding ? m->tab_registers : m->tab_input_registers)[address] = value;
}

std::uint16_t ModbusTestServer::get_register(int unit, RegisterTable table, int address) const {
  std::lock_guard lock(mutex_);
  const _modbus_mapping_t* m = units_.at(unit).mapping;
  return (table == RegisterTable::kHolding ? m->tab_registers : m->tab_input_registers)[address];
}

void ModbusTestServer::mirror(int unit, int goal, int present, int count,
                              RegisterTable present_table) {
  std::lock_guard lock(mutex_);
  units_.at(unit).mirrors.push_back({goal, present, count, present_table});
}

void ModbusTestServer::fail_address(int unit, int address) {
  std::lock_guard lock(mutex_);
  units_.at(unit).failing.push_back(address);
}

void ModbusTestServer::ignore_requests(int count) {
  std::lock_guard lock(mutex_);
  ignore_ = count;
}

void ModbusTestServer::delay_next_reply(double seconds) {
  std::lock_guard lock(mutex_);
  delay_s_ = seconds;
}

void ModbusTestServer::garble_next_reply() {
  std::lock_guard lock(mutex_);
  garble_ = true;
}

void ModbusTestServer::close_connection_after(int count) {
  std::lock_guard lock(mutex_);
  close_after_ = count;
}

int ModbusTestServer::requests(int function) const {
  std::lock_guard lock(mutex_);
  const auto it = requests_.find(function);
  return it == requests_.end() ? 0 : it->second;
}

bool ModbusTestServer::wait_readable(int fd) {
  for (;;) {
    pollfd fds[2] = {{fd, POLLIN, 0}, {stop_fd_, POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0) continue;
    if (fds[1].revents & POLLIN) return false;
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) return true;
  }
}

void ModbusTestServer::serve_tcp() {
  std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
  while (wait_readable(listen_fd_)) {
    const int client = modbus_tcp_accept(ctx_, &listen_fd_);
    if (client < 0) continue;
    while (wait_readable(client)) {
      const int length = modbus_receive(ctx_, query);
      if (length < 0) break;  // the client closed the connection
      if (length > 0) handle(query, length);
      const std::lock_guard lock(mutex_);
      if (std::exchange(close_now_, false)) break;
    }
    ::close(client);
  }
}

void ModbusTestServer::serve_rtu() {
  std::uint8_t query[MODBUS_RTU_MAX_ADU_LENGTH];
  while (wait_readable(modbus_get_socket(ctx_))) {
    const int length = modbus_receive(ctx_, query);
    if (length > 0) handle(query, length);
  }
}

void ModbusTestServer::handle(const std::uint8_t* query, int length) {
  const int header = modbus_get_header_length(ctx_);
  double delay_s = 0.0;
  {
    std::lock_guard lock(mutex_);
    ++requests_[query[header]];
    if (ignore_ > 0) {
      --ignore_;
      return;
    }
    if (std::exchange(garble_, false)) {
      // A reply header of another transaction, then junk.
      const std::uint8_t junk[] = {0x13, 0x37, 0x00, 0x00, 0x00, 0x05,
                                   0xEE, 0x03, 0x02, 0xBA, 0xD0};
      [[maybe_unused]] const ssize_t n = ::write(modbus_get_socket(ctx_), junk, sizeof junk);
      return;
    }
    delay_s = std::exchange(delay_s_, 0.0);
    if (close_after_ > 0 && --close_after_ == 0) close_now_ = true;
  }
  if (delay_s > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  std::lock_guard lock(mutex_);
  const int unit_id = query[header - 1];
  const int function = query[header];
  const auto it = units_.find(unit_id);
  if (it == units_.end()) return;  // no such drive on the line: silence
  Unit& unit = it->second;
  const int address = (query[header + 1] << 8) | query[header + 2];
  const int count = function == 0x06 ? 1 : (query[header + 3] << 8) | query[header + 4];
  for (int failing : unit.failing) {
    if (failing >= address && failing < address + count) {
      modbus_reply_exception(ctx_, query, MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
      return;
    }
  }
  modbus_reply(ctx_, query, length, unit.mapping);
  if (function == 0x06 || function == 0x10) {
    for (const Unit::Mirror& m : unit.mirrors) {
      std::uint16_t* to = m.table == RegisterTable::kHolding ? unit.mapping->tab_registers
                                                             : unit.mapping->tab_input_registers;
      std::copy_n(unit.mapping->tab_registers + m.goal, m.count, to + m.present);
    }
  }
}

}  // namespace jl2p::hw::testing
