// A Modbus drive simulator on libmodbus's own server API, served by a thread: TCP on a free
// 127.0.0.1 port (several unit ids) or RTU on a serial device (one unit id). After every
// write request it copies configured goal registers into present registers ("the drive is at
// its goal"); on request it misbehaves: exceptions, ignored requests, a late reply, a garbled
// reply, a connection closed under the client.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "modbus/modbus_hardware.hpp"

struct _modbus_mapping_t;

namespace jl2p::hw::testing {

class ModbusTestServer {
 public:
  // TCP on 127.0.0.1 and a port the kernel picks.
  explicit ModbusTestServer(std::vector<int> unit_ids);
  // RTU on `device` (one end of a socat pty pair).
  ModbusTestServer(const std::string& device, int baud, int unit_id);
  ~ModbusTestServer();
  ModbusTestServer(const ModbusTestServer&) = delete;
  ModbusTestServer& operator=(const ModbusTestServer&) = delete;

  int port() const { return port_; }

  void set_register(int unit, RegisterTable table, int address, std::uint16_t value);
  std::uint16_t get_register(int unit, RegisterTable table, int address) const;
  // After each write, `count` holding registers from `goal` are copied to `present`.
  void mirror(int unit, int goal, int present, int count, RegisterTable present_table);
  // Requests touching `address` of `unit` get ILLEGAL DATA ADDRESS.
  void fail_address(int unit, int address);
  // The next `count` requests get no answer (the client times out).
  void ignore_requests(int count);
  // The next reply is sent `seconds` late (the client times out first; the reply then waits on
  // the connection, stale).
  void delay_next_reply(double seconds);
  // The next request is answered with bytes that are not its reply.
  void garble_next_reply();
  // TCP: the connection is closed once the next `count` requests are answered; the server
  // then accepts a new one.
  void close_connection_after(int count);
  // Number of requests seen with this function code (3 read holding, 4 read input,
  // 6 write single, 16 write multiple).
  int requests(int function) const;

 private:
  struct Unit {
    _modbus_mapping_t* mapping = nullptr;
    struct Mirror {
      int goal, present, count;
      RegisterTable table;
    };
    std::vector<Mirror> mirrors;
    std::vector<int> failing;
  };
  void add_units(const std::vector<int>& unit_ids);
  void serve_tcp();
  void serve_rtu();
  // Answers one request of `length` bytes in `query`.
  void handle(const std::uint8_t* query, int length);
  bool wait_readable(int fd);  // false when asked to stop

  modbus_t* ctx_ = nullptr;
  int listen_fd_ = -1;
  int stop_fd_ = -1;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::map<int, Unit> units_;
  int ignore_ = 0;
  double delay_s_ = 0.0;
  bool garble_ = false;
  int close_after_ = 0;
  bool close_now_ = false;
  std::map<int, int> requests_;
  std::thread thread_;
};

}  // namespace jl2p::hw::testing
