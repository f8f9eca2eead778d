#include "jl2p/eval/command_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "jl2p/checker/checker.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p::eval {
namespace {

// Each line of the file with its number, comments and blank lines left out.
std::vector<std::pair<std::size_t, std::string>> content_lines(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  std::vector<std::pair<std::size_t, std::string>> lines;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    lines.emplace_back(number, line);
  }
  return lines;
}

// Each listed sentence (a ListedCommand or a KindSentence) generated at the model's own length,
// named in messages by its FILE:LINE.
template <typename Listed>
std::vector<Motion> generate_listed(model::TextToMotion& generator,
                                    const std::vector<Listed>& listed) {
  std::vector<std::string> sentences, names;
  for (const Listed& item : listed) {
    sentences.push_back(item.sentence);
    names.push_back(item.where);
  }
  return model::motions_of(generator.generate(sentences, std::nullopt, names));
}

std::string percent(std::size_t part, std::size_t whole) {
  return whole == 0 ? "-" : format_fixed(100.0 * double(part) / double(whole), 1) + "%";
}

}  // namespace

std::vector<ListedCommand> read_command_list(const std::filesystem::path& path) {
  std::vector<ListedCommand> commands;
  for (const auto& [number, line] : content_lines(path)) {
    const std::string where = path.string() + ":" + std::to_string(number);
    if (line == "command\tmeaning") continue;
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) throw InputError(where, "expected SENTENCE<TAB>MEANING");
    ListedCommand command;
    command.sentence = line.substr(0, tab);
    if (command.sentence.find_first_not_of(" ") == std::string::npos)
      throw InputError(where, "the sentence is empty");
    command.meaning = parse_description(line.substr(tab + 1), where);
    command.where = where;
    commands.push_back(std::move(command));
  }
  if (commands.empty()) throw InputError(path.string(), "no command in the list");
  return commands;
}

std::vector<std::string> read_sentence_list(const std::filesystem::path& path) {
  std::vector<std::string> sentences;
  for (const auto& [number, line] : content_lines(path)) sentences.push_back(line);
  if (sentences.empty()) throw InputError(path.string(), "no sentence in the list");
  return sentences;
}

CommandListResult evaluate_command_list(const model::TrainedModel& model, const std::string& name,
                                        const std::vector<ListedCommand>& commands,
                                        const std::vector<std::string>& refusals) {
  CommandListResult result;
  result.model = name;
  model::TextToMotion generator(model);
  const std::vector<Motion> motions = generate_listed(generator, commands);
  const bool plan = model.kind == model::ModelKind::kPlan;
  if (plan) result.parse = model::ParseAccuracy{};
  for (std::size_t i = 0; i < commands.size(); ++i) {
    CommandOutcome outcome;
    outcome.sentence = commands[i].sentence;
    outcome.expected = describe(commands[i].meaning);
    if (plan) {
      const model::CommandUnderstanding& u = generator.understandings()[i];
      outcome.understood = model::understanding_text(u);
      outcome.refused = u.refused();
      model::add_to_accuracy(*result.parse, u.parsed.meaning, commands[i].meaning);
    }
    const MeaningVerdict verdict = result.following.add(motions[i], commands[i].meaning);
    outcome.followed = verdict.satisfied && !outcome.refused;
    outcome.reason = outcome.refused ? "refused" : verdict.reason;
    ++result.commands;
    result.followed += outcome.followed;
    result.refused_commands += outcome.refused;
    result.outcomes.push_back(std::move(outcome));
  }
  result.refusal_sentences = refusals.size();
  if (plan && !refusals.empty()) {
    const std::vector<model::CommandUnderstanding> understood =
        model::understand_commands(model, refusals);
    for (std::size_t i = 0; i < refusals.size(); ++i) {
      if (understood[i].refused()) {
        ++result.refused;
      } else {
        result.not_refused.push_back(refusals[i] + " -> " +
                                     model::understanding_text(understood[i]));
      }
    }
  } else {
    result.not_refused = refusals;
  }
  return result;
}

std::vector<KindSentence> read_kind_list(const std::filesystem::path& path) {
  std::vector<KindSentence> listed;
  for (const auto& [number, line] : content_lines(path)) {
    const std::string where = path.string() + ":" + std::to_string(number);
    const std::size_t first = line.find('\t');
    const std::size_t second = first == std::string::npos ? first : line.find('\t', first + 1);
    if (second == std::string::npos) throw InputError(where, "expected KIND<TAB>ID<TAB>SENTENCE");
    KindSentence k;
    k.kind = line.substr(0, first);
    k.action = parse_action(k.kind);
    if (k.kind == "kind") continue;  // a header line
    if (!k.action) throw InputError(where, "unknown kind '" + k.kind + "': not an action");
    k.id = line.substr(first + 1, second - first - 1);
    k.sentence = line.substr(second + 1);
    k.where = where;
    if (k.sentence.find_first_not_of(" \t") == std::string::npos)
      throw InputError(where, "an empty sentence");
    listed.push_back(std::move(k));
  }
  if (listed.empty()) throw InputError(path.string(), "no sentence in the list");
  return listed;
}

namespace {

// The clauses that show `action` whatever its attributes: a stand up from any of its sources
// (a seat, the knees, the floor), the action alone otherwise.
std::vector<Clause> clauses_of_action(Action action) {
  if (action != Action::kStandUp) return {Clause{.action = action}};
  return {Clause{.action = action}, Clause{.action = action, .manner = Manner::kKnees},
          Clause{.action = action, .manner = Manner::kFloor}};
}

// Whether the plan's clause of `action` (the first) is understood and its frames show it.
std::pair<bool, bool> shown_in_plan(const model::CommandUnderstanding& u, const Motion& motion,
                                    Action action, std::string& why) {
  for (const model::PlannedClause& planned : u.plan.clauses) {
    if (planned.clause.action != action) continue;
    const MotionMeasurer measurer(motion);
    const int begin = static_cast<int>(std::floor(planned.start_s * motion.fps()));
    const int end = std::min(motion.frame_count(),
                             static_cast<int>(std::ceil(planned.end_s * motion.fps())) + 1);
    const MotionMeasurements measured = measurer.measure(begin, end);
    for (const Clause& shown : clauses_of_action(action)) {
      const CheckResult checked = check_clause(measured, shown, measurer.body());
      if (checked.satisfied) return {true, true};
      if (shown.manner == Manner::kNone) why = checked.reason;  // the plain action's reason
    }
    return {true, false};
  }
  why = model::understanding_text(u);
  return {false, false};
}

}  // namespace

KindListResult evaluate_kind_list(const model::TrainedModel& model, const std::string& name,
                                  const std::vector<KindSentence>& sentences) {
  KindListResult result;
  result.model = name;
  model::TextToMotion generator(model);
  const std::vector<Motion> motions = generate_listed(generator, sentences);
  const bool plan = model.kind == model::ModelKind::kPlan;
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    const KindSentence& k = sentences[i];
    bool understood = false, shown = false;
    std::string why = "no action of jl2p's";
    if (k.action && plan && generator.understandings()[i].refused()) {
      why = "refused: " + generator.understandings()[i].refusal;
    } else if (k.action && plan) {
      std::tie(understood, shown) =
          shown_in_plan(generator.understandings()[i], motions[i], *k.action, why);
    } else if (k.action) {
      for (const Clause& clause : clauses_of_action(*k.action)) {
        const CheckResult checked = check_meaning(motions[i], Meaning{{clause}});
        understood = shown = shown || checked.satisfied;
        if (clause.manner == Manner::kNone) why = checked.reason;
      }
    }
    for (KindOutcome* o : {&result.kinds[k.kind], &result.overall}) {
      ++o->sentences;
      o->understood += understood;
      o->shown += shown;
    }
    if (!shown) result.not_shown.push_back(k.kind + ": \"" + k.sentence + "\" -> " + why);
  }
  return result;
}

std::string kind_list_report(const std::vector<KindListResult>& results) {
  std::ostringstream out;
  out << "### Sentences of a kind: the action understood and shown\n\n";
  out << "| Model | Kind | sentences | understood | shown |\n| --- | --- | ---: | ---: | ---: |\n";
  const auto row = [&out](const std::string& model, const std::string& kind, const KindOutcome& o) {
    out << "| " << model << " | " << kind << " | " << o.sentences << " | "
        << percent(o.understood, o.sentences) << " | " << percent(o.shown, o.sentences) << " ("
        << o.shown << "/" << o.sentences << ") |\n";
  };
  for (const KindListResult& r : results) {
    row(r.model, "all", r.overall);
    for (const auto& [kind, outcome] : r.kinds) row(r.model, kind, outcome);
  }
  for (const KindListResult& r : results) {
    out << "\n#### " << r.model << ": sentences whose action was not shown\n\n";
    for (const std::string& s : r.not_shown) out << "- " << s << "\n";
  }
  return out.str();
}

std::string command_list_report(const std::vector<CommandListResult>& results) {
  std::ostringstream out;
  out << "### Commands written by hand: followed, understood, refused\n\n";
  out << "| Model | followed | meaning read exactly | in-scope refused | out-of-scope refused |\n";
  out << "| --- | ---: | ---: | ---: | ---: |\n";
  for (const CommandListResult& r : results) {
    out << "| " << r.model << " | " << percent(r.followed, r.commands) << " (" << r.followed << "/"
        << r.commands << ") | "
        << (r.parse ? percent(r.parse->exact, r.parse->sentences) : std::string("-")) << " | "
        << percent(r.refused_commands, r.commands) << " | "
        << percent(r.refused, r.refusal_sentences) << " (" << r.refused << "/"
        << r.refusal_sentences << ") |\n";
  }
  for (const CommandListResult& r : results) {
    out << "\n#### " << r.model << ": commands not followed\n\n";
    for (const CommandOutcome& o : r.outcomes) {
      if (o.followed) continue;
      out << "- \"" << o.sentence << "\" (asks " << o.expected << ")"
          << (o.understood.empty() ? "" : ": " + o.understood) << ": " << o.reason << "\n";
    }
    if (!r.not_refused.empty()) {
      out << "\n#### " << r.model << ": sentences it should refuse but would play\n\n";
      for (const std::string& s : r.not_refused) out << "- " << s << "\n";
    }
  }
  return out.str();
}

}  // namespace jl2p::eval
