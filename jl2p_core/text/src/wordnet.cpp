#include "jl2p/text/wordnet.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdlib>

#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p::text {
namespace {

constexpr const char* kPackageHint = " (WordNet 3.0: install Debian's wordnet-base)";
constexpr std::array<const char*, 4> kPosNames = {"noun", "verb", "adj", "adv"};

std::string read_database_file(const std::filesystem::path& path) {
  try {
    return read_file(path);
  } catch (const InputError& e) {
    throw RuntimeError(std::string(e.what()) + kPackageHint);
  }
}

// The whitespace-separated fields of one line.
std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

std::uint32_t parse_offset(std::string_view text, int base, const std::string& where) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (error != std::errc() || end != text.data() + text.size())
    throw RuntimeError(where, "damaged line: '" + std::string(text) + "' is not a number");
  return value;
}

}  // namespace

struct WordNet::Index {
  std::string text;
  std::vector<std::size_t> lines;  // start of each lemma line, in the file's (sorted) order

  std::string_view line(std::size_t i) const {
    const std::size_t end = text.find('\n', lines[i]);
    return std::string_view(text).substr(lines[i],
                                         (end == std::string::npos ? text.size() : end) - lines[i]);
  }
  std::string_view lemma(std::size_t i) const {
    const std::string_view l = line(i);
    return l.substr(0, l.find(' '));
  }
  // The line of `lemma`, or empty.
  std::string_view find(std::string_view lemma_text) const {
    std::size_t low = 0, high = lines.size();  // binary search: the lines are sorted by lemma
    while (low < high) {
      const std::size_t middle = low + (high - low) / 2;
      if (lemma(middle) < lemma_text) {
        low = middle + 1;
      } else {
        high = middle;
      }
    }
    return low < lines.size() && lemma(low) == lemma_text ? line(low) : std::string_view();
  }
};

WordNet::WordNet(const std::filesystem::path& dir) : dir_(dir) {
  data_verb_ = read_database_file(dir / "data.verb");
  for (std::size_t p = 0; p < 4; ++p) {
    const std::string text = read_database_file(dir / (std::string(kPosNames[p]) + ".exc"));
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      const auto fields = fields_of(std::string_view(text).substr(start, end - start));
      if (fields.size() >= 2) {
        auto& bases = exceptions_[p][std::string(fields[0])];
        for (std::size_t k = 1; k < fields.size(); ++k) bases.emplace_back(fields[k]);
      }
      start = end + 1;
    }
  }
  // The index files must be there too, though they are read on first use.
  for (const char* pos : kPosNames) {
    std::error_code error;
    const auto path = dir / ("index." + std::string(pos));
    if (!std::filesystem::is_regular_file(path, error))
      throw RuntimeError(path.string(), std::string("no such file") + kPackageHint);
  }
}

WordNet::~WordNet() = default;

std::filesystem::path WordNet::default_dir() {
  const char* dir = std::getenv("JL2P_WORDNET_DIR");
  return dir != nullptr && *dir != '\0' ? std::filesystem::path(dir)
                                        : std::filesystem::path("/usr/share/wordnet");
}

const WordNet& WordNet::installed() {
  static const WordNet wordnet(default_dir());
  return wordnet;
}

const WordNet::Index& WordNet::index(PartOfSpeech pos) const {
  const auto p = static_cast<std::size_t>(pos);
  std::call_once(index_once_[p], [&] {
    auto index = std::make_unique<Index>();
    index->text = read_database_file(dir_ / ("index." + std::string(kPosNames[p])));
    std::size_t start = 0;
    while (start < index->text.size()) {
      const std::size_t end = std::min(index->text.find('\n', start), index->text.size());
      if (end > start && index->text[start] != ' ') index->lines.push_back(start);
      start = end + 1;
    }
    indexes_[p] = std::move(index);
  });
  return *indexes_[p];
}

bool WordNet::is_lemma(std::string_view word, PartOfSpeech pos) const {
  return !index(pos).find(word).empty();
}

bool WordNet::is_lemma(std::string_view word) const {
  for (const auto pos : {PartOfSpeech::kNoun, PartOfSpeech::kVerb, PartOfSpeech::kAdjective,
                         PartOfSpeech::kAdverb}) {
    if (is_lemma(word, pos)) return true;
  }
  return false;
}

std::vector<std::string> WordNet::exception_bases(std::string_view word) const {
  std::vector<std::string> bases;
  for (const std::size_t p : {1, 0, 2, 3}) {  // verbs first
    const auto found = exceptions_[p].find(std::string(word));
    if (found == exceptions_[p].end()) continue;
    for (const std::string& base : found->second) {
      if (std::find(bases.begin(), bases.end(), base) == bases.end()) bases.push_back(base);
    }
  }
  return bases;
}

std::vector<std::string> WordNet::verb_lemmas(std::string_view word) const {
  std::vector<std::string> lemmas;
  const auto add = [&](const std::string& lemma) {
    if (is_lemma(lemma, PartOfSpeech::kVerb) &&
        std::find(lemmas.begin(), lemmas.end(), lemma) == lemmas.end())
      lemmas.push_back(lemma);
  };
  if (const auto found = exceptions_[1].find(std::string(word)); found != exceptions_[1].end()) {
    for (const std::string& base : found->second) add(base);
  }
  add(std::string(word));
  static const std::array<std::pair<std::string_view, std::string_view>, 8> kRules = {
      {{"s", ""},
       {"ies", "y"},
       {"es", "e"},
       {"es", ""},
       {"ed", "e"},
       {"ed", ""},
       {"ing", "e"},
       {"ing", ""}}};
  for (const auto& [ending, replacement] : kRules) {
    if (word.size() > ending.size() && word.ends_with(ending))
      add(std::string(word.substr(0, word.size() - ending.size())) + std::string(replacement));
  }
  return lemmas;
}

std::vector<std::uint32_t> WordNet::verb_senses(std::string_view lemma) const {
  const std::string_view line = index(PartOfSpeech::kVerb).find(lemma);
  if (line.empty()) return {};
  const std::string where = (dir_ / "index.verb").string();
  const auto fields = fields_of(line);
  // lemma pos synset_cnt p_cnt [ptr_symbol x p_cnt] sense_cnt tagsense_cnt offsets...
  if (fields.size() < 4) throw RuntimeError(where, "damaged line for '" + std::string(lemma) + "'");
  const std::uint32_t synsets = parse_offset(fields[2], 10, where);
  const std::uint32_t pointers = parse_offset(fields[3], 10, where);
  const std::size_t first = 4 + pointers + 2;
  if (fields.size() != first + synsets)
    throw RuntimeError(where, "damaged line for '" + std::string(lemma) + "'");
  std::vector<std::uint32_t> offsets;
  for (std::size_t i = first; i < fields.size(); ++i)
    offsets.push_back(parse_offset(fields[i], 10, where));
  return offsets;
}

WordNet::VerbSynset WordNet::verb_synset(std::uint32_t offset) const {
  const std::string where = (dir_ / "data.verb").string();
  if (offset >= data_verb_.size() || (offset > 0 && data_verb_[offset - 1] != '\n'))
    throw RuntimeError(where, "no synset at offset " + std::to_string(offset));
  const std::size_t end = std::min(data_verb_.find('\n', offset), data_verb_.size());
  std::string_view line = std::string_view(data_verb_).substr(offset, end - offset);
  line = line.substr(0, line.find('|'));
  const auto fields = fields_of(line);
  // offset lex_filenum ss_type w_cnt (hex) [word lex_id] x w_cnt p_cnt [symbol offset pos st]...
  const auto damaged = [&] {
    return RuntimeError(where, "damaged synset at offset " + std::to_string(offset));
  };
  if (fields.size() < 4 || parse_offset(fields[0], 10, where) != offset) throw damaged();
  VerbSynset synset;
  synset.offset = offset;
  const std::uint32_t words = parse_offset(fields[3], 16, where);
  std::size_t i = 4;
  for (std::uint32_t w = 0; w < words; ++w, i += 2) {
    if (i >= fields.size()) throw damaged();
    std::string lemma(fields[i]);
    std::transform(lemma.begin(), lemma.end(), lemma.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    synset.lemmas.push_back(std::move(lemma));
  }
  if (i >= fields.size()) throw damaged();
  const std::uint32_t pointers = parse_offset(fields[i++], 10, where);
  for (std::uint32_t p = 0; p < pointers; ++p, i += 4) {
    if (i + 3 >= fields.size()) throw damaged();
    if ((fields[i] == "@" || fields[i] == "@i") && fields[i + 2] == "v")
      synset.hypernyms.push_back(parse_offset(fields[i + 1], 10, where));
  }
  return synset;
}

}  // namespace jl2p::text
