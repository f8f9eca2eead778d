// Strict UTF-8: what text that reaches a terminal, a picture or a tokenizer must be.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace jl2p {

struct Utf8CodePoint {
  char32_t value = 0;
  std::string_view bytes;  // its encoding in the input
};

// The code points of `text`; InputError naming `where` ("byte N is not valid UTF-8 text") at
// the first byte that does not start a valid sequence (no overlong forms, no surrogates, at
// most U+10FFFF).
std::vector<Utf8CodePoint> decode_utf8(std::string_view text, const std::string& where);

// The same check without the code points.
inline void check_utf8(std::string_view text, const std::string& where) {
  decode_utf8(text, where);
}

// `text` safe to print on one terminal line: control bytes (newlines, escape sequences, ...)
// and bytes that are not valid UTF-8 become \xNN; valid UTF-8 text stays as it is. For messages
// that quote what a file held.
std::string printable(std::string_view text);

}  // namespace jl2p
