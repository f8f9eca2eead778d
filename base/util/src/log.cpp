#include "jl2p/util/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "jl2p/util/error.hpp"
#include "jl2p/util/utf8.hpp"

namespace jl2p {
namespace {

std::atomic<LogLevel> g_level{LogLevel::kInfo};
std::mutex g_output_mutex;

}  // namespace

void set_log_level(LogLevel level) {
  g_level.store(level, std::memory_order_relaxed);
}
LogLevel log_level() {
  return g_level.load(std::memory_order_relaxed);
}

LogLevel parse_log_level(std::string_view name) {
  if (name == "debug") return LogLevel::kDebug;
  if (name == "info") return LogLevel::kInfo;
  if (name == "warn" || name == "warning") return LogLevel::kWarn;
  if (name == "error") return LogLevel::kError;
  if (name == "off") return LogLevel::kOff;
  throw InputError("log level '" + std::string(name) + "'",
                   "unknown (expected debug, info, warn, error or off)");
}

std::string_view log_level_name(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kError: return "error";
    case LogLevel::kOff: return "off";
  }
  return "?";
}

void log_message(LogLevel level, std::string_view message) {
  if (!log_enabled(level) || level == LogLevel::kOff) return;
  const std::string line = printable(message);  // what a file held cannot drive the terminal
  const std::lock_guard lock(g_output_mutex);
  std::fprintf(stderr, "[%.*s] %.*s\n", static_cast<int>(log_level_name(level).size()),
               log_level_name(level).data(), static_cast<int>(line.size()), line.data());
  std::fflush(stderr);
}

}  // namespace jl2p
