// `jl2p`: natural language to safe robot motion. Exit codes: 0 ok, 1 runtime failure,
// 2 bad usage or bad input; errors are one line on standard error, "jl2p: error: ...".
#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "command_registry.hpp"
#include "interrupt.hpp"
#include "jl2p/nn/kernels.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/stop_signal.hpp"
#include "jl2p/util/utf8.hpp"
#include "mpi_training_group.hpp"

namespace {

constexpr const char* kErrorPrefix = "jl2p: error: ";

// The command path the user typed so far ("jl2p data synth"), for the help hint.
std::string chosen_command_path(const CLI::App& root) {
  std::string path = root.get_name();
  const CLI::App* app = &root;
  while (!app->get_subcommands().empty()) {
    app = app->get_subcommands().front();
    path += " " + app->get_name();
  }
  return path;
}

// The exit code, settled before the error line is printed: a signal from then on (mpirun ending
// the other ranks of a failed job) keeps it and adds no line (jl2p/util/stop_signal.hpp).
int settled(jl2p::ExitCode code) {
  jl2p::settle_exit_code(static_cast<int>(code));
  return static_cast<int>(code);
}

int report_parse_error(const CLI::App& root, const CLI::ParseError& error) {
  if (error.get_exit_code() == 0) return root.exit(error);  // --help, --version
  std::string message = error.what();
  const auto extras = root.remaining();
  if (root.get_subcommands().empty() && !extras.empty()) {
    // CLI11 would say "A subcommand is required" for `jl2p fly`: name the word instead.
    const std::string& word = extras.front();
    message = (word.rfind('-', 0) == 0 ? "unknown option '" : "unknown command '") + word + "'";
  } else if (root.get_subcommands().empty()) {
    message = "no command given";
  }
  std::cerr << kErrorPrefix << jl2p::printable(message) << " (see '" << chosen_command_path(root)
            << " --help')\n";
  return static_cast<int>(jl2p::ExitCode::kBadInput);
}

// A path as a message quotes it: a long one cut to its start, with its length.
std::string quoted_path(const std::string& path) {
  constexpr std::size_t kShown = 60;
  if (path.size() <= kShown + 20) return path;
  return path.substr(0, kShown) + "... (" + std::to_string(path.size()) + " characters)";
}

// A path the system refused (a name too long for it, a folder that is a file, no permission)
// came from the user: the message names the option or argument it came from where one matches.
int report_filesystem_error(const CLI::App& root, const std::filesystem::filesystem_error& error) {
  const std::string path = error.path1().string();
  std::string where;
  for (const CLI::App* app = &root; app != nullptr && where.empty();
       app = app->get_subcommands().empty() ? nullptr : app->get_subcommands().front()) {
    for (const CLI::Option* option : app->get_options()) {
      for (const std::string& value : option->results()) {
        if (!value.empty() && path.find(value) != std::string::npos) {
          where = option->get_name();
          break;
        }
      }
      if (!where.empty()) break;
    }
  }
  const bool too_long = error.code() == std::errc::filename_too_long;
  const int code = settled(too_long ? jl2p::ExitCode::kBadInput : jl2p::ExitCode::kRuntimeFailure);
  std::cerr << kErrorPrefix << (where.empty() ? "" : where + ": ") << quoted_path(path) << ": "
            << (too_long ? "the name is too long for the file system (at most 255 bytes per "
                           "file or folder name)"
                         : error.code().message())
            << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  // Ctrl-C or a kill: exit 130 at once, no half-written file left (a command that must wind
  // down first, a motion braking, opens a StopScope).
  // Under mpirun the job's signals reach every rank: rank 0 speaks for them.
  jl2p::end_on_signals(jl2p::cli::launched_rank() == 0 ? jl2p::cli::kInterruptedLine : "");
  CLI::App app{"jl2p: natural language to safe robot motion (JL2P, Ahuja & Morency 2019)", "jl2p"};
  app.set_version_flag("--version", std::string("jl2p ") + JL2P_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "debug, info, warn, error or off")
      ->check(CLI::IsMember({"debug", "info", "warn", "warning", "error", "off"}))
      ->capture_default_str();
  bool verbose = false;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "Same as --log-level debug");
  app.add_flag("-q,--quiet", quiet, "Same as --log-level warn (no progress bars)");

  jl2p::cli::CommandRegistry registry(app);
  jl2p::cli::register_all_commands(registry);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return report_parse_error(app, error);
  }

  try {
    jl2p::set_log_level(verbose ? jl2p::LogLevel::kDebug
                        : quiet ? jl2p::LogLevel::kWarn
                                : jl2p::parse_log_level(log_level));
    // Under mpirun only `jl2p train` shares its work; any other command would run N times over
    // the same files.
    const std::string command = chosen_command_path(app);
    if (const long ranks = jl2p::cli::launched_rank_count();
        ranks > 1 && command != "jl2p train" && command != "jl2p version") {
      std::cerr << kErrorPrefix << command << ": started by mpirun with " << ranks
                << " ranks; only 'jl2p train' shares its work over ranks (run this command in one "
                   "process)\n";
      return static_cast<int>(jl2p::ExitCode::kBadInput);
    }
    jl2p::nn::kernels::active();  // a bad JL2P_KERNELS is an error before any work
    const auto* action = registry.chosen();
    if (action == nullptr) {
      std::cerr << kErrorPrefix << "no command given (see 'jl2p --help')\n";
      return static_cast<int>(jl2p::ExitCode::kBadInput);
    }
    (*action)();
    return static_cast<int>(jl2p::ExitCode::kOk);
  } catch (const jl2p::GroupError& error) {  // a training rank's: rank 0 prints it
    const int code = settled(error.exit_code());
    if (error.reported_here()) std::cerr << kErrorPrefix << jl2p::printable(error.what()) << "\n";
    return code;
  } catch (const jl2p::Error& error) {
    const int code = settled(error.exit_code());
    std::cerr << kErrorPrefix << jl2p::printable(error.what()) << "\n";  // one line, no raw bytes
    return code;
  } catch (const std::filesystem::filesystem_error& error) {
    return report_filesystem_error(app, error);
  } catch (const std::exception& error) {
    const int code = settled(jl2p::ExitCode::kRuntimeFailure);
    std::cerr << kErrorPrefix << "internal error: " << jl2p::printable(error.what()) << "\n";
    return code;
  }
}
