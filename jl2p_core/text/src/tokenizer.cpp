#include "jl2p/text/tokenizer.hpp"

#include <cstdint>

#include "jl2p/util/error.hpp"
#include "jl2p/util/utf8.hpp"

namespace jl2p::text {
namespace {

using CodePoint = Utf8CodePoint;

bool is_digit(char32_t c) {
  return c >= U'0' && c <= U'9';
}
bool is_ascii_letter(char32_t c) {
  return (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z');
}

// Non-ASCII code points that separate words: Unicode spaces, dashes, quotes, ellipsis, ...
bool is_unicode_separator(char32_t c) {
  return c == 0x85 || c == 0xA0 || c == 0x1680 || (c >= 0x2000 && c <= 0x200B) ||
         (c >= 0x2010 && c <= 0x2018) || (c >= 0x201A && c <= 0x205F) || c == 0x3000 ||
         c == 0xFEFF || (c >= 0x80 && c < 0xC0);  // C1 controls and Latin-1 punctuation
}

bool is_apostrophe(char32_t c) {
  return c == U'\'' || c == 0x2019;
}

bool is_word_char(char32_t c) {
  return is_ascii_letter(c) || is_digit(c) ||
         (c >= 0x80 && !is_unicode_separator(c) && !is_apostrophe(c));
}

}  // namespace

std::vector<std::string> tokenize(std::string_view sentence, const std::string& where,
                                  std::size_t max_words) {
  const std::vector<CodePoint> points = decode_utf8(sentence, where);
  std::vector<std::string> words;
  std::string word;
  const auto finish_word = [&] {
    if (word.empty()) return;
    words.push_back(std::move(word));
    word.clear();
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const char32_t c = points[i].value;
    const bool between_word_chars = i > 0 && i + 1 < points.size() &&
                                    is_word_char(points[i - 1].value) &&
                                    is_word_char(points[i + 1].value);
    if (is_ascii_letter(c)) {
      word += static_cast<char>(c >= U'A' && c <= U'Z' ? c - U'A' + U'a' : c);
    } else if (is_word_char(c)) {
      word += points[i].bytes;
    } else if (is_apostrophe(c) && between_word_chars) {
      word += '\'';
    } else if (c == U'.' && between_word_chars && is_digit(points[i - 1].value) &&
               is_digit(points[i + 1].value)) {
      word += '.';
    } else {
      finish_word();
    }
  }
  finish_word();
  if (words.empty()) throw InputError(where, "has no words");
  if (words.size() > max_words) {
    throw InputError(where, "has " + std::to_string(words.size()) + " words; at most " +
                                std::to_string(max_words) + " are accepted");
  }
  return words;
}

}  // namespace jl2p::text
