#pragma once
// How a subcommand plugs into the wetdem CLI. A file cli/commands/<name>.cpp defines
//
//   static const Registrar reg{"closed-form", [](CLI::App& app, Action& action) { ... }};
//
// whose function adds a CLI11 subcommand and, in its callback, stores the action to run once parsing
// succeeded. The action returns the exit code: 0 success, 1 a failed check, 2 bad input. InputError thrown
// anywhere (model included) becomes exit 2 with its message on stderr; CheckFailure becomes exit 1.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace wetdem::cli {

using Action = std::function<int()>;
using AddCommand = std::function<void(CLI::App&, Action&)>;

struct Command {
  std::string name;
  AddCommand add;
};

// All registered subcommands, sorted by name when the CLI is built.
std::vector<Command>& command_registry();

struct Registrar {
  Registrar(std::string name, AddCommand add) {
    command_registry().push_back({std::move(name), std::move(add)});
  }
};

// A subcommand of `parent` whose options fill one Options and which, once parsing succeeded, runs
// run(options):
//   auto [sub, o] = add_command<FitOptions>(app, action, run_fit, "fit", "Fit a water retention model ...");
//   sub->add_option("--model", o->model, "...");
template <class Options, class Run>
std::pair<CLI::App*, std::shared_ptr<Options>> add_command(CLI::App& parent, Action& action, Run run,
                                                           std::string name, std::string description) {
  auto options = std::make_shared<Options>();
  CLI::App* sub = parent.add_subcommand(std::move(name), std::move(description));
  sub->callback([&action, options, run] { action = [options, run] { return run(*options); }; });
  return {sub, options};
}

// A file the command reads (positional or option): required, and it must exist when the command line is
// parsed.
template <class T> CLI::Option* add_input_file(CLI::App* sub, std::string name, T& into, std::string doc) {
  return sub->add_option(std::move(name), into, std::move(doc))->required()->check(CLI::ExistingFile);
}

// The file the command writes, `--out`: required (io::require_writable_file checks it before any work).
template <class T> CLI::Option* add_output_file(CLI::App* sub, T& into, std::string doc) {
  return sub->add_option("--out", into, std::move(doc))->required();
}

} // namespace wetdem::cli
