// The execution log file (CSV), written as the run goes: a run cut short, even by kill -9,
// leaves a readable log up to its last second.
//
//   # jl2p execution log v2; units: time_s seconds, cmd_*/meas_* radians (metres for prismatic)
//   # backend: sim; rate_hz: 200
//   # event codes: 0 none, 1 start, ...
//   time_s,event,cmd_<joint>...,meas_<joint>...
//   # event: cycle 0 t=0 s start: playing 11 steps over 1 s at 200 Hz
//   0,1,...
//   ...
//   # outcome: completed; cycles: 201; deadline_misses: 0
//   # result: completed 1 s in 201 cycles
//
// One row per cycle in which the joints were read (trajectory time, the most severe event of
// the cycle, the command written, the measured positions); each event as a '#' line before the
// row of its cycle; the summary last. Memory stays bounded: the rows go out in blocks, at least
// once a second and at every event.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p::hw {

class ExecutionLogFile final : public ExecutionLogSink {
 public:
  // Nothing is opened yet: the file is created when the run begins (so a trajectory refused
  // before that leaves none). kRefuse: an existing file is never replaced.
  ExecutionLogFile(std::filesystem::path path, Overwrite overwrite);
  ~ExecutionLogFile() override;  // closes; what was written stays
  ExecutionLogFile(const ExecutionLogFile&) = delete;
  ExecutionLogFile& operator=(const ExecutionLogFile&) = delete;

  // InputError if the file exists (kRefuse) or its folder does not; RuntimeError on I/O.
  void begin(const std::string& backend, const std::vector<std::string>& joint_names,
             double rate_hz) override;
  void row(double time_s, EventKind event, const std::vector<double>& commanded,
           const std::vector<double>& measured) override;
  void event(const ExecutionEvent& event) override;
  // The summary lines, then flush, fsync and close. RuntimeError naming the file if any write
  // of the run failed (the disk filled up, say). Without begin(), does nothing.
  void finish(const ExecutionReport& report);

  const std::filesystem::path& path() const { return path_; }
  long rows() const { return rows_; }

 private:
  void flush();  // never throws: remembers the first failure

  std::filesystem::path path_;
  Overwrite overwrite_;
  int fd_ = -1;
  std::string buffer_;
  long rows_ = 0;
  int write_error_ = 0;  // errno of the first failed write, or 0
  std::chrono::steady_clock::time_point last_flush_;
};

// Keeps the rows in memory (bounded like ExecutionReport::log: the first kMaxRows) and passes
// everything on to `next` (may be null), for a caller that needs the run besides its log file
// (`jl2p run --bag`).
class RecordingLogSink final : public ExecutionLogSink {
 public:
  explicit RecordingLogSink(ExecutionLogSink* next = nullptr) : next_(next) {}
  void begin(const std::string& backend, const std::vector<std::string>& joint_names,
             double rate_hz) override;
  void row(double time_s, EventKind event, const std::vector<double>& commanded,
           const std::vector<double>& measured) override;
  void event(const ExecutionEvent& event) override;
  const ExecutionLog& log() const { return log_; }

 private:
  ExecutionLogSink* next_;
  ExecutionLog log_;
};

}  // namespace jl2p::hw
