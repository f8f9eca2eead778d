// WordNet 3.0 (Princeton), as Debian's wordnet-base installs it in /usr/share/wordnet: the
// lemma indexes of the four parts of speech, their exception lists (irregular inflections:
// "ran" -> "run", "feet" -> "foot"), and the verb synsets with their hypernyms. Read-only,
// safe to use from several threads.
//
// File formats (wndb(5WN)): index.POS lines "lemma pos synset_cnt p_cnt [ptr_symbol...]
// sense_cnt tagsense_cnt synset_offset..." sorted by lemma, after license lines that start with
// a space; data.verb lines "offset lex_filenum ss_type w_cnt word lex_id ... p_cnt [ptr...] |
// gloss" found by their byte offset; POS.exc lines "inflected base...".
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace jl2p::text {

class WordNet {
 public:
  enum class PartOfSpeech { kNoun, kVerb, kAdjective, kAdverb };

  struct VerbSynset {
    std::uint32_t offset = 0;              // its byte offset in data.verb: its identity
    std::vector<std::string> lemmas;       // lower case, multi-word lemmas joined by '_'
    std::vector<std::uint32_t> hypernyms;  // offsets of its hypernym synsets
  };

  // Reads the database in `dir`. RuntimeError naming the file, and the Debian package
  // wordnet-base, when a file is missing or unreadable.
  explicit WordNet(const std::filesystem::path& dir);
  ~WordNet();
  WordNet(const WordNet&) = delete;
  WordNet& operator=(const WordNet&) = delete;

  // $JL2P_WORDNET_DIR, else /usr/share/wordnet.
  static std::filesystem::path default_dir();
  // The database of default_dir(), read on first use (the same object afterwards).
  static const WordNet& installed();

  const std::filesystem::path& dir() const { return dir_; }
  // Whether `word` (lower case) is a lemma of `pos`, or of any part of speech.
  bool is_lemma(std::string_view word, PartOfSpeech pos) const;
  bool is_lemma(std::string_view word) const;
  // The base forms the exception lists give for an irregular inflection, verbs first.
  std::vector<std::string> exception_bases(std::string_view word) const;
  // WordNet's morphy for verbs: the verb lemmas `word` is a form of (the exception list, the
  // word itself, then the detachment rules: -s, -ies, -es, -ed, -ing), each in index.verb.
  std::vector<std::string> verb_lemmas(std::string_view word) const;
  // The synset offsets of a verb lemma's senses, most frequent first; empty if not a verb.
  std::vector<std::uint32_t> verb_senses(std::string_view lemma) const;
  // The synset at `offset` of data.verb; RuntimeError if no synset starts there.
  VerbSynset verb_synset(std::uint32_t offset) const;

 private:
  struct Index;  // one index file: its text and the start of each lemma line
  const Index& index(PartOfSpeech pos) const;

  std::filesystem::path dir_;
  std::string data_verb_;
  std::unordered_map<std::string, std::vector<std::string>> exceptions_[4];
  mutable std::unique_ptr<Index> indexes_[4];  // read on first use
  mutable std::once_flag index_once_[4];
};

}  // namespace jl2p::text
