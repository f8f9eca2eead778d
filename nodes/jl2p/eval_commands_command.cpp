// `jl2p eval-commands`: models on a list of commands written by hand and a list of sentences
// they must refuse (jl2p/eval/command_list.hpp). The report on stdout, or in --out.
#include <iostream>

#include "command_registry.hpp"
#include "jl2p/eval/command_list.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/log.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {

void register_eval_commands_command(CommandRegistry& registry) {
  auto models = std::make_shared<std::vector<std::string>>();
  auto commands = std::make_shared<std::string>();
  auto refusals = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  CLI::App& app = registry.add(
      "eval-commands",
      "How models follow a list of commands written by hand (SENTENCE<TAB>MEANING lines) and "
      "refuse a list of sentences they cannot do",
      [=] {
        const Overwrite overwrite = *force ? Overwrite::kReplace : Overwrite::kRefuse;
        if (!out->empty()) check_output_file(*out, overwrite);
        const std::vector<eval::ListedCommand> listed = eval::read_command_list(*commands);
        const std::vector<std::string> refuse =
            refusals->empty() ? std::vector<std::string>() : eval::read_sentence_list(*refusals);
        std::vector<eval::CommandListResult> results;
        for (const std::string& path : *models) {
          const model::TrainedModel model = model::TrainedModel::load(path);
          results.push_back(eval::evaluate_command_list(
              model, std::filesystem::path(path).stem().string(), listed, refuse));
        }
        const std::string report = eval::command_list_report(results);
        if (out->empty()) {
          std::cout << report;
        } else {
          write_file_atomically(*out, overwrite, [&](std::ostream& o) { o << report; });
          log_info("wrote ", *out);
        }
      });
  app.add_option("--model", *models, "Model file (.jl2pmodel); repeat for more")->required();
  app.add_option("--commands", *commands, "Command list (.tsv: SENTENCE<TAB>MEANING)")->required();
  app.add_option("--refuse", *refusals, "Sentences a model must refuse (.txt, one a line)");
  app.add_option("--out", *out, "Write the report (Markdown) here instead of stdout");
  app.add_flag("--force", *force, "Replace --out if it exists");
}

}  // namespace jl2p::cli
