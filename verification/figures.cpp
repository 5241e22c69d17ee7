#include "figures.hpp"

#include "csv.hpp"
#include "io/atomic_file.hpp"
#include "process.hpp"

#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wetdem::verification {

namespace fs = std::filesystem;

namespace {
// gnuplot single-quoted string: '' stands for one quote.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

// References drawn as points get large open circles, so results (filled) on top of them stay visible.
std::string style(const SeriesSpec& series) {
  const std::string& s = series.style;
  if (s == "points")
    return series.data == SeriesData::reference ? "with points pt 6 ps 2" : "with points pt 7 ps 0.9";
  if (s == "linespoints") return "with linespoints pt 7 ps 0.7 lw 1.5";
  return "with lines lw 2";
}

void write_series_data(const SeriesSpec& s, const std::string& source_path, const std::string& out_path) {
  const CsvTable t = read_csv(source_path);
  const std::vector<double> x = t.numbers(s.x), y = t.numbers(s.y);
  std::ostringstream f;
  f << "# " << s.title << ": x = " << s.x << " * " << format_number(s.x_scale) << ", y = " << s.y << " * "
    << format_number(s.y_scale) << ", from " << source_path << '\n';
  for (std::size_t i = 0; i < x.size(); ++i)
    f << format_number(x[i] * s.x_scale) << ' ' << format_number(y[i] * s.y_scale) << '\n';
  io::write_text_atomically(out_path, f.str());
}
} // namespace

std::string gnuplot_script(const FigureSpec& f) {
  std::ostringstream g;
  g << "# " << f.title << "\n# Re-render: gnuplot " << f.name << ".gp (in this folder); data: " << f.name
    << ".<series>.dat (x y)\n"
    << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n  set terminal pngcairo size 900,620 font ',11'\n"
    << "} else {\n  set terminal png size 900,620\n}\n"
    << "set output " << quoted(f.name + ".png") << "\n"
    << "set title " << quoted(f.title) << " noenhanced\n"
    << "set xlabel " << quoted(f.xlabel) << " noenhanced\nset ylabel " << quoted(f.ylabel) << " noenhanced\n"
    << "set grid\nset key noenhanced top right\n";
  if (f.logx) g << "set logscale x\n";
  if (f.logy) g << "set logscale y\n";
  if (f.xrange)
    g << "set xrange [" << format_number(f.xrange->first) << ":" << format_number(f.xrange->second) << "]\n";
  if (f.yrange)
    g << "set yrange [" << format_number(f.yrange->first) << ":" << format_number(f.yrange->second) << "]\n";
  g << "plot ";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const SeriesSpec& s = f.series[i];
    g << (i ? ", \\\n     " : "") << quoted(f.name + "." + std::to_string(i + 1) + ".dat") << " using 1:2 "
      << style(s) << (s.color.empty() ? "" : " lc rgb " + quoted(s.color)) << " title " << quoted(s.title);
  }
  g << "\n";
  return g.str();
}

std::vector<FigureOutcome> render_figures(const CaseSpec& spec, const std::string& case_out,
                                          const std::string& root) {
  std::vector<FigureOutcome> out;
  const fs::path dir = fs::path(case_out) / "figures";
  fs::create_directories(dir);
  for (const FigureSpec& f : spec.figures) {
    FigureOutcome o{f.name, f.title, "", "figures/" + f.name + ".gp", ""};
    try {
      for (std::size_t i = 0; i < f.series.size(); ++i) {
        const SeriesSpec& s = f.series[i];
        const fs::path src =
            s.data == SeriesData::result ? fs::path(case_out) / s.file : fs::path(root) / s.file;
        write_series_data(s, src.string(), (dir / (f.name + "." + std::to_string(i + 1) + ".dat")).string());
      }
      io::write_text_atomically(dir / (f.name + ".gp"), gnuplot_script(f));
      fs::remove(dir / (f.name + ".png"));
      const int rc = run_process({"gnuplot", f.name + ".gp"}, dir.string(), (dir / "gnuplot.log").string());
      if (rc == 0 && fs::exists(dir / (f.name + ".png")))
        o.png = "figures/" + f.name + ".png";
      else
        o.message = rc == 127 ? "gnuplot could not be run (install gnuplot-nox)"
                              : "gnuplot exited with " + std::to_string(rc) + " (see figures/gnuplot.log)";
    } catch (const std::exception& e) {
      o.message = e.what();
    }
    out.push_back(std::move(o));
  }
  return out;
}

} // namespace wetdem::verification
