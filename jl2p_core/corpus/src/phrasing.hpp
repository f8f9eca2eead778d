// Building blocks of the corpus's sentence generators (private to jl2p_core/corpus): random
// choices, verb forms, numbers, and the procedural clause templates that the KIT-ML-style
// phrasing (kit_phrasing.cpp) mixes with its own.
#pragma once

#include <cstddef>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/data/clause_defaults.hpp"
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
// The object form of a possessive: "his" -> "him", "her", "their" -> "them", "its" -> "it",
// "your" -> "you" ("in front of him", "in front of you").
std::string object_pronoun(const std::string& his);
// The reflexive of a possessive: "his" -> "himself", "her" -> "herself", "their" ->
// "themselves", "its" -> "itself", "your" -> "yourself" ("supporting himself").
std::string reflexive_pronoun(const std::string& his);

// One realistic typo (a doubled, dropped or swapped letter) in a word of five or more letters
// that states neither an action nor an attribute of `meaning` (the sentence's), if the sentence
// has one; the sentence as is otherwise.
std::string with_typo(const std::string& sentence, const Meaning& meaning, Rng& rng);

// A clause worded by the procedural templates: the verb phrase without its subject and the
// attributes it states.
using Phrase = std::pair<std::string, Clause>;
Phrase procedural_clause_phrase(const Clause& full, Form form, const std::string& his, Rng& rng);
// A clause worded by the KIT-ML-style templates or (less often) the procedural ones.
Phrase kit_clause_phrase(const Clause& full, Form form, const std::string& his, Rng& rng);
// The stand up after a kneel worded plainly, in `form`, stating no source ("stands up again",
// "gets back up"): the kneel before it says where it rises from (with_stand_up_sources).
Phrase rising_again(Form form, Rng& rng);
// Clause `c` of `full` worded by `phrase_clause` (a function of the clause) in `form`, as its
// meaning and the corpus's `actions` need. A kneel is drawn again (20 draws at most) while it is
// worded as getting up again ("kneels down and gets back up") where it stays down for the stand
// up after it (kneels_until_stand_up) or where standing up is an action of the corpus
// (ActionSet::kAll: the rise is said as a clause of its own, so "kneels and gets up" is always
// two), and there the stand up after a kneel that stays down is worded plainly half the time
// (rising_again). ActionSet::kWholeBody draws exactly as before these rules (a lone kneel may
// say it rises again): the sentence of synth_sample's main stream is worded so.
template <typename PhraseClause>
Phrase phrase_in_meaning(const Meaning& full, std::size_t c, Form form, ActionSet actions, Rng& rng,
                         PhraseClause phrase_clause) {
  if (actions == ActionSet::kAll && c > 0 && kneels_until_stand_up(full, c - 1) && chance(rng, 0.5))
    return rising_again(form, rng);
  const bool rise_unsaid = full.clauses[c].action == Action::kKneel &&
                           (actions == ActionSet::kAll || kneels_until_stand_up(full, c));
  Phrase phrase = phrase_clause(full.clauses[c]);
  for (int draw = 1; draw < 20 && rise_unsaid && phrase.first.find(" up") != std::string::npos;
       ++draw)
    phrase = phrase_clause(full.clauses[c]);
  return phrase;
}

// "five seconds", "2.5 s", "two and a half seconds", "10 secs".
std::string seconds_phrase(double seconds, Rng& rng);
// The clause's duration said after its words ("for five seconds") when it has one (nearly
// always; recorded in the phrase's clause), unless the words already state it.
void add_duration(Phrase& phrase, const Clause& full, Rng& rng);

// "with the right hand", "using his left arm": an owner ("the", "his", "your") and a limb drawn
// from those given; both sides: "with both hands" (the first limb's plural).
std::string with_hand(Side side, const std::vector<std::string>& owners,
                      const std::vector<std::string>& limbs, Rng& rng);
// The clause's direction or side said: recorded in `stated`, worded by `words`; "" when unsaid.
// A side is said with probability `share`, a direction too when it is the one the animation
// gives an unsaid direction (completed_clause: pointing forward, stretching up, ...), else
// always: the plan plays an unsaid direction as that one.
std::string said_direction(const Clause& full, double share, Rng& rng, Clause& stated,
                           const std::function<std::string()>& words);
std::string said_side(const Clause& full, double share, Rng& rng, Clause& stated,
                      const std::function<std::string()>& words);
// The clause's count said ("three times", recorded) with probability `share` when it has one.
std::string said_times(const Clause& full, double share, Rng& rng, Clause& stated);

// Whether the action is one of the arm, trunk and head actions (point ... look): their
// sentences' typos spare more words (with_typo).
inline bool is_arm_trunk_or_head_action(Action action) {
  return is_arm_or_head_action(action) || is_trunk_action(action);
}
// Three clause phrases in order, in the style of `form` (third person, -ing, imperative):
// "A, B and then C", "A, then B, then C", "first A, then B, and finally C", ...
std::string three_in_order(const std::string& a, const std::string& b, const std::string& c,
                           Rng& rng);

}  // namespace jl2p::phrasing

namespace jl2p {
struct Description;
// describe_meaning for Phrasing::kKit (kit_phrasing.cpp).
Description describe_meaning_kit_style(const Meaning& full, phrasing::Rng& rng, ActionSet actions);
// describe_meaning for Phrasing::kCommand (command_phrasing.cpp).
Description describe_meaning_as_command(const Meaning& full, phrasing::Rng& rng, ActionSet actions);
}  // namespace jl2p
