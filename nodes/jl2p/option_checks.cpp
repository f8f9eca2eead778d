#include "option_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "jl2p/retarget/retarget.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"

namespace jl2p::cli {
namespace {

// The value as a message quotes it: a long one cut to its first 40 bytes.
std::string cut_short(const std::string& text) {
  return text.size() <= 48
             ? text
             : text.substr(0, 40) + "... (" + std::to_string(text.size()) + " characters)";
}

}  // namespace

CLI::Validator number_in(double lo, double hi, const std::string& unit, bool open_below) {
  const std::string range = std::string(open_below ? "(" : "[") + format_number(lo) + ", " +
                            format_number(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        // Plain decimal only: strtod alone also reads "0x10" (16), " 5" and "infinity".
        const bool decimal =
            !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
        char* end = nullptr;
        const double value = decimal ? std::strtod(text.c_str(), &end) : 0.0;
        const bool parsed = decimal && end != text.c_str() && *end == '\0';
        const bool inside = parsed && (open_below ? value > lo : value >= lo) && value <= hi;
        return inside ? std::string() : "must be a number in " + range + ", got " + cut_short(text);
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
        return inside ? std::string()
                      : "must be a whole number in " + range + ", got " + cut_short(text);
      },
      range);
}

CLI::Option* add_fit_option(CLI::App& app, FitFlags& flags, CLI::Option* needs) {
  // Checked in resolved(): a hidden option's name is missing from CLI11's own messages.
  CLI::Option* old = app.add_option("--time-scaling", flags.time_scaling,
                                    "Deprecated: --time-scaling auto is --fit time, none is "
                                    "--fit none")
                         ->group("");
  if (needs != nullptr) old->needs(needs);
  CLI::Option* fit =
      app.add_option("--fit", flags.fit,
                     "How a motion faster than the robot's velocity or acceleration limits is "
                     "fitted into them: auto (default): keep the person's timing where the "
                     "sentence is about speed (jog, run, a stated pace or duration) by making the "
                     "motion smaller there, slow it down elsewhere (without a sentence: as time); "
                     "time: slow it down along the same path; amplitude: keep the timing "
                     "everywhere, make it smaller; none: the person's timing and size (the robot "
                     "lags)")
          ->check(CLI::IsMember({"time", "amplitude", "auto", "none"}));
  if (needs != nullptr) fit->needs(needs);
  return fit;
}

std::string FitFlags::resolved() const {
  if (time_scaling.empty()) return fit.empty() ? "auto" : fit;
  if (!fit.empty())
    throw InputError("--time-scaling", "is the old name of --fit: give one of the two");
  const std::string value(fit_mode_name(parse_time_scaling_mode(time_scaling, "--time-scaling")));
  log_warn("--time-scaling is deprecated: use --fit ", value);
  return value;
}

void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::vector<std::pair<std::string, std::filesystem::path>> seen;
  for (const auto& [option, path] : outputs) {
    if (path.empty()) continue;
    std::error_code error;
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(path, error);
    const std::filesystem::path key = error ? std::filesystem::path(path) : resolved;
    for (const auto& [other, other_key] : seen) {
      if (other_key == key)
        throw InputError(option, "names the same file as " + other + ": " + path);
    }
    seen.emplace_back(option, key);
  }
}

}  // namespace jl2p::cli
