// wetdem bridge-accuracy: every bridge law's relative error against young-laplace over radius ratio 1-10,
// r1 Su / gamma 1e-2-1e5, gap 0-0.95 D_rupt, theta_c 0-60 deg, as CSV, with a markdown summary on stdout.
#include "bridge/accuracy.hpp"
#include "commands/registry.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"

#include <iostream>
#include <memory>
#include <sstream>

namespace wetdem::cli {

namespace {
struct BridgeAccuracyOptions {
  std::string out;
  std::string plot;
  std::vector<std::string> laws{"table", "toroidal", "willett", "rabinovich", "mikami"};
  std::string volume_law = "toroidal";
};

// A gnuplot script: relative force and volume error against r1 Su / gamma, one point per bridge, per law.
void write_plot_script(const std::string& script, const std::string& csv,
                       const std::vector<std::string>& laws) {
  std::ostringstream gp;
  gp << "# gnuplot " << script << "  (data: " << csv << ", written by wetdem bridge-accuracy)\n"
     << "set terminal pngcairo size 1400,600\nset output '" << script << ".png'\n"
     << "set datafile separator ','\nset logscale xy\nset format y '10^{%L}'\nset key outside\n"
     << "set xlabel 'r1 Su / gamma'\nset multiplot layout 1,2\n";
  for (const char* what : {"force", "volume"}) {
    const int column = std::string(what) == "force" ? 13 : 12;
    gp << "set title 'relative " << what << " error against young-laplace'\nset ylabel '|error|'\nplot ";
    for (std::size_t i = 0; i < laws.size(); ++i)
      gp << (i ? ", " : "") << "'" << csv << "' using (strcol(1) eq '" << laws[i] << "' ? $3 * (1 + 0.04 * "
         << i << ") : NaN):($" << column << " > 0 ? $" << column << " : NaN) title '" << laws[i]
         << "' with points";
    gp << "\n";
  }
  gp << "unset multiplot\n";
  io::write_text_atomically(script, gp.str());
}

// Every argument checked before any file is opened or any work starts (issue #17: an unknown law emptied
// the --out file before it was rejected).
void check_arguments(const BridgeAccuracyOptions& o, const bridge::BridgeLawOptions& opt) {
  if (o.laws.empty()) throw InputError("--laws: give at least one law");
  for (const auto& law : o.laws)
    if (law != "table") bridge::make_bridge_law(law, opt); // InputError naming the law and the allowed ones
  if (o.volume_law != "toroidal" && o.volume_law != "young-laplace")
    throw InputError("--volume-law " + o.volume_law + ": allowed are toroidal, young-laplace");
  io::require_writable_file(o.out, "--out");
  if (!o.plot.empty()) io::require_writable_file(o.plot, "--plot");
}

int run_bridge_accuracy(const BridgeAccuracyOptions& o) {
  bridge::BridgeLawOptions opt;
  opt.volume_law = o.volume_law;
  check_arguments(o, opt);
  std::vector<bridge::AccuracyRow> all;
  std::vector<bridge::AccuracySummary> summaries;
  for (const auto& law : o.laws) {
    const auto rows = bridge::measure_accuracy(law, bridge::AccuracyGrid{}, opt);
    summaries.push_back(bridge::summarize(law, rows));
    all.insert(all.end(), rows.begin(), rows.end());
  }
  std::ostringstream csv;
  bridge::write_accuracy_csv(csv, all);
  io::write_text_atomically(o.out, csv.str());
  bridge::write_accuracy_markdown(std::cout, summaries);
  if (!o.plot.empty()) write_plot_script(o.plot, o.out, o.laws);
  return 0;
}

void add_bridge_accuracy_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<BridgeAccuracyOptions>(
      app, action, run_bridge_accuracy, "bridge-accuracy",
      "Error of each bridge law against young-laplace over the pendular domain (CSV)");
  add_output_file(sub, o->out, "Output CSV file");
  sub->add_option("--laws", o->laws, "Laws to measure")->capture_default_str();
  sub->add_option("--plot", o->plot, "Also write a gnuplot script (run: gnuplot FILE; makes FILE.png)");
  sub->add_option("--volume-law", o->volume_law,
                  "Volume law of the regression laws under suction control: toroidal or young-laplace")
      ->capture_default_str();
}

const Registrar registrar{"bridge-accuracy", add_bridge_accuracy_command};
} // namespace

} // namespace wetdem::cli
