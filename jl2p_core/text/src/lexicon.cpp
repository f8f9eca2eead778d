#include "jl2p/text/lexicon.hpp"

#include <libstemmer.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <map>
#include <mutex>
#include <optional>

#include "jl2p/text/tokenizer.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::text {

struct Stemmer::State {
  std::mutex mutex;  // an sb_stemmer keeps its result in itself
  sb_stemmer* stemmer = nullptr;
};

Stemmer::Stemmer() : state_(std::make_unique<State>()) {
  state_->stemmer = sb_stemmer_new("english", "UTF_8");
  if (state_->stemmer == nullptr)
    throw RuntimeError("libstemmer", "has no English stemmer (install Debian's libstemmer0d)");
}

Stemmer::~Stemmer() {
  sb_stemmer_delete(state_->stemmer);
}

std::string Stemmer::stem(std::string_view word) const {
  const std::lock_guard lock(state_->mutex);
  const sb_symbol* stemmed =
      sb_stemmer_stem(state_->stemmer, reinterpret_cast<const sb_symbol*>(word.data()),
                      static_cast<int>(word.size()));
  if (stemmed == nullptr) throw RuntimeError("libstemmer", "out of memory");
  return std::string(reinterpret_cast<const char*>(stemmed),
                     static_cast<std::size_t>(sb_stemmer_length(state_->stemmer)));
}

// A sense of one of the corpus's action verbs: a word WordNet may map others onto.
struct Lexicon::Anchor {
  std::uint32_t synset = 0;
  std::string word;
};

namespace {

// The action verbs of the corpus's templates and the WordNet 3.0 sense (1-based) each means. A
// phrasal verb ("pick_up") is looked up whole and anchors its verb ("pick"), the word the
// templates' vocabulary holds. Where two anchors share a synset the first listed wins.
// Raising the arms is raise 2 ("raise from a lower to a higher position; raise your hands") and
// raise 8 (= lift 3, "move upwards; lift one's eyes"); lifting a load is lift 2 ("take hold of
// something and move it to a different location; lift the box onto the table"). The arm, trunk
// and head actions, in the senses of their motions: point 1 ("indicate a place, direction,
// person, or thing"), reach 3 ("move forward or upward in order to touch"), pick up 1 ("take and
// lift upward") and 2 ("take up by hand"), wipe 1 ("rub with a circular motion"), throw 1
// ("propel through the air"), punch 1 ("deliver a quick blow to"), clap 4 ("clap one's hands
// together") and 3 (= applaud), stretch 2 ("extend one's limbs or muscles, or the entire body"),
// bend 4 ("bend one's back forward from the waist on down"; also crouch and stoop), sit 3 ("take
// a seat") and 1 ("be seated"), stand up 1 ("rise to one's feet"; also arise, rise, get up), nod 2
// ("lower and raise the head"), look 1 ("perceive with attention; direct one's gaze towards").
struct AnchorSense {
  const char* lemma;
  int sense;
};
constexpr std::array<AnchorSense, 43> kAnchorSenses = {{
    {"walk", 1},    {"step", 1},   {"step", 6},   {"march", 3}, {"jog", 3},      {"jog", 4},
    {"run", 1},     {"sprint", 1}, {"stroll", 1}, {"turn", 1},  {"rotate", 1},   {"circle", 2},
    {"jump", 1},    {"hop", 1},    {"hop", 6},    {"wave", 1},  {"raise", 2},    {"raise", 8},
    {"kick", 1},    {"kick", 3},   {"squat", 1},  {"kneel", 1}, {"bow", 1},      {"bow", 3},
    {"stand", 1},   {"remain", 2}, {"point", 1},  {"reach", 3}, {"pick_up", 1},  {"pick_up", 2},
    {"lift", 2},    {"wipe", 1},   {"throw", 1},  {"punch", 1}, {"clap", 4},     {"clap", 3},
    {"stretch", 2}, {"bend", 4},   {"sit", 3},    {"sit", 1},   {"stand_up", 1}, {"nod", 2},
    {"look", 1},
}};

// The first three verb senses of a word are the ones a command means.
constexpr std::size_t kSensesLooked = 3;

const std::map<std::string_view, int>& number_words() {
  static const std::map<std::string_view, int> words = {
      {"zero", 0},     {"one", 1},      {"two", 2},        {"three", 3},     {"four", 4},
      {"five", 5},     {"six", 6},      {"seven", 7},      {"eight", 8},     {"nine", 9},
      {"ten", 10},     {"eleven", 11},  {"twelve", 12},    {"thirteen", 13}, {"fourteen", 14},
      {"fifteen", 15}, {"sixteen", 16}, {"seventeen", 17}, {"eighteen", 18}, {"nineteen", 19},
      {"twenty", 20},  {"thirty", 30},  {"forty", 40},     {"fifty", 50},    {"sixty", 60},
      {"seventy", 70}, {"eighty", 80},  {"ninety", 90}};
  return words;
}

// Multipliers that close a group: "two thousand", "a million".
double scale_of(std::string_view word) {
  return word == "thousand" ? 1e3 : word == "million" ? 1e6 : word == "billion" ? 1e9 : 0;
}

bool is_number_word(std::string_view word) {
  return number_words().contains(word) || word == "hundred" || scale_of(word) > 0;
}

std::optional<double> digits_value(std::string_view token) {
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

// "don't" -> "do", "not"; "let's" -> "let", "us"; "robot's" -> "robot"; "you're" -> "you",
// "are"; a token of digits then letters ("90degree", "5s") -> the digits, the letters.
std::vector<std::string> split_token(const std::string& token) {
  static const std::map<std::string_view, std::vector<std::string>> kWhole = {
      {"can't", {"can", "not"}},
      {"won't", {"will", "not"}},
      {"let's", {"let", "us"}},
      {"shan't", {"shall", "not"}},
      {"i'm", {"i", "am"}}};
  if (const auto found = kWhole.find(token); found != kWhole.end()) return found->second;
  static const std::array<std::pair<std::string_view, std::string_view>, 6> kEndings = {
      {{"n't", "not"},
       {"'re", "are"},
       {"'ll", "will"},
       {"'d", "would"},
       {"'ve", "have"},
       {"'s", ""}}};
  for (const auto& [ending, word] : kEndings) {
    if (token.size() > ending.size() && token.ends_with(ending)) {
      std::vector<std::string> parts = {token.substr(0, token.size() - ending.size())};
      if (!word.empty()) parts.emplace_back(word);
      return parts;
    }
  }
  if (const std::size_t apostrophe = token.find('\''); apostrophe != std::string::npos)
    return {token.substr(0, apostrophe), token.substr(apostrophe + 1)};
  std::size_t digits = 0;
  while (digits < token.size() &&
         ((token[digits] >= '0' && token[digits] <= '9') || token[digits] == '.'))
    ++digits;
  if (digits > 0 && digits < token.size() && digits_value(token.substr(0, digits)))
    return {token.substr(0, digits), token.substr(digits)};
  return {token};
}

// The number phrase that starts at words[i] ("twenty five", "a hundred and eighty", "two and
// a half", "2.5", "twice"), if any: its value and how many words it spans.
std::optional<std::pair<double, std::size_t>> number_at(const std::vector<std::string>& words,
                                                        std::size_t i) {
  const auto word = [&](std::size_t k) -> std::string_view {
    return k < words.size() ? std::string_view(words[k]) : std::string_view();
  };
  if (const auto value = digits_value(word(i))) return std::make_pair(*value, std::size_t{1});
  if (word(i) == "once") return std::make_pair(1.0, std::size_t{1});
  if (word(i) == "twice") return std::make_pair(2.0, std::size_t{1});
  if (word(i) == "thrice") return std::make_pair(3.0, std::size_t{1});
  if (word(i) == "single") return std::make_pair(1.0, std::size_t{1});  // "a single jump"
  std::size_t k = i;
  if (word(k) == "a" && (word(k + 1) == "hundred" || scale_of(word(k + 1)) > 0)) ++k;
  if (!is_number_word(word(k))) return std::nullopt;
  double total = 0;    // thousands and hundreds already closed
  double current = 0;  // the group being read
  int last = -1;       // 0 unit, 1 ten, 2 hundred: what the previous word was
  while (k < words.size()) {
    const std::string_view w = word(k);
    if (const auto found = number_words().find(w); found != number_words().end()) {
      const int kind = found->second < 20 ? 0 : 1;
      // "twenty five" continues; "two three" or "twenty thirty" do not.
      if (last == 0 || (last == 1 && kind == 1)) break;
      current += found->second;
      last = kind;
    } else if (w == "hundred" && last != 2) {
      current = (current == 0 ? 1 : current) * 100;
      last = 2;
    } else if (scale_of(w) > 0) {
      total += (current == 0 ? 1 : current) * scale_of(w);
      current = 0;
      last = 2;
    } else if (w == "and" && last >= 0 && is_number_word(word(k + 1)) && last == 2) {
      // "a hundred and eighty"
    } else if (w == "and" && last >= 0 && word(k + 1) == "a" && word(k + 2) == "half") {
      current += 0.5;
      k += 3;
      break;
    } else {
      break;
    }
    ++k;
  }
  return std::make_pair(total + current, k - i);
}

std::string number_key(double value) {
  if (value == 90) return "<num:90>";
  if (value == 180) return "<num:180>";
  if (value == 360) return "<num:360>";
  return value == std::floor(value) ? "<num:int>" : "<num:frac>";
}

}  // namespace

Lexicon::Lexicon(const WordNet& wordnet) : wordnet_(wordnet) {
  for (const AnchorSense& anchor : kAnchorSenses) {
    const std::vector<std::uint32_t> senses = wordnet_.verb_senses(anchor.lemma);
    if (static_cast<int>(senses.size()) < anchor.sense) {
      throw RuntimeError((wordnet_.dir() / "index.verb").string(),
                         "has no sense " + std::to_string(anchor.sense) + " of the verb '" +
                             anchor.lemma + "': not WordNet 3.0 (install Debian's wordnet-base)");
    }
    const std::string_view lemma = anchor.lemma;
    anchors_.push_back({senses[static_cast<std::size_t>(anchor.sense - 1)],
                        std::string(lemma.substr(0, lemma.find('_')))});
  }
}

Lexicon::~Lexicon() = default;

const Lexicon& Lexicon::installed() {
  static const Lexicon lexicon(WordNet::installed());
  return lexicon;
}

bool Lexicon::is_number_key(std::string_view key) {
  return key.starts_with("<num:");
}

std::string Lexicon::key(std::string_view word) const {
  std::string base(word);
  if (!wordnet_.is_lemma(word)) {
    const std::vector<std::string> bases = wordnet_.exception_bases(word);
    if (!bases.empty()) base = bases.front();
  }
  return stemmer_.stem(base);
}

std::string Lexicon::substitute(std::string_view word) const {
  const auto anchor_of = [this](std::uint32_t synset) -> const Anchor* {
    for (const Anchor& anchor : anchors_) {
      if (anchor.synset == synset) return &anchor;
    }
    return nullptr;
  };
  for (const std::string& lemma : wordnet_.verb_lemmas(word)) {
    const std::vector<std::uint32_t> senses = wordnet_.verb_senses(lemma);
    for (std::size_t s = 0; s < std::min(senses.size(), kSensesLooked); ++s) {
      if (const Anchor* anchor = anchor_of(senses[s])) return anchor->word;
      for (const std::uint32_t hypernym : wordnet_.verb_synset(senses[s]).hypernyms) {
        if (const Anchor* anchor = anchor_of(hypernym)) return anchor->word;
      }
    }
  }
  return "";
}

std::vector<ReadWord> Lexicon::read(std::string_view sentence, const std::string& where,
                                    std::size_t max_words,
                                    const std::function<bool(std::string_view key)>& known) const {
  // A sign the tokeniser would drop ("for -3 seconds") or a number that is none ("for nan
  // seconds") must not become a plain number.
  for (std::size_t i = 0; i + 1 < sentence.size(); ++i) {
    if (sentence[i] == '-' && std::isdigit(static_cast<unsigned char>(sentence[i + 1])) &&
        (i == 0 || sentence[i - 1] == ' ')) {
      std::size_t end = i + 1;
      while (end < sentence.size() &&
             (std::isdigit(static_cast<unsigned char>(sentence[end])) || sentence[end] == '.'))
        ++end;
      throw InputError(where, "'" + std::string(sentence.substr(i, end - i)) +
                                  "': a count or a duration cannot be negative");
    }
  }
  std::vector<std::string> words;
  for (const std::string& token : tokenize(sentence, where, max_words)) {
    if (token == "nan" || token == "inf" || token == "infinity")
      throw InputError(where, "'" + token + "' is not a number a count or a duration can take");
    for (std::string& part : split_token(token)) {
      if (!part.empty()) words.push_back(std::move(part));
    }
  }
  std::vector<ReadWord> read;
  for (std::size_t i = 0; i < words.size();) {
    ReadWord word;
    if (const auto number = number_at(words, i)) {
      const auto [value, span] = *number;
      for (std::size_t k = i; k < i + span; ++k) word.surface += (k > i ? " " : "") + words[k];
      word.value = value;
      word.key = number_key(value);
      i += span;
    } else {
      word.surface = words[i++];
      word.key = key(word.surface);
      if (!known(word.key)) {
        const std::string anchor = substitute(word.surface);
        if (!anchor.empty() && known(key(anchor))) {
          word.read_as = anchor;
          word.key = key(anchor);
        }
      }
    }
    read.push_back(std::move(word));
  }
  return read;
}

}  // namespace jl2p::text
