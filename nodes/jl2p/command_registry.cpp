#include "command_registry.hpp"

namespace jl2p::cli {

CLI::App& CommandRegistry::add(const std::string& name, const std::string& description,
                               CommandAction action, CLI::App* parent) {
  CLI::App* app = (parent != nullptr ? parent : &root_)->add_subcommand(name, description);
  actions_[app] = std::move(action);
  return *app;
}

CLI::App& CommandRegistry::add_group(const std::string& name, const std::string& description) {
  CLI::App* group = root_.add_subcommand(name, description);
  group->require_subcommand(1);
  return *group;
}

const CommandAction* CommandRegistry::chosen() const {
  const CLI::App* app = &root_;
  while (true) {
    const auto parsed = app->get_subcommands();
    if (parsed.empty()) break;
    app = parsed.front();
  }
  const auto it = actions_.find(app);
  return it == actions_.end() ? nullptr : &it->second;
}

}  // namespace jl2p::cli
