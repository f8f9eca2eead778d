#include "jl2p/hw/execution_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::hw {
namespace {

constexpr auto kFlushInterval = std::chrono::seconds(1);
constexpr std::size_t kFlushBytes = 1 << 16;

}  // namespace

ExecutionLogFile::ExecutionLogFile(std::filesystem::path path, Overwrite overwrite)
    : path_(std::move(path)), overwrite_(overwrite) {}

ExecutionLogFile::~ExecutionLogFile() {
  if (fd_ < 0) return;
  flush();
  ::close(fd_);
}

void ExecutionLogFile::begin(const std::string& backend,
                             const std::vector<std::string>& joint_names, double rate_hz) {
  const std::filesystem::path folder = path_.parent_path().empty() ? "." : path_.parent_path();
  if (!std::filesystem::is_directory(folder)) {
    throw InputError(path_.string(), "its folder does not exist");
  }
  const int flags =
      O_WRONLY | O_CREAT | O_CLOEXEC | (overwrite_ == Overwrite::kRefuse ? O_EXCL : O_TRUNC);
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0) {
    if (errno == EEXIST) refuse_to_overwrite(path_);
    throw_system_error(path_, "cannot create", errno);
  }
  buffer_ =
      "# jl2p execution log v2; units: time_s seconds, cmd_*/meas_* radians (metres for "
      "prismatic)\n"
      "# backend: " +
      backend + "; rate_hz: " + format_number(rate_hz) +
      "\n"
      "# event codes: 0 none, 1 start, 2 motion_limited, 3 position_clamped, 4 retry, "
      "5 deadline_miss, 6 completed, 7 stopped, 8 refused, 9 estop, 10 tracking_error, "
      "11 bus_fault\n"
      "time_s,event";
  for (const auto& name : joint_names) buffer_ += ",cmd_" + name;
  for (const auto& name : joint_names) buffer_ += ",meas_" + name;
  buffer_ += '\n';
  flush();
}

void ExecutionLogFile::row(double time_s, EventKind event, const std::vector<double>& commanded,
                           const std::vector<double>& measured) {
  buffer_ += format_number(time_s);
  buffer_ += ',';
  buffer_ += std::to_string(static_cast<int>(event));
  for (const double v : commanded) (buffer_ += ',') += format_number(v);
  for (const double v : measured) (buffer_ += ',') += format_number(v);
  buffer_ += '\n';
  ++rows_;
  if (buffer_.size() >= kFlushBytes ||
      std::chrono::steady_clock::now() - last_flush_ >= kFlushInterval) {
    flush();
  }
}

void ExecutionLogFile::event(const ExecutionEvent& e) {
  buffer_ += "# event: cycle " + std::to_string(e.cycle) + " t=" + format_number(e.time_s) + " s " +
             to_string(e.kind) + ": " + e.message + "\n";
  flush();
}

void ExecutionLogFile::flush() {
  last_flush_ = std::chrono::steady_clock::now();
  if (fd_ < 0 || buffer_.empty()) return;
  std::size_t done = 0;
  while (done < buffer_.size() && write_error_ == 0) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      write_error_ = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();  // bounded memory even when the disk is full
}

void ExecutionLogFile::finish(const ExecutionReport& report) {
  if (fd_ < 0) return;
  buffer_ += "# outcome: " + std::string(to_string(report.outcome)) +
             "; cycles: " + std::to_string(report.cycles) +
             "; deadline_misses: " + std::to_string(report.deadline_misses) +
             "\n# result: " + report.message + "\n";
  flush();
  if (write_error_ == 0 && ::fsync(fd_) != 0) write_error_ = errno;
  const int error = write_error_;
  ::close(fd_);
  fd_ = -1;
  if (error != 0) throw_system_error(path_, "cannot write the execution log", error);
}

void RecordingLogSink::begin(const std::string& backend,
                             const std::vector<std::string>& joint_names, double rate_hz) {
  if (next_ != nullptr) next_->begin(backend, joint_names, rate_hz);
  log_ = ExecutionLog{};
  log_.joint_names = joint_names;
}

void RecordingLogSink::row(double time_s, EventKind event, const std::vector<double>& commanded,
                           const std::vector<double>& measured) {
  if (next_ != nullptr) next_->row(time_s, event, commanded, measured);
  log_.append(time_s, event, commanded, measured);
}

void RecordingLogSink::event(const ExecutionEvent& event) {
  if (next_ != nullptr) next_->event(event);
}

}  // namespace jl2p::hw
