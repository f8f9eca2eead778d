#include "jl2p/text/vocabulary.hpp"

#include <algorithm>
#include <map>

#include "jl2p/util/error.hpp"

namespace jl2p::text {
namespace {

bool ends_with(std::string_view word, std::string_view suffix) {
  return word.size() > suffix.size() + 1 && word.ends_with(suffix);
}

bool is_vowel(char c) {
  return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
}

// "jogg" -> "jog", "stepp" -> "step" (a doubled final consonant of -ing / -ed forms).
void add_undoubled(std::string_view stem, std::vector<std::string>& out) {
  if (stem.size() >= 3 && stem.back() == stem[stem.size() - 2] && !is_vowel(stem.back()) &&
      stem.back() != 's' && stem.back() != 'l') {
    out.emplace_back(stem.substr(0, stem.size() - 1));
  }
}

}  // namespace

std::vector<std::string> base_forms(std::string_view word) {
  std::vector<std::string> out;
  const auto cut = [&](std::size_t n) { return std::string(word.substr(0, word.size() - n)); };
  if (ends_with(word, "ing")) {
    const std::string stem = cut(3);
    out.push_back(stem);        // walking -> walk
    add_undoubled(stem, out);   // jogging -> jog
    out.push_back(stem + "e");  // waving -> wave
  } else if (ends_with(word, "ied")) {
    out.push_back(cut(3) + "y");  // carried -> carry
  } else if (ends_with(word, "ed")) {
    out.push_back(cut(2));       // walked -> walk
    add_undoubled(cut(2), out);  // stepped -> step
    out.push_back(cut(1));       // waved -> wave
  } else if (ends_with(word, "ies")) {
    out.push_back(cut(3) + "y");  // carries -> carry
  } else if (ends_with(word, "es")) {
    out.push_back(cut(2));  // crouches -> crouch
    out.push_back(cut(1));  // waves -> wave
  } else if (ends_with(word, "s") && !word.ends_with("ss")) {
    out.push_back(cut(1));  // walks -> walk
  } else if (ends_with(word, "ly")) {
    out.push_back(cut(2));  // slowly -> slow
  }
  return out;
}

Vocabulary Vocabulary::build(const std::vector<std::vector<std::string>>& sentences,
                             std::size_t min_count) {
  std::map<std::string, std::size_t> counts;
  for (const auto& sentence : sentences) {
    for (const std::string& w : sentence) ++counts[w];
  }
  std::vector<std::pair<std::string, std::size_t>> ranked;
  for (const auto& [w, n] : counts) {
    if (n >= min_count && w != kPadWord && w != kUnkWord) ranked.emplace_back(w, n);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> words = {std::string(kPadWord), std::string(kUnkWord)};
  for (auto& [w, n] : ranked) words.push_back(std::move(w));
  return from_words(std::move(words), "vocabulary");
}

Vocabulary Vocabulary::from_words(std::vector<std::string> words, const std::string& where) {
  if (words.size() < 2 || words[0] != kPadWord || words[1] != kUnkWord) {
    throw InputError(where, "must start with the words <pad> and <unk>");
  }
  Vocabulary vocabulary;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i].empty()) throw InputError(where, "word " + std::to_string(i) + " is empty");
    if (!vocabulary.ids_.emplace(words[i], static_cast<std::int32_t>(i)).second) {
      throw InputError(where, "word '" + words[i] + "' appears twice");
    }
  }
  vocabulary.words_ = std::move(words);
  return vocabulary;
}

std::int32_t Vocabulary::find(std::string_view word) const {
  const auto it = ids_.find(std::string(word));
  return it == ids_.end() ? -1 : it->second;
}

std::int32_t Vocabulary::lookup(std::string_view word) const {
  if (const std::int32_t id = find(word); id >= 0) return id;
  for (const std::string& base : base_forms(word)) {
    if (const std::int32_t id = find(base); id >= 0) return id;
  }
  return kUnk;
}

std::vector<std::int32_t> Vocabulary::encode(std::span<const std::string> words) const {
  std::vector<std::int32_t> ids;
  ids.reserve(words.size());
  for (const std::string& w : words) ids.push_back(lookup(w));
  return ids;
}

void Vocabulary::write(BinaryWriter& writer) const {
  writer.put<std::uint64_t>(words_.size());
  for (const std::string& w : words_) writer.put_string(w);
}

Vocabulary Vocabulary::read(BinaryReader& reader) {
  const auto count = reader.get<std::uint64_t>("vocabulary size");
  if (count > reader.remaining() / sizeof(std::uint64_t)) {
    reader.fail("vocabulary of " + std::to_string(count) + " words does not fit in the file");
  }
  std::vector<std::string> words;
  words.reserve(static_cast<std::size_t>(count));
  for (std::uint64_t i = 0; i < count; ++i) words.push_back(reader.get_string("vocabulary word"));
  return from_words(std::move(words), reader.path().string() + ": vocabulary");
}

}  // namespace jl2p::text
