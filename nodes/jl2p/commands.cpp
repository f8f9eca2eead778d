// The one list of `jl2p` subcommands. A new command: write its register_*_command() in its
// own file, declare it in command_registry.hpp, add it here, to the README's command list and
// to its page in docs/.
#include "command_registry.hpp"

namespace jl2p::cli {

void register_all_commands(CommandRegistry& registry) {
  register_version_command(registry);
  register_hw_command(registry);
  register_retarget_command(registry);
  register_robot_command(registry);
  register_data_command(registry);
  register_run_command(registry);
  register_eval_command(registry);
  register_eval_commands_command(registry);
  register_ablate_command(registry);
  register_train_command(registry);
  register_generate_command(registry);
  register_plot_command(registry);
  register_render_command(registry);
}

}  // namespace jl2p::cli
