#include "jl2p/model/command_reader.hpp"

#include <algorithm>
#include <cmath>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

int best(const std::vector<double>& probabilities) {
  return static_cast<int>(std::max_element(probabilities.begin(), probabilities.end()) -
                          probabilities.begin());
}

// Seconds per unit of the word after a duration's number ("2 minutes"); 1 for seconds or none.
double seconds_per_unit(const std::vector<text::ReadWord>& words, std::size_t number) {
  if (number + 1 >= words.size()) return 1;
  const std::string& unit = words[number + 1].surface;
  if (unit == "minute" || unit == "minutes" || unit == "min" || unit == "mins") return 60;
  if (unit == "hour" || unit == "hours" || unit == "h") return 3600;
  if (unit == "millisecond" || unit == "milliseconds" || unit == "ms") return 1e-3;
  return 1;
}

}  // namespace

ParserInput parser_input(const std::vector<text::ReadWord>& words, const text::Vocabulary& keys) {
  ParserInput input;
  for (const text::ReadWord& word : words) {
    const std::int32_t id = keys.find(word.key);
    input.ids.push_back(id >= 0 ? id : text::Vocabulary::kUnk);
    input.values.push_back(word.value);
  }
  return input;
}

std::optional<ParserTarget> parser_target(const Meaning& stated,
                                          const std::vector<text::ReadWord>& words) {
  if (stated.clauses.size() > static_cast<std::size_t>(kParserSlots)) return std::nullopt;
  ParserTarget target;
  const auto positions_of = [&words](double value) {
    std::vector<int> positions;
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (words[i].is_number() && words[i].value == value) positions.push_back(static_cast<int>(i));
    }
    return positions;
  };
  for (std::size_t k = 0; k < stated.clauses.size(); ++k) {
    const Clause& clause = stated.clauses[k];
    SlotTarget& slot = target[k];
    for (std::size_t head = 0; head < kParserHeads; ++head) {
      slot.classes[head] = factor_class(clause, static_cast<ParserHead>(head));
      if (slot.classes[head] < 0) return std::nullopt;  // an angle the head has no class of
    }
    if (clause.count > 0) {
      slot.positions[0] = positions_of(clause.count);
      if (slot.positions[0].empty()) return std::nullopt;
    }
    if (clause.duration_s > 0) {
      slot.positions[1] = positions_of(clause.duration_s);
      if (slot.positions[1].empty()) return std::nullopt;
    }
  }
  return target;
}

ParsedCommand decode_parse(const ParserOutput& output, std::vector<text::ReadWord> words) {
  ParsedCommand parsed;
  parsed.words = std::move(words);
  parsed.confidence = 1;
  for (std::size_t k = 0; k < output.size(); ++k) {
    const SlotOutput& slot = output[k];
    const std::vector<double>& actions =
        slot.probabilities[static_cast<std::size_t>(ParserHead::kAction)];
    const int action = best(actions);
    parsed.confidence = std::min(parsed.confidence, actions[static_cast<std::size_t>(action)]);
    if (action == kNoClause) break;
    Clause clause;
    for (std::size_t head = 0; head < kParserHeads; ++head)
      set_factor_class(clause, static_cast<ParserHead>(head), best(slot.probabilities[head]));
    for (int pointer = 0; pointer < 2; ++pointer) {
      const auto& p = slot.word_probabilities[static_cast<std::size_t>(pointer)];
      if (p.empty()) continue;
      const std::size_t word = static_cast<std::size_t>(best(p));
      if (p[word] <= slot.none_probability[static_cast<std::size_t>(pointer)]) continue;
      const text::ReadWord& number = parsed.words[word];
      const std::string said = "'" + number.surface + "'";
      if (pointer == 0) {
        if (number.value != std::floor(number.value) || number.value < 1 || number.value > 1000) {
          parsed.problems.push_back("a count of " + said +
                                    " (expected a whole number from 1 to 1000)");
        } else {
          clause.count = static_cast<int>(number.value);
        }
      } else {
        const double seconds = number.value * seconds_per_unit(parsed.words, word);
        if (!(seconds > 0)) {
          parsed.problems.push_back("a duration of " + said + " (expected more than 0 s)");
        } else if (seconds > kMaxClauseSeconds) {
          parsed.problems.push_back("a duration of " + format_number(seconds) + " s (at most " +
                                    format_number(kMaxClauseSeconds) + " s)");
        } else {
          clause.duration_s = seconds;
        }
      }
    }
    parsed.meaning.clauses.push_back(clause);
  }
  return parsed;
}

CommandReader::CommandReader(const CommandParser& parser, const ParameterBuffer<float>& params,
                             const text::Vocabulary& keys, const text::Lexicon& lexicon)
    : parser_(parser), params_(params), keys_(keys), lexicon_(lexicon) {
  if (params.layout().total_size() != parser.layout()->total_size() ||
      static_cast<Index>(keys.size()) != parser.config().vocabulary_size)
    throw InputError("command reader", "weights or vocabulary do not fit the parser");
}

ParsedCommand CommandReader::read(std::string_view sentence, const std::string& where) const {
  return read(std::vector<std::string>{std::string(sentence)}, where).front();
}

std::vector<ParsedCommand> CommandReader::read(const std::vector<std::string>& sentences,
                                               const std::string& where) const {
  const auto known = [this](std::string_view key) { return keys_.find(key) >= 0; };
  std::vector<std::vector<text::ReadWord>> words;
  std::vector<ParserInput> inputs;
  for (const std::string& sentence : sentences) {
    words.push_back(lexicon_.read(sentence, where, kMaxCommandWords, known));
    inputs.push_back(parser_input(words.back(), keys_));
  }
  ParserWorkspace<float> workspace;
  const std::vector<ParserOutput> outputs = parser_.predict<float>(params_, inputs, workspace);
  std::vector<ParsedCommand> parsed;
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    ParsedCommand command = decode_parse(outputs[i], std::move(words[i]));
    for (const text::ReadWord& word : command.words) {
      if (!word.is_number() && !known(word.key)) command.unknown_words.push_back(word.surface);
    }
    parsed.push_back(std::move(command));
  }
  return parsed;
}

}  // namespace jl2p::model
