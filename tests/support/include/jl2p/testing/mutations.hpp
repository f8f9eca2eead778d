// Mutated copies of a valid input, for the property tests of every file reader: what libFuzzer
// does at length (fuzz/), done here a bounded number of times in the ordinary test
// suite, so that every build (and the sanitizer build in CI) runs it.
#pragma once

#include <array>
#include <cctype>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace jl2p::testing {

// `count` mutants of `seed`, the same for the same `rng_seed`: bit flips, deleted, repeated and
// truncated ranges, and tokens a reader must survive (numbers out of range, NaN, bytes that
// are not UTF-8, YAML aliases, deep nesting, huge counts).
inline std::vector<std::string> mutations_of(const std::string& seed, std::size_t count,
                                             std::uint64_t rng_seed) {
  static constexpr std::array<std::string_view, 16> kTokens = {"1e400",
                                                               "-1e400",
                                                               "nan",
                                                               "inf",
                                                               "-1",
                                                               "0",
                                                               "1e-30",
                                                               "18446744073709551616",
                                                               "\xff\xfe",
                                                               "&a [*a, *a, *a]",
                                                               "[[[[[[[[[[[[[[[[",
                                                               "{{{{{{{{",
                                                               "\"",
                                                               ",,,,",
                                                               "\n\n#",
                                                               "99999999999999999999"};
  std::mt19937_64 rng(rng_seed);
  const auto pick = [&](std::size_t n) {
    return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n);
  };
  std::vector<std::string> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::string m = seed;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = pick(m.size() + 1);
      switch (rng() % 6) {
        case 0:  // a bit flip
          if (!m.empty()) m[pick(m.size())] ^= static_cast<char>(1u << (rng() % 8));
          break;
        case 1:  // a range deleted
          m.erase(at, pick(32) + 1);
          break;
        case 2:  // a range repeated
          if (at < m.size()) m.insert(at, m.substr(at, pick(64) + 1));
          break;
        case 3:  // cut short
          m.resize(at);
          break;
        default: {  // a token over a run of digits, or inserted
          const std::string_view token = kTokens[pick(kTokens.size())];
          const std::size_t digit = m.find_first_of("0123456789", at);
          if (digit != std::string::npos && rng() % 2 == 0) {
            std::size_t end = digit;
            while (end < m.size() &&
                   (std::isdigit(static_cast<unsigned char>(m[end])) || m[end] == '.'))
              ++end;
            m.replace(digit, end - digit, token);
          } else {
            m.insert(at, token);
          }
        }
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace jl2p::testing
