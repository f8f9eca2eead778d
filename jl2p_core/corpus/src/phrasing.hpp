// Building blocks of the corpus's sentence generators (private to jl2p_core/corpus): random
// choices, verb forms, numbers, and the procedural clause templates that the KIT-ML-style
// phrasing (kit_phrasing.cpp) mixes with its own.
#pragma once

#include <cstddef>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "jl2p/data/meaning.hpp"

namespace jl2p::phrasing {

using Rng = std::mt19937_64;

template <typename T>
const T& pick(Rng& rng, const std::vector<T>& options) {
  return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)];
}
inline int uniform_int(Rng& rng, int low, int high) {
  return std::uniform_int_distribution<int>(low, high)(rng);
}
inline bool chance(Rng& rng, double p) {
  return std::bernoulli_distribution(p)(rng);
}

// "walks" (a sentence with a subject), "walking" ("A man is walking", "Walking forward.") or
// "walk" (a command: "Walk forward.").
enum class Form { kThird, kIng, kImperative };

// A third-person phrase in `form`. The verbs are the first word, a word after "and" and a word
// after an adverb ("slowly walks"); nouns such as the "steps" of "makes 4 steps" stay.
// std::logic_error for a verb the table of forms lacks (a template's mistake).
std::string in_form(const std::string& third, Form form);

// The sentence's subject and its possessive ("A man", "his").
struct Subject {
  std::string text;
  std::string his;
};

// "two" or "2" (numbers up to ten are spelt half of the time).
std::string number_word(int n, Rng& rng);
// "once", "twice", "three times".
std::string times_phrase(int n, Rng& rng);
// The words joined by single spaces, empty ones skipped.
std::string join(const std::vector<std::string>& words);
// The first letter in upper case.
std::string capitalised(std::string text);

// "he" for a subject whose possessive is "his", "she", "it", else "the person" (for "their"):
// the subject of a second sentence ("... Then he turns left.").
std::string subject_pronoun(const Subject& subject);

// One realistic typo (a doubled, dropped or swapped letter) in a word of five or more letters
// that states neither the action nor an attribute, if the sentence has one; the sentence as is
// otherwise.
std::string with_typo(const std::string& sentence, Rng& rng);

// A clause worded by the procedural templates: the verb phrase without its subject and the
// attributes it states.
using Phrase = std::pair<std::string, Clause>;
Phrase procedural_clause_phrase(const Clause& full, Form form, const std::string& his, Rng& rng);
// A clause worded by the KIT-ML-style templates or (less often) the procedural ones.
Phrase kit_clause_phrase(const Clause& full, Form form, const std::string& his, Rng& rng);

// "five seconds", "2.5 s", "two and a half seconds", "10 secs".
std::string seconds_phrase(double seconds, Rng& rng);
// The clause's duration said after its words ("for five seconds") when it has one (nearly
// always; recorded in the phrase's clause).
void add_duration(Phrase& phrase, const Clause& full, Rng& rng);
// Three clause phrases in order, in the style of `form` (third person, -ing, imperative):
// "A, B and then C", "A, then B, then C", "first A, then B, and finally C", ...
std::string three_in_order(const std::string& a, const std::string& b, const std::string& c,
                           Rng& rng);

}  // namespace jl2p::phrasing

namespace jl2p {
struct Description;
// describe_meaning for Phrasing::kKit (kit_phrasing.cpp).
Description describe_meaning_kit_style(const Meaning& full, phrasing::Rng& rng);
// describe_meaning for Phrasing::kCommand (command_phrasing.cpp).
Description describe_meaning_as_command(const Meaning& full, phrasing::Rng& rng);
}  // namespace jl2p
