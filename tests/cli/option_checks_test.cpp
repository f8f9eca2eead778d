// The range checks of numeric options (nodes/jl2p/option_checks.hpp) as properties over many
// random values: a value is accepted exactly when it is a plain decimal number within the range,
// and a refusal names the range and quotes the value, cut short when long.
#include "option_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace jl2p::cli {
namespace {

// A plain decimal as the checks define it: [+-] digits [. digits] [e|E [+-] digits], with at
// least one digit before the exponent (hand-written: std::regex trips -Wmaybe-uninitialized
// in libstdc++ 12 under the sanitizer build's -O1).
bool is_plain_decimal(const std::string& text) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - start;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == text.size();
}

// Digits with an optional leading minus.
bool is_digits(const std::string& text) {
  const std::size_t start = !text.empty() && text[0] == '-' ? 1 : 0;
  return text.size() > start && text.find_first_not_of("0123456789", start) == std::string::npos;
}

// What a user may type: random bytes, numbers with junk around them, and the extremes.
std::string random_value(std::mt19937_64& rng) {
  static const std::vector<std::string> kPieces = {"0",     "1",
                                                   "5",     "-",
                                                   "+",     ".",
                                                   "e",     "E",
                                                   "10",    "1e3",
                                                   "nan",   "inf",
                                                   "0x10",  " ",
                                                   "1e400", "-1",
                                                   "2000",  "2000.0000001",
                                                   "\xff",  "",
                                                   "9",     "123456789012345678901234567890",
                                                   "1.5",   "e-5",
                                                   "00"};
  std::string out;
  const int pieces = static_cast<int>(rng() % 5);
  for (int i = 0; i < pieces; ++i) {
    if (rng() % 8 == 0) {
      out += static_cast<char>(rng() % 256);
    } else {
      out += kPieces[rng() % kPieces.size()];
    }
  }
  if (rng() % 200 == 0) out.append(5000, '7');
  return out;
}

TEST(OptionChecks, ANumberIsAcceptedExactlyWhenItIsAPlainDecimalInTheRange) {
  const CLI::Validator rate = number_in(1.0, 2000.0, "Hz");
  const CLI::Validator open = number_in(0.0, 1.0, "", true);
  std::mt19937_64 rng(20261224);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string value = random_value(rng);
    const bool decimal = is_plain_decimal(value);
    const double x = decimal ? std::strtod(value.c_str(), nullptr) : std::nan("");
    std::string copy = value;
    const std::string rate_error = rate(copy);
    EXPECT_EQ(rate_error.empty(), decimal && x >= 1.0 && x <= 2000.0) << value;
    copy = value;
    EXPECT_EQ(open(copy).empty(), decimal && x > 0.0 && x <= 1.0) << value;
    if (rate_error.empty()) {
      ++accepted;
    } else {
      EXPECT_EQ(rate_error.rfind("must be a number in [1, 2000] Hz, got ", 0), 0u) << rate_error;
      EXPECT_LT(rate_error.size(), 120u) << "a long value is quoted cut short";
    }
  }
  EXPECT_GT(accepted, 100);  // the generator reaches the accepted values too
}

TEST(OptionChecks, AWholeNumberIsAcceptedExactlyWhenItIsDigitsInTheRange) {
  const CLI::Validator seed = integer_in(0, 9223372036854775807LL);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    std::string value = random_value(rng);
    // Digits (a minus only before zeros: -0 is 0) up to 2^63 - 1.
    const std::string unsigned_part = !value.empty() && value[0] == '-' ? value.substr(1) : value;
    const std::string significant =
        unsigned_part.substr(std::min(unsigned_part.find_first_not_of('0'), unsigned_part.size()));
    bool expected = is_digits(value) && (value[0] != '-' || significant.empty());
    if (expected) {
      expected = significant.size() < 19 ||
                 (significant.size() == 19 && significant <= "9223372036854775807");
    }
    std::string copy = value;
    const std::string error = seed(copy);
    EXPECT_EQ(error.empty(), expected) << value;
    if (!error.empty()) {
      EXPECT_LT(error.size(), 140u) << error;
    }
  }
}

}  // namespace
}  // namespace jl2p::cli
