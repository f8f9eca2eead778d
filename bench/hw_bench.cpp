// Costs on the control loop's hot path: one executor cycle for 20 joints (on the sim, and on a
// do-nothing backend to isolate the executor itself), the Dynamixel and Feetech sync write +
// sync read packets of 20 servos, and Modbus TCP round trips on loopback.
// The real-time figures (achieved rate and deadline misses at 500 Hz for 60 s) come from
// bench/hw_realtime.sh, which runs `jl2p hw run` on the sim.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "jl2p/hw/trajectory_executor.hpp"
#include "modbus/modbus_hardware.hpp"
#include "modbus_test_server.hpp"
#include "servo_bus/dynamixel_protocol.hpp"
#include "servo_bus/feetech_protocol.hpp"
#include "sim/sim_hardware.hpp"

namespace {

using namespace jl2p;
using namespace jl2p::hw;

constexpr int kJoints = 20;

// A backend that reports the last command as the measured position: the executor alone.
class EchoHardware final : public HardwareInterface {
 public:
  explicit EchoHardware(std::vector<std::string> names)
      : HardwareInterface(std::move(names)), position_(joint_count(), 0.0) {}
  std::string describe() const override { return "echo"; }

 protected:
  HardwareResult on_configure() override { return HardwareResult::success(); }
  HardwareResult on_activate() override { return HardwareResult::success(); }
  HardwareResult on_read(JointState& state) override {
    state.positions = position_;
    return HardwareResult::success();
  }
  HardwareResult on_write(const std::vector<double>& positions) override {
    position_ = positions;
    return HardwareResult::success();
  }
  HardwareResult on_deactivate() override { return HardwareResult::success(); }

 private:
  std::vector<double> position_;
};

std::vector<std::string> joint_names() {
  std::vector<std::string> names;
  for (int j = 0; j < kJoints; ++j) names.push_back("joint" + std::to_string(j));
  return names;
}

// 10 s of smooth motion of every joint, sampled at 100 Hz (what retarget writes).
JointTrajectory smooth_trajectory() {
  JointTrajectory t;
  t.joint_names = joint_names();
  const int steps = 1001;
  t.positions.resize(steps, kJoints);
  for (int k = 0; k < steps; ++k) {
    t.times_s.push_back(0.01 * k);
    for (int j = 0; j < kJoints; ++j)
      t.positions(k, j) = 0.5 * std::sin(0.01 * k * (1.0 + 0.1 * j));
  }
  return t;
}

// Per cycle: the spline, the limiter, read + write through the lifecycle checks, tracking
// check, log row. 10 s at 500 Hz = 5001 cycles a run, on a ManualClock (no sleeping).
template <typename MakeHardware>
void run_executor(benchmark::State& state, MakeHardware make) {
  const JointTrajectory trajectory = smooth_trajectory();
  const std::vector<JointLimits> limits(kJoints, JointLimits{-1.0, 1.0, 2.0, 20.0});
  ExecutorConfig config;
  config.rate_hz = 500.0;
  config.allow_limiting = true;  // it starts and ends moving: the limiter works at both ends
  long cycles = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ManualClock clock;
    auto hardware = make(clock);
    hardware->configure();
    TrajectoryExecutor executor(*hardware, limits, config, clock);
    state.ResumeTiming();
    const ExecutionReport report = executor.run(trajectory);
    if (!report.completed()) state.SkipWithError(report.message.c_str());
    cycles += report.cycles;
  }
  // Seconds per cycle (shown with an SI prefix: "5u" is 5 us).
  state.counters["per_cycle"] = benchmark::Counter(
      static_cast<double>(cycles), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
      benchmark::Counter::kIs1000);
  state.SetItemsProcessed(cycles);
}

void BM_ExecutorCycle20JointsOnSim(benchmark::State& state) {
  run_executor(state, [](const Clock& clock) {
    SimConfig sim;
    sim.joints.assign(kJoints, SimJointParams{0.02, 2.0, 0.0});
    return std::make_unique<SimHardware>(joint_names(), sim, clock);
  });
}
BENCHMARK(BM_ExecutorCycle20JointsOnSim)->Unit(benchmark::kMillisecond);

void BM_ExecutorCycle20JointsExecutorOnly(benchmark::State& state) {
  run_executor(state, [](const Clock&) { return std::make_unique<EchoHardware>(joint_names()); });
}
BENCHMARK(BM_ExecutorCycle20JointsExecutorOnly)->Unit(benchmark::kMillisecond);

// One control cycle of a bus servo backend's codec work for 20 servos: encode the sync write
// of 20 goal positions and the sync read request, decode the 20 status packets.
void servo_codec_cycle(benchmark::State& state, const ServoProtocol& protocol, int goal_size,
                       int read_length, bool dynamixel) {
  std::vector<std::uint8_t> ids(kJoints);
  for (int i = 0; i < kJoints; ++i)
    ids[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i + 1);
  // The replies as a servo bus would return them, back to back.
  Bytes replies;
  for (std::uint8_t id : ids) {
    Bytes data(static_cast<std::size_t>(read_length), 0x07);
    Bytes packet;
    if (dynamixel) {
      data.insert(data.begin(), 0x00);  // error byte
      packet = dynamixel::encode_packet(id, dynamixel::kStatus, data);
    } else {
      packet = feetech::encode_packet(id, 0x00, data);
    }
    replies.insert(replies.end(), packet.begin(), packet.end());
  }
  Bytes goals(ids.size() * static_cast<std::size_t>(goal_size));
  std::int64_t checksum = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      protocol.encode_value(2048 + static_cast<std::int64_t>(i), goal_size,
                            goals.data() + i * static_cast<std::size_t>(goal_size));
    }
    const Bytes write = protocol.sync_write(dynamixel ? 116 : 42,
                                            static_cast<std::uint16_t>(goal_size), ids, goals);
    const Bytes read =
        protocol.sync_read(dynamixel ? 128 : 56, static_cast<std::uint16_t>(read_length), ids);
    std::span<const std::uint8_t> rest(replies);
    ServoReply reply;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const DecodeResult d = protocol.decode(rest);
      protocol.to_reply(d.packet, reply);
      checksum += protocol.decode_value(reply.data.data(), goal_size);
      rest = rest.subspan(d.consumed);
    }
    benchmark::DoNotOptimize(write.data());
    benchmark::DoNotOptimize(read.data());
    benchmark::DoNotOptimize(checksum);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DynamixelSyncWriteRead20Servos(benchmark::State& state) {
  const dynamixel::Protocol protocol;
  servo_codec_cycle(state, protocol, 4, 8, true);  // goal 4 bytes; velocity + position 8 bytes
}
BENCHMARK(BM_DynamixelSyncWriteRead20Servos);

void BM_FeetechSyncWriteRead20Servos(benchmark::State& state) {
  const feetech::Protocol protocol(feetech::Series::kSts);
  servo_codec_cycle(state, protocol, 2, 4, false);  // goal 2 bytes; position + speed 4 bytes
}
BENCHMARK(BM_FeetechSyncWriteRead20Servos);

// A read of 4 holding registers (one request and its reply) against libmodbus's server in a
// thread on 127.0.0.1: round trips per second on loopback.
void BM_ModbusTcpRoundTrip(benchmark::State& state) {
  testing::ModbusTestServer server({1});
  ModbusConfig config;
  config.port = server.port();
  config.response_timeout_s = 0.5;
  config.retries = 0;
  ModbusJointConfig a;
  a.goal = {0, RegisterType::kInt32, WordOrder::kBig, RegisterTable::kHolding};
  a.present = {100, RegisterType::kInt32, WordOrder::kBig, RegisterTable::kHolding};
  ModbusJointConfig b = a;
  b.goal.address = 2;
  b.present.address = 102;
  config.joints = {a, b};
  ModbusHardware hardware({"a", "b"}, config);
  if (!hardware.configure()) {
    state.SkipWithError("cannot connect to the loopback server");
    return;
  }
  JointState joints;
  for (auto _ : state) {
    if (!hardware.read(joints)) state.SkipWithError("read failed");
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ModbusTcpRoundTrip)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
