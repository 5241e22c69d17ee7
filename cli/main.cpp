// wetdem: the command line. Exit codes: 0 success, 1 a failed check, 2 bad input; errors go to stderr.
#include "commands/registry.hpp"
#include "core/errors.hpp"
#include "version_text.hpp"

#include <algorithm>
#include <iostream>

namespace wetdem::cli {
std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}
} // namespace wetdem::cli

int main(int argc, char** argv) {
  CLI::App app{
      "wetdem: wet granular DEM with capillary bridges and the Wang & Li (2015) verification harness"};
  app.set_version_flag("--version", wetdem::cli::version_text());
  app.require_subcommand(1);
  app.footer("Units: SI (m, Pa, N/m, rad) unless the option says otherwise (--diameter-mm, --suction-kPa, "
             "--contact-angle-deg; scene files: diameter_mm, suction_kPa, ...). Packings: simple_cubic (alias "
             "cubic), fcc (alias tetrahedral). Exit codes: 0 success, 1 a failed check, 2 bad input. Docs: docs/cli.md");

  wetdem::cli::Action action;
  auto& commands = wetdem::cli::command_registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& c : commands)
    c.add(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e, std::cout, std::cerr);
    return 2;
  }
  try {
    return action ? action() : 2;
  } catch (const wetdem::InputError& e) {
    std::cerr << "wetdem: error: " << e.what() << '\n';
    return 2;
  } catch (const wetdem::CheckFailure& e) {
    std::cerr << "wetdem: check failed: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "wetdem: internal error: " << e.what() << '\n';
    return 3;
  }
}
