// wetdem: the command line. Exit codes (docs/faults.md): 0 success, 1 a failed check, 2 bad input or an
// output that cannot be written (each message names the option, file or value), 130/143 ended by
// SIGINT/SIGTERM, 3 an internal error (a bug: please report it with the command line). Errors go to stderr.
#include "commands/registry.hpp"
#include "core/errors.hpp"
#include "version_text.hpp"
#include "core/version.hpp"
#include "io/hdf5_writer.hpp"
#include "io/memory_budget.hpp"
#include "openmp_wait_policy.hpp"
#include "process.hpp"
#include "signals.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>

namespace wetdem::cli {
std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}
} // namespace wetdem::cli

int main(int argc, char** argv) {
  wetdem::cli::use_passive_openmp_wait_policy(argv); // before anything else: it may re-execute the process
  wetdem::io::set_hdf5_diagnostics(false); // before any HDF5 call (hdf5_writer.hpp); --debug-hdf5 below
  CLI::App app{
      "wetdem: wet granular DEM with capillary bridges and the Wang & Li (2015) verification harness"};
  app.set_version_flag("--version", wetdem::cli::version_text());
  app.require_subcommand(1);
  app.footer("Units: SI (m, Pa, N/m, rad) unless the option says otherwise (--diameter-mm, --suction-kPa, "
             "--contact-angle-deg; scene files: diameter_mm, suction_kPa, ...). Packings: simple_cubic (alias "
             "cubic), fcc (alias tetrahedral). Exit codes: 0 success, 1 a failed check, 2 bad input or an unwritable output, 3 a bug. Docs: docs/cli.md");
  bool debug_hdf5 = false;
  app.add_flag("--debug-hdf5", debug_hdf5,
               "Print HDF5's own diagnostic stack on a failed HDF5 call (also WETDEM_DEBUG_HDF5=1)");
  double memory_limit_gib = 0.0;
  app.add_option("--memory-limit", memory_limit_gib,
                 "GiB an input may need, estimated before allocating (default: the machine's available "
                 "memory, MemAvailable)")
      ->check(CLI::PositiveNumber);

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
  const char* env = std::getenv("WETDEM_DEBUG_HDF5");
  wetdem::io::set_hdf5_diagnostics(debug_hdf5 || (env != nullptr && std::string(env) == "1"));
  wetdem::io::set_memory_limit(memory_limit_gib * 1024.0 * 1024.0 * 1024.0);
  const bool runs_cases = app.got_subcommand("verify") || app.got_subcommand("reference");
  wetdem::cli::install_signal_handlers(runs_cases ? wetdem::cli::OnSignal::forward
                                                  : wetdem::cli::OnSignal::exit_now);
  try {
    const int rc = action ? action() : 2;
    std::cout.flush();
    if (!std::cout) { // e.g. stdout redirected to a full disk
      std::cerr << "wetdem: error: cannot write to standard output\n";
      return 2;
    }
    return rc;
  } catch (const wetdem::verification::Interrupted& e) {
    std::cerr << "wetdem: " << e.what()
              << ": the running case commands ended; finished cases keep their "
                 "results, no report was written\n";
    return 128 + e.signal;
  } catch (const wetdem::InputError& e) {
    std::cerr << "wetdem: error: " << e.what() << '\n';
    return 2;
  } catch (const wetdem::CheckFailure& e) {
    std::cerr << "wetdem: check failed: " << e.what() << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "wetdem: error: out of memory (the machine could not give what this input needs; reduce "
                 "the particle count, --points or the table grid)\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "wetdem: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wetdem: internal error (a bug: please report it with the command line): " << e.what()
              << '\n';
    return 3;
  }
}
