// `jl2p eval-commands`: models on a list of commands written by hand, a list of sentences they
// must refuse and a list of sentences of a kind (jl2p/eval/command_list.hpp). The report on
// stdout, or in --out.
#include <iostream>

#include "command_registry.hpp"
#include "jl2p/eval/command_list.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {

void register_eval_commands_command(CommandRegistry& registry) {
  auto models = std::make_shared<std::vector<std::string>>();
  auto commands = std::make_shared<std::string>();
  auto refusals = std::make_shared<std::string>();
  auto kinds = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  CLI::App& app = registry.add(
      "eval-commands",
      "How models follow a list of commands written by hand (SENTENCE<TAB>MEANING lines), "
      "refuse a list of sentences they cannot do, and show the action of sentences of a kind",
      [=] {
        const Overwrite overwrite = *force ? Overwrite::kReplace : Overwrite::kRefuse;
        if (commands->empty() && kinds->empty())
          throw InputError("eval-commands", "give --commands, --kinds or both");
        if (commands->empty() && !refusals->empty())
          throw InputError("--refuse", "needs --commands (the refusals are reported with them)");
        if (!out->empty()) check_output_file(*out, overwrite);
        const std::vector<eval::ListedCommand> listed = commands->empty()
                                                            ? std::vector<eval::ListedCommand>()
                                                            : eval::read_command_list(*commands);
        const std::vector<std::string> refuse =
            refusals->empty() ? std::vector<std::string>() : eval::read_sentence_list(*refusals);
        const std::vector<eval::KindSentence> of_kinds =
            kinds->empty() ? std::vector<eval::KindSentence>() : eval::read_kind_list(*kinds);
        std::vector<eval::CommandListResult> results;
        std::vector<eval::KindListResult> kind_results;
        for (const std::string& path : *models) {
          const model::TrainedModel model = model::TrainedModel::load(path);
          const std::string name = std::filesystem::path(path).stem().string();
          if (!listed.empty())
            results.push_back(eval::evaluate_command_list(model, name, listed, refuse));
          if (!of_kinds.empty())
            kind_results.push_back(eval::evaluate_kind_list(model, name, of_kinds));
        }
        std::string report = listed.empty() ? "" : eval::command_list_report(results);
        if (!of_kinds.empty())
          report += (report.empty() ? "" : "\n") + eval::kind_list_report(kind_results);
        if (out->empty()) {
          std::cout << report;
        } else {
          write_file_atomically(*out, overwrite, [&](std::ostream& o) { o << report; });
          log_info("wrote ", *out);
        }
      });
  app.add_option("--model", *models, "Model file (.jl2pmodel); repeat for more")->required();
  app.add_option("--commands", *commands, "Command list (.tsv: SENTENCE<TAB>MEANING)");
  app.add_option("--refuse", *refusals,
                 "Sentences a model must refuse (.txt, one a line; with --commands)");
  app.add_option("--kinds", *kinds,
                 "Sentences of a kind (.tsv: KIND<TAB>ID<TAB>SENTENCE, KIND an action): whether "
                 "the model understands and shows that action");
  app.add_option("--out", *out, "Write the report (Markdown) here instead of stdout");
  app.add_flag("--force", *force, "Replace --out if it exists");
}

}  // namespace jl2p::cli
