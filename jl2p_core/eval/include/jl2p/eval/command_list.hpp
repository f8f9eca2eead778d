// `jl2p eval-commands`: a model on a list of commands written by hand (sentences with what
// each asks, no motion), and on a list of sentences it must refuse. For each command: what the
// model understood (a plan model), whether it refused it, and whether its motion does what the
// command asks (the command-following checker). How well a model follows commands as people
// give them, beyond any corpus's templates.
//
// Command list (.tsv): lines "SENTENCE<TAB>MEANING", MEANING in describe()'s notation
// (jl2p/data/meaning.hpp); '#' starts a comment line; a header line "command<TAB>meaning" is
// skipped. Refusal list (.txt): one sentence a line, '#' comments. Kind list (.tsv): lines
// "KIND<TAB>ID<TAB>SENTENCE" (what bench/kit_action_sentences.py writes), KIND an action's name:
// real sentences known only to ask for an action of that kind among whatever else they say.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/data/meaning.hpp"
#include "jl2p/eval/command_following.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/training/parser_training.hpp"

namespace jl2p::eval {

struct ListedCommand {
  std::string sentence;
  Meaning meaning;
  std::string where;  // "FILE:LINE"
};

// InputError naming FILE:LINE for a line without a tab, a bad meaning or an empty sentence, and
// for a list with no command.
std::vector<ListedCommand> read_command_list(const std::filesystem::path& path);
// The sentences of a refusal list; InputError for a list with none.
std::vector<std::string> read_sentence_list(const std::filesystem::path& path);

struct CommandOutcome {
  std::string sentence;
  std::string expected;    // describe(meaning)
  std::string understood;  // a plan model's reading (model::understanding_text), else ""
  bool refused = false;
  bool followed = false;  // the motion passes the checker (a refused command does not)
  std::string reason;     // the checker's reason, or the refusal
};

struct CommandListResult {
  std::string model;
  CommandFollowing following;              // of the commands the model did not refuse... and all
  std::size_t commands = 0, followed = 0;  // followed counts refused commands as not followed
  std::size_t refused_commands = 0;        // in-scope commands refused
  std::optional<model::ParseAccuracy> parse;
  std::size_t refusal_sentences = 0, refused = 0;  // of the refusal list
  std::vector<std::string> not_refused;            // refusal-list sentences it would play
  std::vector<CommandOutcome> outcomes;            // per command, in list order
};

struct KindSentence {
  std::string kind;  // as listed
  std::optional<Action> action;
  std::string id, sentence;
  std::string where;  // "FILE:LINE"
};
// InputError naming FILE:LINE for a line without three tab-separated fields, with a kind that
// is no action's name or with an empty sentence, and for a list with none. A header line
// "kind<TAB>..." is skipped.
std::vector<KindSentence> read_kind_list(const std::filesystem::path& path);

// Per kind: its sentences, those whose plan has a clause of the kind (understood), and those
// whose motion shows it there (shown: the clause's own frames pass the checker's test of the
// action alone). A JL2P or sequence model has no plan: shown when some part of the whole motion
// passes (check_meaning of the action alone); understood is then shown.
struct KindOutcome {
  std::size_t sentences = 0, understood = 0, shown = 0;
};
struct KindListResult {
  std::string model;
  std::map<std::string, KindOutcome> kinds;  // by kind name
  KindOutcome overall;                       // a sentence of several kinds counts once per kind
  std::vector<std::string> not_shown;        // "KIND: SENTENCE -> what was understood / why"
};
KindListResult evaluate_kind_list(const model::TrainedModel& model, const std::string& name,
                                  const std::vector<KindSentence>& sentences);
// Markdown: per model and kind, sentences, understood and shown; then what was not shown.
std::string kind_list_report(const std::vector<KindListResult>& results);

// Generates every command with the model (its own durations; a plan model's refused commands
// count as not followed) and reads every refusal sentence (a JL2P or sequence model refuses
// nothing).
CommandListResult evaluate_command_list(const model::TrainedModel& model, const std::string& name,
                                        const std::vector<ListedCommand>& commands,
                                        const std::vector<std::string>& refusals);

// Markdown: a summary table of the results, then each command not followed with what the
// model understood and why it failed, then each refusal sentence the model would play.
std::string command_list_report(const std::vector<CommandListResult>& results);

}  // namespace jl2p::eval
