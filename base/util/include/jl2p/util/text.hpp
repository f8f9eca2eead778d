// Small text helpers for messages, tables and summaries.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace jl2p {

// The items joined by `separator` ("a, b, c"): names in messages. Items convert to
// std::string_view (std::string, string literals, std::string_view).
template <typename Range>
std::string join(const Range& items, std::string_view separator = ", ") {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += separator;
    out += std::string_view(item);
  }
  return out;
}

// `value` with exactly `decimals` digits after the point ("1.50", "-0.004"): for figures a
// person reads. format_number (csv.hpp) is for numbers that must read back exactly.
std::string format_fixed(double value, int decimals);
// The runs of ASCII letters in `text`, in order ("rad, rad/s^2" -> rad, rad, s): the words of a
// units comment, checked one by one.
std::vector<std::string> letter_words(std::string_view text);

// `value` to 6 significant digits ("1e+33", "0.0005", "10000"): a bad value quoted in a message.
std::string format_brief(double value);

}  // namespace jl2p
