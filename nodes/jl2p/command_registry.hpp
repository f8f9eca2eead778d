// How `jl2p` subcommands are declared: each command file has one register_*_command()
// function that adds its CLI11 subcommand, options and action; commands.cpp lists them all.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>

namespace jl2p::cli {

// Runs a chosen command. Reports failure by throwing jl2p::Error (InputError: exit 2,
// RuntimeError: exit 1); returning means success (exit 0).
using CommandAction = std::function<void()>;

class CommandRegistry {
 public:
  explicit CommandRegistry(CLI::App& root) : root_(root) {}

  // Adds `jl2p [parent] name` running `action`. Options go on the returned app.
  CLI::App& add(const std::string& name, const std::string& description, CommandAction action,
                CLI::App* parent = nullptr);
  // Adds a group such as `jl2p data` whose own subcommands do the work.
  CLI::App& add_group(const std::string& name, const std::string& description);

  // The action of the deepest subcommand given on the command line, or nullptr.
  const CommandAction* chosen() const;

 private:
  CLI::App& root_;
  std::map<const CLI::App*, CommandAction> actions_;
};

// Every subcommand of `jl2p`, registered in one place (commands.cpp).
void register_all_commands(CommandRegistry& registry);

// The commands, one file each.
void register_version_command(CommandRegistry& registry);
void register_hw_command(CommandRegistry& registry);
void register_retarget_command(CommandRegistry& registry);
void register_data_command(CommandRegistry& registry);
void register_run_command(CommandRegistry& registry);
void register_eval_command(CommandRegistry& registry);
void register_eval_commands_command(CommandRegistry& registry);
void register_ablate_command(CommandRegistry& registry);
void register_train_command(CommandRegistry& registry);
void register_generate_command(CommandRegistry& registry);
void register_plot_command(CommandRegistry& registry);
void register_robot_command(CommandRegistry& registry);
void register_render_command(CommandRegistry& registry);

}  // namespace jl2p::cli
