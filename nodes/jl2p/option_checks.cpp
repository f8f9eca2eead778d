#include "option_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "jl2p/util/csv.hpp"

namespace jl2p::cli {

CLI::Validator number_in(double lo, double hi, const std::string& unit, bool open_below) {
  const std::string range = std::string(open_below ? "(" : "[") + format_number(lo) + ", " +
                            format_number(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        const bool parsed = end != text.c_str() && *end == '\0';
        const bool inside = parsed && (open_below ? value > lo : value >= lo) && value <= hi;
        return inside ? std::string() : "must be a number in " + range + ", got " + text;
      },
      range);
}

CLI::Validator integer_in(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long long value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool inside =
            error == std::errc() && end == text.data() + text.size() && value >= lo && value <= hi;
        return inside ? std::string() : "must be a whole number in " + range + ", got " + text;
      },
      range);
}

CLI::Option* add_time_scaling_option(CLI::App& app, std::string& value) {
  return app
      .add_option("--time-scaling", value,
                  "auto (default): where the motion is faster than the robot's velocity or "
                  "acceleration limits, slow it down along the same path; none: keep the "
                  "human's timing (the robot lags there)")
      ->check(CLI::IsMember({"auto", "none"}));
}

}  // namespace jl2p::cli
