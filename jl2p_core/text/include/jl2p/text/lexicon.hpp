// How the plan model reads a sentence: the words of a command folded onto the keys its
// vocabulary holds, numbers read as values, and words it does not know mapped through WordNet to
// the action words it does.
//
//   key        every inflection of a word is one key: the Snowball English stem (libstemmer) of
//              its base form, where the base of an irregular inflection comes from WordNet's
//              exception lists ("walking", "walked" -> "walk"; "ran" -> "run"; "knelt" ->
//              "kneel"; a word that is itself a lemma keeps its form: "left" stays "left").
//   numbers    digits ("3", "2.5") and number words ("twenty five", "a hundred and eighty",
//              "two and a half", "once", "twice", "single") become one token each, its value kept:
//              key "<num:90>", "<num:180>", "<num:360>" (the angles), "<num:int>" or
//              "<num:frac>" (the value says the rest).
//   contractions "don't" -> "do not", "let's" -> "let us", "robot's" -> "robot".
//   substitution a word whose key the vocabulary lacks is read as an action word when WordNet
//              links them: one of its first three verb senses is one of the action words'
//              senses (a synonym: "saunter" -> "stroll") or a direct hyponym of one ("tiptoe"
//              -> "walk", "spin" -> "rotate"). Only the senses of the corpus's action verbs
//              are targets, never general verbs such as "move" or "go", so "swim", "climb" or
//              "fly" stay unknown.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/text/wordnet.hpp"

namespace jl2p::text {

struct ReadWord {
  std::string surface;  // as written, lower case ("strolled", "2.5", "a hundred and eighty")
  std::string key;      // what the vocabulary is asked for ("stroll", "<num:frac>")
  double value = std::nan("");  // a number's value
  std::string read_as;          // the action word WordNet substituted ("walk"), else empty

  bool is_number() const { return !std::isnan(value); }
};

// The Snowball English (Porter2) stemmer of libstemmer. Safe to use from several threads.
class Stemmer {
 public:
  Stemmer();
  ~Stemmer();
  Stemmer(const Stemmer&) = delete;
  Stemmer& operator=(const Stemmer&) = delete;
  std::string stem(std::string_view word) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

class Lexicon {
 public:
  // RuntimeError if WordNet lacks one of the action words' senses (not WordNet 3.0).
  explicit Lexicon(const WordNet& wordnet);
  ~Lexicon();
  // The lexicon of WordNet::installed(), made on first use.
  static const Lexicon& installed();

  const WordNet& wordnet() const { return wordnet_; }
  // The key of one lower-case word (not a number).
  std::string key(std::string_view word) const;
  // The action word WordNet links `word` to (see above), or empty.
  std::string substitute(std::string_view word) const;
  // The sentence's words (text::tokenize: InputError naming `where` for invalid UTF-8, no words
  // or more than max_words), contractions split and number phrases joined. A word whose key
  // `known` rejects is substituted when WordNet links it to an action word `known` accepts.
  std::vector<ReadWord> read(std::string_view sentence, const std::string& where,
                             std::size_t max_words,
                             const std::function<bool(std::string_view key)>& known) const;

  // The keys of number tokens.
  static bool is_number_key(std::string_view key);

 private:
  const WordNet& wordnet_;
  Stemmer stemmer_;
  struct Anchor;
  std::vector<Anchor> anchors_;
};

}  // namespace jl2p::text
