// Range checks for numeric options, applied where an option is parsed. CLI11's own
// PositiveNumber and Range let NaN through and print their bounds with hundreds of digits;
// these refuse NaN, infinities and anything outside the range, and say the range plainly:
//   jl2p: error: --fps: must be a number in [1, 1000] frames per second, got nan
#pragma once

#include <CLI/CLI.hpp>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace jl2p::cli {

// A number in [lo, hi] (in (lo, hi] when `open_below`); `unit` ends the message ("Hz").
CLI::Validator number_in(double lo, double hi, const std::string& unit, bool open_below = false);

// An integer in [lo, hi].
CLI::Validator integer_in(long long lo, long long hi);

// --fit time|amplitude|auto|none, checked where it is parsed (retarget, run, eval), and the
// deprecated --time-scaling auto|none (hidden; auto means --fit time).
struct FitFlags {
  std::string fit;           // empty when not given: auto
  std::string time_scaling;  // the old option; empty when not given
  // The fit asked for: --fit, or --time-scaling's (with a warning), or auto. InputError when
  // both are given.
  std::string resolved() const;
};
// Both options need `needs` when given (eval: --robot). Returns --fit.
CLI::Option* add_fit_option(CLI::App& app, FitFlags& flags, CLI::Option* needs = nullptr);

// InputError naming the later option when two output options name the same file (the second
// write would replace the first, or fail after it): `outputs` are (option, path), empty paths
// skipped.
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

// Shared bounds: frame rates of motion data, and control or trajectory rates.
inline constexpr double kMaxFps = 1000.0;                    // what a model file accepts
inline constexpr double kMaxRateHz = 2000.0;                 // the executor's highest control rate
inline constexpr double kMaxSeconds = 86400.0;               // a day: longer is a unit error
inline constexpr double kMaxTrainingSeconds = 30 * 86400.0;  // a month of training
inline constexpr long long kMaxSeed = std::numeric_limits<long long>::max();  // 2^63 - 1
inline constexpr long long kMaxSentences = 10'000'000;                        // --limit

}  // namespace jl2p::cli
