// The Modbus backend against real Modbus peers on loopback: libmodbus's own server in a
// thread (TCP, and RTU over a socat pseudo-terminal pair), and Debian's pymodbus server as an
// independent implementation where it is installed.
#include "modbus/modbus_hardware.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <chrono>
#include <memory>

#include <cmath>
#include <functional>
#include <thread>

#include "child_process.hpp"
#include "config_error.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/util/error.hpp"
#include "modbus/modbus_backend.hpp"
#include "modbus_test_server.hpp"
#include "recording_hardware.hpp"
#include "servo_bus/serial_port.hpp"

namespace jl2p::hw {
namespace {

using testing::ChildProcess;
using ::testing::HasSubstr;
using testing::ModbusTestServer;

std::vector<std::uint16_t> encode(double value, RegisterType type, WordOrder order) {
  std::vector<std::uint16_t> out(static_cast<std::size_t>(register_count(type)));
  EXPECT_TRUE(encode_register_value(value, type, order, out.data()));
  return out;
}

TEST(ModbusRegisters, EncodeEveryTypeAndWordOrder) {
  using V = std::vector<std::uint16_t>;
  EXPECT_EQ(encode(-123456, RegisterType::kInt32, WordOrder::kBig), (V{0xFFFE, 0x1DC0}));
  EXPECT_EQ(encode(-123456, RegisterType::kInt32, WordOrder::kLittle), (V{0x1DC0, 0xFFFE}));
  EXPECT_EQ(encode(4000000000.0, RegisterType::kUint32, WordOrder::kBig), (V{0xEE6B, 0x2800}));
  EXPECT_EQ(encode(1.5, RegisterType::kFloat32, WordOrder::kBig), (V{0x3FC0, 0x0000}));
  EXPECT_EQ(encode(1.5, RegisterType::kFloat32, WordOrder::kLittle), (V{0x0000, 0x3FC0}));
  EXPECT_EQ(encode(-2, RegisterType::kInt16, WordOrder::kBig), (V{0xFFFE}));
  EXPECT_EQ(encode(65535, RegisterType::kUint16, WordOrder::kBig), (V{0xFFFF}));
  EXPECT_EQ(encode(2.5, RegisterType::kInt16, WordOrder::kBig), (V{2}));  // nearest, ties to even
  for (const auto type : {RegisterType::kInt16, RegisterType::kUint16, RegisterType::kInt32,
                          RegisterType::kUint32, RegisterType::kFloat32}) {
    for (const auto order : {WordOrder::kBig, WordOrder::kLittle}) {
      const auto words = encode(1234, type, order);
      EXPECT_EQ(decode_register_value(words.data(), type, order), 1234) << to_string(type);
    }
  }
  std::uint16_t scratch[2];
  EXPECT_FALSE(encode_register_value(32768, RegisterType::kInt16, WordOrder::kBig, scratch));
  EXPECT_FALSE(encode_register_value(-1, RegisterType::kUint16, WordOrder::kBig, scratch));
  EXPECT_FALSE(encode_register_value(-1, RegisterType::kUint32, WordOrder::kBig, scratch));
  EXPECT_FALSE(encode_register_value(1e40, RegisterType::kFloat32, WordOrder::kBig, scratch));
  EXPECT_FALSE(encode_register_value(std::nan(""), RegisterType::kInt32, WordOrder::kBig, scratch));
}

// Three joints: a and b on slave 1 with consecutive int32 goals (holding 0-3) and consecutive
// input-register presents (100-103); c on slave 2 with an int16 goal and present, reversed.
ModbusConfig three_joints(ModbusTransport transport, int port_or_baud,
                          const std::string& device = {}) {
  ModbusConfig c;
  c.transport = transport;
  c.port = port_or_baud;
  c.device = device;
  c.baud = transport == ModbusTransport::kRtu ? port_or_baud : c.baud;
  // Generous: the server is a thread, and a loaded CI machine may not run it for a while.
  // Only the tests that expect a timeout wait this long.
  c.response_timeout_s = 0.3;
  c.retries = 1;
  ModbusJointConfig a;
  a.slave = 1;
  a.goal = {0, RegisterType::kInt32, WordOrder::kBig, RegisterTable::kHolding};
  a.present = {100, RegisterType::kInt32, WordOrder::kBig, RegisterTable::kInput};
  a.scale = 10000.0;
  ModbusJointConfig b = a;
  b.goal.address = 2;
  b.present.address = 102;
  b.goal.word_order = b.present.word_order = WordOrder::kLittle;
  ModbusJointConfig cj;
  cj.slave = 2;
  cj.goal = {10, RegisterType::kInt16, WordOrder::kBig, RegisterTable::kHolding};
  cj.present = {20, RegisterType::kInt16, WordOrder::kBig, RegisterTable::kHolding};
  cj.scale = 1000.0;
  cj.offset = 500.0;
  cj.direction = -1;
  c.joints = {a, b, cj};
  c.enable_sequence = {{1, 50, 1}, {2, 50, 0x0F}};
  c.disable_sequence = {{1, 50, 0}, {2, 50, 0}};
  return c;
}

void make_drive(ModbusTestServer& server, bool two_units = true) {
  server.mirror(1, 0, 100, 4, RegisterTable::kInput);
  if (two_units) server.mirror(2, 10, 20, 1, RegisterTable::kHolding);
}

TEST(ModbusHardware, GroupsConsecutiveRegistersIntoOneRequest) {
  ModbusHardware hw({"a", "b", "c"}, three_joints(ModbusTransport::kTcp, 1502));
  EXPECT_EQ(hw.write_request_count(), 2u);  // slave 1 holding 0-3, slave 2 holding 10
  EXPECT_EQ(hw.read_request_count(), 2u);   // slave 1 input 100-103, slave 2 holding 20
  ModbusConfig gap = three_joints(ModbusTransport::kTcp, 1502);
  gap.joints[1].goal.address = 3;  // not adjacent to 0-1 any more
  EXPECT_EQ(ModbusHardware({"a", "b", "c"}, gap).write_request_count(), 3u);
  ModbusConfig overlap = three_joints(ModbusTransport::kTcp, 1502);
  overlap.joints[1].goal.address = 1;
  EXPECT_THROW(ModbusHardware({"a", "b", "c"}, overlap), InputError);
}

TEST(ModbusHardware, DrivesOverTcp) {
  ModbusTestServer server({1, 2});
  make_drive(server);
  // The drives stand at a = 0.1 rad, b = -0.2 rad, c = 0.3 rad.
  for (const auto& [address, words] :
       {std::pair{100, encode(1000, RegisterType::kInt32, WordOrder::kBig)},
        std::pair{102, encode(-2000, RegisterType::kInt32, WordOrder::kLittle)}}) {
    server.set_register(1, RegisterTable::kInput, address, words[0]);
    server.set_register(1, RegisterTable::kInput, address + 1, words[1]);
  }
  server.set_register(2, RegisterTable::kHolding, 20, static_cast<std::uint16_t>(500 - 300));
  ModbusHardware hw({"a", "b", "c"}, three_joints(ModbusTransport::kTcp, server.port()));
  EXPECT_EQ(hw.describe(), "modbus tcp 127.0.0.1:" + std::to_string(server.port()));
  ASSERT_TRUE(hw.configure());
  JointState state;
  ASSERT_TRUE(hw.read(state));
  EXPECT_NEAR(state.positions[0], 0.1, 1e-12);
  EXPECT_NEAR(state.positions[1], -0.2, 1e-12);
  EXPECT_NEAR(state.positions[2], 0.3, 1e-12);
  EXPECT_TRUE(state.velocities.empty());

  const int writes_before = server.requests(16);
  ASSERT_TRUE(hw.activate());
  // Goals := presents before the enable sequence.
  EXPECT_EQ(server.get_register(1, RegisterTable::kHolding, 1), 1000);
  EXPECT_EQ(server.get_register(2, RegisterTable::kHolding, 10), 200);
  EXPECT_EQ(server.get_register(1, RegisterTable::kHolding, 50), 1);
  EXPECT_EQ(server.get_register(2, RegisterTable::kHolding, 50), 0x0F);
  EXPECT_EQ(server.requests(16) - writes_before, 2);  // one request per block

  ASSERT_TRUE(hw.write({0.25, -0.5, -0.1}));
  EXPECT_EQ(server.requests(16) - writes_before, 4);
  EXPECT_EQ(server.get_register(2, RegisterTable::kHolding, 10), 600);  // 500 - (-0.1 * 1000)
  ASSERT_TRUE(hw.read(state));
  EXPECT_NEAR(state.positions[0], 0.25, 1e-12);
  EXPECT_NEAR(state.positions[1], -0.5, 1e-12);
  EXPECT_NEAR(state.positions[2], -0.1, 1e-12);

  ASSERT_TRUE(hw.deactivate());
  EXPECT_EQ(server.get_register(1, RegisterTable::kHolding, 50), 0);
  EXPECT_EQ(server.get_register(2, RegisterTable::kHolding, 50), 0);
}

TEST(ModbusHardware, AnExceptionNamesTheSlaveRegistersAndJoints) {
  ModbusTestServer server({1, 2});
  server.fail_address(1, 101);
  ModbusHardware hw({"a", "b", "c"}, three_joints(ModbusTransport::kTcp, server.port()));
  const HardwareResult r = hw.configure();
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("slave 1, input registers 100-103 (joints 'a', 'b'): read "
                                   "failed after 2 attempts: Illegal data address"));
}

TEST(ModbusHardware, TimeoutsAreRetriedThenReported) {
  ModbusTestServer server({1, 2});
  ModbusHardware hw({"a", "b", "c"}, three_joints(ModbusTransport::kTcp, server.port()));
  ASSERT_TRUE(hw.configure());
  JointState state;
  server.ignore_requests(1);  // one lost request: the retry answers
  EXPECT_TRUE(hw.read(state));
  server.ignore_requests(100);
  const HardwareResult r = hw.read(state);
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message,
              HasSubstr("slave 1, input registers 100-103 (joints 'a', 'b'): read failed "
                        "after 2 attempts: Connection timed out"));
}

TEST(ModbusHardware, ASilentSlaveAndARefusedConnectionAreReported) {
  ModbusTestServer server({1});  // slave 2 is not on the line
  ModbusHardware hw({"a", "b", "c"}, three_joints(ModbusTransport::kTcp, server.port()));
  const HardwareResult r = hw.configure();
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("slave 2, holding register 20 (joint 'c'): read failed"));
  EXPECT_EQ(hw.state(), LifecycleState::kUnconfigured);

  int closed_port = 0;
  {
    ModbusTestServer gone({1});
    closed_port = gone.port();
  }
  ModbusHardware nowhere({"a", "b", "c"}, three_joints(ModbusTransport::kTcp, closed_port));
  EXPECT_THAT(nowhere.configure().message, HasSubstr("cannot connect: Connection refused"));
}

// A drive that went away: each reconnect that fails waits longer before the next (20, 40, 80 ms,
// +-25%), instead of hammering the port once per retry.
TEST(ModbusHardware, ReconnectsThatFailInARowBackOff) {
  auto server = std::make_unique<ModbusTestServer>(std::vector<int>{1, 2});
  make_drive(*server);
  ModbusConfig config = three_joints(ModbusTransport::kTcp, server->port());
  config.retries = 4;
  ModbusHardware hw({"a", "b", "c"}, config);
  ASSERT_TRUE(hw.configure());
  server.reset();  // the port now refuses
  const auto started = std::chrono::steady_clock::now();
  JointState state;
  EXPECT_FALSE(hw.read(state));
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  int refused = 0;
  for (const std::string& notice : hw.take_notices())
    refused += notice.find("could not reconnect") != std::string::npos ? 1 : 0;
  EXPECT_EQ(refused, 4);  // attempts 2 to 5, after the one that found the drive gone
  EXPECT_GE(elapsed, 0.75 * (0.02 + 0.04 + 0.08));
}

TEST(ModbusHardware, ACommandBeyondTheRegisterTypeWritesNothing) {
  ModbusTestServer server({1, 2});
  ModbusHardware hw({"a", "b", "c"}, three_joints(ModbusTransport::kTcp, server.port()));
  ASSERT_TRUE(hw.configure());
  ASSERT_TRUE(hw.activate());
  const int before = server.requests(16);
  const HardwareResult r = hw.write({0.0, 0.0, -40.0});  // 40500 counts > int16
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("joint 'c': command -40 rad is 40500 counts, beyond its int16 "
                                   "goal register; nothing written"));
  EXPECT_EQ(server.requests(16), before);
}

TEST(ModbusHardware, TheExecutorStopsWhenTheDriveStopsAnswering) {
  ModbusTestServer server({1, 2});
  make_drive(server);
  ModbusConfig config_no_retry = three_joints(ModbusTransport::kTcp, server.port());
  config_no_retry.retries = 0;
  ModbusHardware hw({"a", "b", "c"}, config_no_retry);
  testing::RecordingHardware recorder(hw);
  ASSERT_TRUE(recorder.configure());
  recorder.after_write = [&](std::size_t writes) {
    if (writes == 10) server.ignore_requests(1000);
  };
  ManualClock clock;
  ExecutorConfig config;
  config.rate_hz = 100;
  config.max_attempts = 2;
  config.allow_limiting = true;  // the drive's joints start away from the trajectory
  const JointLimits limits{-1.0, 1.0, 2.0, 20.0};
  TrajectoryExecutor executor(recorder, {limits, limits, limits}, config, clock);
  JointTrajectory t;
  t.joint_names = {"a", "c"};
  t.times_s = {0.0, 1.0};
  t.positions.resize(2, 2);
  t.positions << 0.0, 0.0, 0.5, 0.5;
  const ExecutionReport r = executor.run(t);
  EXPECT_EQ(r.outcome, ExecutionOutcome::kBusFault);
  EXPECT_THAT(r.message, HasSubstr("read failed: modbus tcp 127.0.0.1"));
  EXPECT_THAT(r.message, HasSubstr("Connection timed out"));
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
  EXPECT_EQ(r.log.rows(), 10u);
  // The last goal the drive got is the last command the executor wrote.
  EXPECT_EQ(server.get_register(2, RegisterTable::kHolding, 10),
            static_cast<std::uint16_t>(std::lround(500 - 1000 * recorder.writes.back()[2])));
}

// A run on drives that misbehave once, after the executor's 20th write: torque off at the end
// (stop_mode), so the disable sequence is written whatever happens.
struct MisbehavingDriveRun {
  ExecutionReport report;
  bool disabled = false;  // both slaves' enable registers read 0 afterwards

  bool noticed(const std::string& what) const {
    for (const ExecutionEvent& e : report.events) {
      if (e.message.find(what) != std::string::npos) return true;
    }
    return false;
  }
};

MisbehavingDriveRun run_on_misbehaving_drive(
    const std::function<void(ModbusTestServer&)>& misbehave) {
  ModbusTestServer server({1, 2});
  make_drive(server);
  ModbusHardware hw({"a", "b", "c"}, three_joints(ModbusTransport::kTcp, server.port()));
  testing::RecordingHardware recorder(hw);
  EXPECT_TRUE(recorder.configure());
  recorder.after_write = [&](std::size_t writes) {
    if (writes == 20) misbehave(server);
  };
  ManualClock clock;
  ExecutorConfig config;
  config.rate_hz = 100;
  config.stop_mode = StopMode::kTorqueOff;
  const JointLimits limits{-1.0, 1.0, 2.0, 20.0};
  TrajectoryExecutor executor(recorder, {limits, limits, limits}, config, clock);
  JointTrajectory t;  // a from 0 to 0.3 rad, c from where it stands (0.5 rad) to 0.2 rad
  t.joint_names = {"a", "c"};
  t.times_s = {0.0, 1.0};
  t.positions.resize(2, 2);
  t.positions << 0.0, 0.5, 0.3, 0.2;
  MisbehavingDriveRun run;
  run.report = executor.run(t);
  run.disabled = server.get_register(1, RegisterTable::kHolding, 50) == 0 &&
                 server.get_register(2, RegisterTable::kHolding, 50) == 0;
  return run;
}

TEST(ModbusHardware, ARunRecoversFromAConnectionTheDriveClosed) {
  const auto run =
      run_on_misbehaving_drive([](ModbusTestServer& s) { s.close_connection_after(1); });
  EXPECT_TRUE(run.report.completed()) << run.report.message;
  EXPECT_TRUE(run.noticed(": reconnected after: ")) << run.report.message;
  EXPECT_TRUE(run.disabled);
}

// One reply 0.45 s late (the client waits 0.3 s): the stale reply must not desynchronise the
// stream for the rest of the run.
TEST(ModbusHardware, ARunRecoversFromALateReply) {
  const auto run = run_on_misbehaving_drive([](ModbusTestServer& s) { s.delay_next_reply(0.45); });
  EXPECT_TRUE(run.report.completed()) << run.report.message;
  EXPECT_TRUE(run.noticed(": reconnected after: Connection timed out")) << run.report.message;
  EXPECT_TRUE(run.disabled);
}

TEST(ModbusHardware, ARunRecoversFromAGarbledReply) {
  const auto run = run_on_misbehaving_drive([](ModbusTestServer& s) { s.garble_next_reply(); });
  EXPECT_TRUE(run.report.completed()) << run.report.message;
  EXPECT_TRUE(run.noticed(": reconnected after: ")) << run.report.message;
  EXPECT_TRUE(run.disabled);
}

// Goal writes refused from then on (reads still answered): the run stops with a bus fault, and
// the disable sequence still reaches both drives.
TEST(ModbusHardware, ADriveRefusingWritesStopsTheRunAndIsDisabled) {
  const auto run = run_on_misbehaving_drive([](ModbusTestServer& s) { s.fail_address(1, 0); });
  EXPECT_EQ(run.report.outcome, ExecutionOutcome::kBusFault);
  EXPECT_THAT(run.report.message, HasSubstr("write failed: modbus tcp 127.0.0.1"));
  EXPECT_THAT(run.report.message, HasSubstr("Illegal data address"));
  EXPECT_EQ(run.report.final_state, LifecycleState::kInactive);
  EXPECT_TRUE(run.noticed("hardware deactivated (torque off)"));
  EXPECT_TRUE(run.disabled);
}

TEST(ModbusConfig, LoadsFromYamlAndChecksLimitsAgainstTheRegisterType) {
  const HardwareConfig c = testing::parse_config(R"(
backend: modbus
modbus:
  transport: rtu
  device: /dev/ttyUSB1
  baud: 57600
  parity: even
  stop_bits: 2
  rs485: true
  response_timeout_s: 0.1
  retries: 3
  enable_sequence: [{slave: 4, address: 7, value: 1}]
joints:
  - name: a
    slave: 4
    goal: {address: 10, type: float32, word_order: little}
    present: {address: 12, type: float32, word_order: little, table: input}
    scale: 57.29577951308232
    limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}
)",
                                                 "drive.yaml");
  const ModbusConfig& drives = modbus_config(c);
  EXPECT_EQ(drives.transport, ModbusTransport::kRtu);
  EXPECT_EQ(drives.parity, 'E');
  EXPECT_EQ(drives.stop_bits, 2);
  EXPECT_TRUE(drives.rs485);
  EXPECT_EQ(drives.retries, 3);
  EXPECT_EQ(drives.enable_sequence[0].address, 7);
  EXPECT_EQ(drives.joints[0].goal.type, RegisterType::kFloat32);
  EXPECT_EQ(drives.joints[0].present.table, RegisterTable::kInput);
  ManualClock clock;
  EXPECT_EQ(make_hardware(c, clock, false)->describe(), "modbus rtu /dev/ttyUSB1");

  const auto error = [](const std::string& text) {
    return testing::config_error(text, "drive.yaml");
  };
  const std::string head =
      "backend: modbus\nmodbus: {transport: tcp, host: 10.0.0.2, port: 502}\njoints:\n";
  EXPECT_THAT(
      error(head +
            "  - {name: a, slave: 1, goal: {address: 0, type: int16}, present: {address: 1, type: "
            "int16},\n"
            "     scale: 100000, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n"),
      HasSubstr("joints[0].limits: joint 'a': limit -1 rad is -1e+05 counts, beyond what the int16 "
                "goal register holds"));
  EXPECT_THAT(
      error(head +
            "  - {name: a, slave: 1, goal: {address: 0, type: int64}, present: {address: 1},\n"
            "     limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n"),
      HasSubstr("joints[0].goal.type: unknown register type 'int64'"));
  EXPECT_THAT(error(head + "  - {name: a, slave: 1, goal: {address: 0}, present: {address: 10}, "
                           "limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n"
                           "  - {name: b, slave: 1, goal: {address: 1}, present: {address: 12}, "
                           "limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n"),
              HasSubstr("modbus: modbus: joints 'a' and 'b' share goal register 1 of slave 1"));
  EXPECT_THAT(
      error("backend: modbus\nmodbus: {transport: udp}\njoints: [{name: a, limits: {lower: -1, "
            "upper: 1, velocity: 1, acceleration: 5}}]\n"),
      HasSubstr("modbus.transport: unknown transport 'udp'"));
}

// ---- RTU over a socat pseudo-terminal pair ----

struct PtyPair {
  std::optional<ChildProcess> socat;
  std::string a, b;
};

// socat -d -d prints "... N PTY is /dev/pts/N" for each end once it is open.
std::optional<PtyPair> start_socat() {
  PtyPair pair{
      ChildProcess::start({"socat", "-d", "-d", "pty,raw,echo=0", "pty,raw,echo=0"}, 2), {}, {}};
  if (!pair.socat) return std::nullopt;
  std::vector<std::string> ends;
  while (ends.size() < 2) {
    const auto line = pair.socat->read_line(5.0);
    if (!line) return std::nullopt;
    const auto at = line->find("PTY is ");
    if (at != std::string::npos) ends.push_back(line->substr(at + 7));
  }
  pair.a = ends[0];
  pair.b = ends[1];
  return pair;
}

ModbusConfig rtu_config(const std::string& device) {
  ModbusConfig c = three_joints(ModbusTransport::kRtu, 115200, device);
  c.joints.pop_back();  // one slave on this line
  c.enable_sequence = {{1, 50, 1}};
  c.disable_sequence = {{1, 50, 0}};
  c.response_timeout_s = 0.5;
  return c;
}

TEST(ModbusHardware, DrivesOverRtuOnASocatPtyPair) {
  auto pty = start_socat();
  if (!pty) GTEST_SKIP() << "socat not found or did not open a pty pair";
  ModbusTestServer server(pty->b, 115200, 1);
  make_drive(server, false);
  ModbusHardware hw({"a", "b"}, rtu_config(pty->a));
  EXPECT_EQ(hw.describe(), "modbus rtu " + pty->a);
  ASSERT_TRUE(hw.configure()) << hw.describe();
  ASSERT_TRUE(hw.activate());
  EXPECT_EQ(server.get_register(1, RegisterTable::kHolding, 50), 1);
  ASSERT_TRUE(hw.write({0.125, -0.75}));
  JointState state;
  ASSERT_TRUE(hw.read(state));
  EXPECT_NEAR(state.positions[0], 0.125, 1e-12);
  EXPECT_NEAR(state.positions[1], -0.75, 1e-12);
  ASSERT_TRUE(hw.deactivate());
  EXPECT_EQ(server.get_register(1, RegisterTable::kHolding, 50), 0);
}

TEST(ModbusHardware, AnRtuReplyWithABadCrcIsReported) {
  auto pty = start_socat();
  if (!pty) GTEST_SKIP() << "socat not found or did not open a pty pair";
  // A drive that answers every read of holding register 20 with a frame whose CRC is wrong.
  SerialPort drive(pty->b, 115200);
  std::thread answerer([&] {
    for (int request = 0; request < 2; ++request) {
      Bytes frame;
      while (frame.size() < 8) {
        const std::size_t before = frame.size();
        if (!drive.read_some(frame, 2.0) || frame.size() == before) return;
      }
      const Bytes reply = {0x02, 0x03, 0x02, 0x00, 0x2A, 0x12, 0x34};  // CRC should be 0x7C 0x5B
      drive.write_all(reply, 1.0);
    }
  });
  ModbusConfig c = three_joints(ModbusTransport::kRtu, 115200, pty->a);
  c.joints.erase(c.joints.begin(), c.joints.begin() + 2);  // only c: slave 2, holding 20
  c.response_timeout_s = 0.5;
  ModbusHardware hw({"c"}, c);
  const HardwareResult r = hw.configure();
  answerer.join();
  EXPECT_FALSE(r);
  EXPECT_THAT(
      r.message,
      HasSubstr(
          "slave 2, holding register 20 (joint 'c'): read failed after 2 attempts: Invalid CRC"));
}

// RTU has no transaction id: a reply that comes after the timeout looks like the reply to the
// retry. The client must wait for the line to fall quiet before it retries, or every later
// request would read the answer to the one before it (here: a read after a write would see the
// old positions).
TEST(ModbusHardware, AnRtuReplyAfterTheTimeoutIsNeverTakenForTheNextOne) {
  auto pty = start_socat();
  if (!pty) GTEST_SKIP() << "socat not found or did not open a pty pair";
  ModbusTestServer server(pty->b, 115200, 1);
  make_drive(server, false);
  ModbusConfig c = rtu_config(pty->a);
  c.response_timeout_s = 0.3;
  ModbusHardware hw({"a", "b"}, c);
  ASSERT_TRUE(hw.configure()) << hw.describe();
  ASSERT_TRUE(hw.activate());
  ASSERT_TRUE(hw.write({0.125, -0.75}));
  server.delay_next_reply(0.45);  // the next read's reply comes 0.15 s after the timeout
  JointState state;
  ASSERT_TRUE(hw.read(state));  // the retry
  EXPECT_NEAR(state.positions[0], 0.125, 1e-12);
  // The drive moves by itself (joint a's present register, int32 high word first, 10^4 counts
  // per rad): the next read must see it, not the answer left over from the retry.
  server.set_register(1, RegisterTable::kInput, 100, 0);
  server.set_register(1, RegisterTable::kInput, 101, 5000);
  ASSERT_TRUE(hw.read(state));
  EXPECT_NEAR(state.positions[0], 0.5, 1e-12) << "a reply behind";
  for (const double goal : {0.25, -0.5, 0.375}) {
    ASSERT_TRUE(hw.write({goal, goal / 2}));
    ASSERT_TRUE(hw.read(state));
    EXPECT_NEAR(state.positions[0], goal, 1e-12) << "a reply behind";
    EXPECT_NEAR(state.positions[1], goal / 2, 1e-12) << "a reply behind";
  }
  bool waited = false;
  for (const std::string& notice : hw.take_notices())
    waited = waited || notice.find("waited for the line to fall quiet") != std::string::npos;
  EXPECT_TRUE(waited);
  ASSERT_TRUE(hw.deactivate());
}

// ---- pymodbus, an independent implementation of the protocol ----

TEST(ModbusHardware, InteroperatesWithPymodbus) {
  const std::string script = std::string(JL2P_HW_TEST_DIR) + "/pymodbus_drive.py";
  auto peer = ChildProcess::start({"/usr/bin/python3", script}, 1);
  std::optional<std::string> port_line;
  if (peer) port_line = peer->read_line(20.0);
  if (!port_line || port_line->empty()) {
    GTEST_SKIP() << "the pymodbus server did not start (python3-pymodbus not installed?)";
  }
  ModbusConfig c;
  c.transport = ModbusTransport::kTcp;
  c.port = std::stoi(*port_line);
  c.response_timeout_s = 0.5;
  ModbusJointConfig a;  // int32, big word order, read and written at holding 20
  a.slave = 1;
  a.goal = {20, RegisterType::kInt32, WordOrder::kBig, RegisterTable::kHolding};
  a.present = a.goal;
  a.scale = 1000.0;
  ModbusJointConfig b;  // float32, little word order, at holding 30
  b.slave = 1;
  b.goal = {30, RegisterType::kFloat32, WordOrder::kLittle, RegisterTable::kHolding};
  b.present = b.goal;
  b.scale = 1.0;
  ModbusJointConfig d;  // int16 input register 5 of unit 2, goal at holding 5
  d.slave = 2;
  d.goal = {5, RegisterType::kInt16, WordOrder::kBig, RegisterTable::kHolding};
  d.present = {5, RegisterType::kInt16, WordOrder::kBig, RegisterTable::kInput};
  d.scale = 100.0;
  c.joints = {a, b, d};
  ModbusHardware hw({"a", "b", "d"}, c);
  ASSERT_TRUE(hw.configure());
  JointState state;
  ASSERT_TRUE(hw.read(state));
  EXPECT_NEAR(state.positions[0], -123.456, 1e-12);  // packed by Python's struct
  EXPECT_EQ(state.positions[1], 1.5);
  EXPECT_NEAR(state.positions[2], -3.0, 1e-12);
  ASSERT_TRUE(hw.activate());
  ASSERT_TRUE(hw.write({0.5, -2.25, 0.0}));
  ASSERT_TRUE(hw.read(state));
  EXPECT_NEAR(state.positions[0], 0.5, 1e-12);
  EXPECT_EQ(state.positions[1], -2.25);
}

}  // namespace
}  // namespace jl2p::hw
