// wetdem plot: overlays the curves of one or more CSV results (`wetdem run`, `fit --curve`, references) in
// one gnuplot figure, PNG or SVG by the output's extension. The script (with its data inline) is written
// beside the figure as <out>.gp, so the figure can be restyled and redrawn with `gnuplot <out>.gp`. Plots
// never gate.
#include "commands/registry.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_table.hpp"
#include "process.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace wetdem::cli {

namespace {
struct PlotOptions {
  std::vector<std::string> files;
  std::vector<std::string> labels;
  std::string x = "suction_kPa";
  std::vector<std::string> y{"saturation"};
  std::string out;
  std::string title;
  bool linear_x = false;
  bool log_y = false;
};

// A column of the table by name, or one derived from an SI column by a unit the CLI and the scenes share:
// <name>_kPa from <name>_Pa, and suction_kPa from head_cm (1 cm of water = 98.0665 Pa).
std::vector<double> column_values(const io::CsvTable& t, const std::string& name) {
  if (t.has_column(name)) return t.numbers(name);
  const std::string kpa = "_kPa";
  if (name.size() > kpa.size() && name.ends_with(kpa)) {
    const std::string stem = name.substr(0, name.size() - kpa.size());
    double factor = 0.0;
    std::string source;
    if (t.has_column(stem + "_Pa")) {
      source = stem + "_Pa";
      factor = 1e-3;
    } else if (stem == "suction" && t.has_column("head_cm")) {
      source = "head_cm";
      factor = 98.0665e-3;
    }
    if (!source.empty()) {
      std::vector<double> v = t.numbers(source);
      for (double& value : v)
        value *= factor;
      return v;
    }
  }
  std::string present;
  for (const auto& c : t.columns())
    present += (present.empty() ? "" : ", ") + c;
  throw InputError(t.source() + ": no column '" + name + "' (nor one it derives from, e.g. " + name +
                   " from its _Pa column); columns: " + present);
}

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A name as a gnuplot single-quoted string ('' is one quote).
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string axis_label(const std::string& column) {
  if (column == "suction_kPa") return "matric suction (kPa)";
  if (column == "suction_Pa") return "matric suction (Pa)";
  if (column == "saturation") return "degree of saturation S_r (-)";
  if (column == "suction_stress_Pa") return "suction stress (Pa)";
  if (column == "suction_stress_kPa") return "suction stress (kPa)";
  if (column == "mean_fusion_number") return "mean fusion number Me (-)";
  return column;
}

std::string terminal_for(const std::filesystem::path& out) {
  const std::string ext = out.extension().string();
  if (ext == ".svg") return "set terminal svg size 900,620 dynamic font 'sans,12'\n";
  if (ext == ".png")
    return "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n  set terminal pngcairo size 900,620 font "
           "',11'\n"
           "} else {\n  set terminal png size 900,620\n}\n";
  throw InputError("--out " + out.string() + ": the extension says the format; allowed: .png, .svg");
}

// The script's data blocks and plot command (everything after the output is set).
std::string plot_body(const PlotOptions& o) {
  std::ostringstream gp, plots;
  int block = 0;
  for (std::size_t i = 0; i < o.files.size(); ++i) {
    const io::CsvTable t = io::CsvTable::read(o.files[i]);
    const std::vector<double> x = column_values(t, o.x);
    const std::string name =
        i < o.labels.size() ? o.labels[i] : std::filesystem::path(o.files[i]).stem().string();
    for (const auto& ycol : o.y) {
      const std::vector<double> y = column_values(t, ycol);
      const std::string id = "$d" + std::to_string(++block);
      gp << id << " << EOD\n";
      for (std::size_t r = 0; r < x.size(); ++r)
        if (!(x[r] <= 0.0 && !o.linear_x)) gp << shortest(x[r]) << ' ' << shortest(y[r]) << '\n';
      gp << "EOD\n";
      const std::string title = o.y.size() > 1 ? name + ": " + ycol : name;
      // a dense curve (a fit's, a closed form's) as a line; a run's points as points joined by a line
      const char* style = x.size() > 60 ? "lines lw 2" : "linespoints pt 7 ps 0.6";
      plots << (block > 1 ? ", \\\n     " : "plot ") << id << " using 1:2 with " << style << " title "
            << quoted(title);
    }
  }
  return gp.str() + plots.str() + "\nunset output\n";
}

std::string plot_script(const PlotOptions& o, const std::filesystem::path& figure, const std::string& body) {
  std::ostringstream s;
  s << "# wetdem plot: " << o.y.size() << " column(s) of " << o.files.size() << " file(s) against " << o.x
    << "; redraw with `gnuplot " << figure.filename().string() << ".gp`\n"
    << terminal_for(o.out) << "set output " << quoted(figure.string()) << "\n"
    << "set encoding utf8\nset grid\nset key outside right top box opaque\n"
    << "set xlabel " << quoted(axis_label(o.x)) << "\n"
    << "set ylabel " << quoted(o.y.size() == 1 ? axis_label(o.y.front()) : std::string("value")) << "\n";
  if (!o.title.empty()) s << "set title " << quoted(o.title) << " noenhanced\n";
  if (!o.linear_x) s << "set logscale x\nset format x '%g'\n";
  if (o.log_y) s << "set logscale y\nset format y '%g'\n";
  if (o.y.size() == 1 && o.y.front() == "saturation") s << "set yrange [0:1.05]\n";
  return s.str() + body;
}

int run_plot(const PlotOptions& o) {
  const std::filesystem::path figure = std::filesystem::absolute(o.out); // gnuplot runs in its folder
  const std::filesystem::path script = figure.string() + ".gp";
  // The figure is drawn to a temporary name and renamed: an interrupted gnuplot leaves no half-written file.
  io::AtomicFile target(figure);
  const std::filesystem::path temporary = target.temporary();
  const std::string body = plot_body(o);
  io::write_text_atomically(script, plot_script(o, figure, body));
  io::write_text_atomically(temporary.string() + ".gp", plot_script(o, temporary, body));
  const std::filesystem::path dir = figure.parent_path();
  const std::string log = (dir / (figure.filename().string() + ".log")).string();
  const int rc = verification::run_process({"gnuplot", temporary.string() + ".gp"}, dir.string(), log);
  std::filesystem::remove(temporary.string() + ".gp");
  if (rc == 127) throw InputError("gnuplot not found on PATH (Debian: apt-get install gnuplot-nox)");
  if (rc != 0 || !std::filesystem::exists(temporary) || std::filesystem::file_size(temporary) == 0)
    throw InputError("gnuplot failed on " + script.string() + " (exit " + std::to_string(rc) + "); see " +
                     log);
  target.commit();
  std::filesystem::remove(log);
  std::cout << "plot " << o.out << " (gnuplot script " << o.out << ".gp)\n";
  return 0;
}

void add_plot_command(CLI::App& app, Action& action) {
  auto [sub, o] = add_command<PlotOptions>(
      app, action, run_plot, "plot",
      "Overlay the curves of CSV results (wetdem run, fit --curve, references) with gnuplot: PNG or SVG");
  add_input_file(sub, "results", o->files, "CSV files with a header (columns by name), one series per file");
  sub->add_option("--x", o->x,
                  "Column on the x axis; <name>_kPa is derived from <name>_Pa (and suction_kPa from head_cm)")
      ->capture_default_str();
  sub->add_option("--y", o->y,
                  "Column(s) on the y axis: saturation (-), suction_stress_Pa or suction_stress_kPa, "
                  "water_content, volumetric_water_content, mean_fusion_number, porosity, ...")
      ->capture_default_str();
  add_output_file(sub, o->out, "Figure file: .png or .svg (the gnuplot script goes beside it, <out>.gp)");
  sub->add_option("--label", o->labels, "Legend entry per file, in order (default: the file's stem)");
  sub->add_option("--title", o->title, "Figure title");
  sub->add_flag("--linear-x", o->linear_x,
                "Linear x axis (default: logarithmic, points with x <= 0 left out)");
  sub->add_flag("--log-y", o->log_y, "Logarithmic y axis");
}

const Registrar registrar{"plot", add_plot_command};
} // namespace

} // namespace wetdem::cli
