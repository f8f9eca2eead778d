// A trained command parser with the vocabulary of keys it was trained on: reads a sentence
// into what it understood (a Meaning), how sure it is, and which words it did not know. Also the
// conversions between a corpus label and the parser's targets, shared by training and reading.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "jl2p/data/meaning.hpp"
#include "jl2p/model/command_parser.hpp"
#include "jl2p/text/lexicon.hpp"
#include "jl2p/text/vocabulary.hpp"

namespace jl2p::model {

// What the parser understood of one sentence.
struct ParsedCommand {
  std::vector<text::ReadWord> words;
  Meaning meaning;  // what it understood; attributes it read as unstated are kNone / 0
  // How sure the parser is of which actions the sentence asks, in (0, 1]: the least probable
  // of its action decisions (each clause's action, and "no more clauses" after the last).
  double confidence = 0;
  std::vector<std::string> unknown_words;  // words whose key the vocabulary lacks
  // Numbers the parser pointed at that a clause cannot take ("count 2.5 is not a whole
  // number", "a duration of 0 s"), each naming the words.
  std::vector<std::string> problems;
};

// The parser's input for read words: key ids (kUnk for an unknown key) and number values.
ParserInput parser_input(const std::vector<text::ReadWord>& words, const text::Vocabulary& keys);

// The targets for a stated meaning read as `words`: nothing when a stated count or duration is
// not the value of any number token (the words cannot say it), or for more than kParserSlots
// clauses. An empty meaning is "no clause" in every slot.
std::optional<ParserTarget> parser_target(const Meaning& stated,
                                          const std::vector<text::ReadWord>& words);

// The meaning the outputs say (each head's most probable class; a pointer's word when it is
// likelier than none), its confidence, and the problems of its numbers.
ParsedCommand decode_parse(const ParserOutput& output, std::vector<text::ReadWord> words);

class CommandReader {
 public:
  // `params` must be the parser's layout (InputError otherwise).
  CommandReader(const CommandParser& parser, const ParameterBuffer<float>& params,
                const text::Vocabulary& keys, const text::Lexicon& lexicon);

  // InputError naming `where` for a sentence text::tokenize refuses.
  ParsedCommand read(std::string_view sentence, const std::string& where) const;
  std::vector<ParsedCommand> read(const std::vector<std::string>& sentences,
                                  const std::string& where) const;

  const text::Vocabulary& keys() const { return keys_; }

 private:
  const CommandParser& parser_;
  const ParameterBuffer<float>& params_;
  const text::Vocabulary& keys_;
  const text::Lexicon& lexicon_;
};

// At most this many words in a sentence the reader reads.
inline constexpr std::size_t kMaxCommandWords = 64;

}  // namespace jl2p::model
