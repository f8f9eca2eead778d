// Logging with levels, to standard error, safe to call from several threads.
//
//   log_info("loaded ", n, " motions from ", dir);
//
// Messages below the current level cost one comparison: arguments are only formatted when
// the message is printed.
#pragma once

#include <sstream>
#include <string>
#include <string_view>

namespace jl2p {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3, kOff = 4 };

void set_log_level(LogLevel level);
LogLevel log_level();
// "debug", "info", "warn"/"warning", "error", "off"; throws InputError otherwise.
LogLevel parse_log_level(std::string_view name);
std::string_view log_level_name(LogLevel level);
// Writes one line "[level] message" to standard error if `level` is enabled.
void log_message(LogLevel level, std::string_view message);

inline bool log_enabled(LogLevel level) {
  return level >= log_level();
}

template <typename... Args>
void log_at(LogLevel level, const Args&... args) {
  if (!log_enabled(level)) return;
  std::ostringstream text;
  (text << ... << args);
  log_message(level, text.str());
}
template <typename... Args>
void log_debug(const Args&... args) {
  log_at(LogLevel::kDebug, args...);
}
template <typename... Args>
void log_info(const Args&... args) {
  log_at(LogLevel::kInfo, args...);
}
template <typename... Args>
void log_warn(const Args&... args) {
  log_at(LogLevel::kWarn, args...);
}
template <typename... Args>
void log_error(const Args&... args) {
  log_at(LogLevel::kError, args...);
}

}  // namespace jl2p
