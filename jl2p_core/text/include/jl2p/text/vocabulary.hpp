// Words <-> token ids of the sentence encoder, built from the training split, saved with the
// model.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "jl2p/util/binary_file.hpp"

namespace jl2p::text {

// Candidate base forms of an inflected English word, most likely first ("walking" -> "walk",
// "waving" -> "wave", "jogged" -> "jog", "carries" -> "carry", "slowly" -> "slow"). Empty for a
// word with no inflection ending. Used only for words missing from a vocabulary.
std::vector<std::string> base_forms(std::string_view word);

class Vocabulary {
 public:
  static constexpr std::int32_t kPad = 0;  // "<pad>": never produced by encode()
  static constexpr std::int32_t kUnk = 1;  // "<unk>": words the vocabulary does not know
  static constexpr std::string_view kPadWord = "<pad>";
  static constexpr std::string_view kUnkWord = "<unk>";

  // <pad>, <unk>, then every word seen at least min_count times in the tokenised training
  // sentences, most frequent first, ties in alphabetical order (the same on every run).
  static Vocabulary build(const std::vector<std::vector<std::string>>& sentences,
                          std::size_t min_count = 1);
  // From a saved word list (id = position): InputError naming `where` unless it starts with
  // <pad>, <unk> and has no empty or repeated word.
  static Vocabulary from_words(std::vector<std::string> words, const std::string& where);

  std::size_t size() const { return words_.size(); }
  const std::string& word(std::int32_t id) const { return words_.at(static_cast<std::size_t>(id)); }
  const std::vector<std::string>& words() const { return words_; }
  // The word's id, or -1 if absent (no fallback).
  std::int32_t find(std::string_view word) const;
  // The word's id; else the id of its first base form in the vocabulary; else kUnk.
  std::int32_t lookup(std::string_view word) const;
  // lookup() of every word.
  std::vector<std::int32_t> encode(std::span<const std::string> words) const;

  // Payload section: u64 word count, then each word as a string (u64 length + UTF-8 bytes).
  void write(BinaryWriter& writer) const;
  static Vocabulary read(BinaryReader& reader);

 private:
  std::vector<std::string> words_;
  std::unordered_map<std::string, std::int32_t> ids_;
};

}  // namespace jl2p::text
