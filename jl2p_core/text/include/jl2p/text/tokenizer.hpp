// Sentence -> words, the same way at training and at generation time.
//
// Rules, on UTF-8 code points:
//   - ASCII letters are lower-cased; digits and non-ASCII letters are word characters as is.
//   - An apostrophe (' or U+2019) between two word characters stays in the word ("don't",
//     "person's"); elsewhere it is a quote and separates.
//   - A period between two digits stays ("1.5"); elsewhere it separates ("forwards." ->
//     "forwards").
//   - Everything else separates and is dropped: white space (Unicode's included), ASCII
//     punctuation, the hyphen ("left-hand" -> "left", "hand"), dashes, quotation marks.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace jl2p::text {

// A sentence longer than this is refused (KIT-ML's longest annotations have ~60 words).
inline constexpr std::size_t kMaxWords = 200;

// InputError naming `where` if the bytes are not valid UTF-8, if there is no word at all
// (empty, white space or punctuation only), or if there are more than max_words words.
std::vector<std::string> tokenize(std::string_view sentence, const std::string& where = "sentence",
                                  std::size_t max_words = kMaxWords);

}  // namespace jl2p::text
