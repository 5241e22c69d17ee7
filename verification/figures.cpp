#include "figures.hpp"

#include "csv.hpp"
#include "io/atomic_file.hpp"
#include "process.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// A gnuplot string expression of several lines: 'line 1'."\n".'line 2'.
std::string quoted_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i)
    out += (i ? ".\"\\n\"." : "") + quoted(lines[i]);
  return out;
}

std::string display_tic(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Point types by the series' index among the results (or among the references), so that curves of the same
// shape stay apart: results filled (circle, square, triangles, diamond, pentagon), references open and drawn
// larger, so results on top of them stay visible.
int point_type(const FigureSpec& f, std::size_t i) {
  static constexpr int filled[] = {7, 5, 9, 11, 13, 15};
  std::size_t same = 0;
  for (std::size_t j = 0; j < i; ++j)
    same += f.series[j].data == f.series[i].data;
  const int pt = filled[same % std::size(filled)];
  return f.series[i].data == SeriesData::reference ? pt - 1 : pt;
}

std::string style(const FigureSpec& f, std::size_t i, std::size_t points) {
  const SeriesSpec& s = f.series[i];
  const std::string pt = " pt " + std::to_string(point_type(f, i));
  if (s.style == "points")
    return "with points" + pt + (s.data == SeriesData::reference ? " ps 2" : " ps 0.9");
  if (s.style == "linespoints") // about 20 markers on a long curve
    return "with linespoints" + pt + " ps 0.8 lw 1.5 pi " +
           std::to_string(std::max<std::size_t>(1, points / 20));
  if (s.style == "dashed") return "with lines lw 2 dt 2";
  return "with lines lw 2";
}

std::string key_command(const std::string& legend) {
  if (legend == "off") return "unset key";
  if (legend == "outside")
    return "set key noenhanced below center horizontal height 1.5"; // clear of the xlabel
  return "set key noenhanced inside " + legend + " opaque box";
}

SeriesExtent write_series_data(const SeriesSpec& s, const std::string& source_path,
                               const std::string& out_path) {
  const CsvTable t = read_csv(source_path);
  const std::vector<double> x = t.numbers(s.x), y = t.numbers(s.y);
  std::ostringstream f;
  f << "# " << s.title << ": x = " << s.x << " * " << format_number(s.x_scale) << ", y = " << s.y << " * "
    << format_number(s.y_scale) << ", from " << source_path << '\n';
  SeriesExtent e{x.size(), HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xs = x[i] * s.x_scale, ys = y[i] * s.y_scale;
    f << format_number(xs) << ' ' << format_number(ys) << '\n';
    if (std::isfinite(xs) && std::isfinite(ys)) {
      e.x_min = std::min(e.x_min, xs), e.x_max = std::max(e.x_max, xs);
      e.y_min = std::min(e.y_min, ys), e.y_max = std::max(e.y_max, ys);
    }
  }
  io::write_text_atomically(out_path, f.str());
  return e;
}

// The axis' range: the declared one, else the data's (positive values only on a log axis).
std::pair<double, double> axis_range(const std::optional<std::pair<double, double>>& declared,
                                     const std::vector<SeriesExtent>& extents, bool x) {
  if (declared) return *declared;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& e : extents) {
    lo = std::min(lo, x ? e.x_min : e.y_min);
    hi = std::max(hi, x ? e.x_max : e.y_max);
  }
  return {lo, hi};
}

// A log axis of less than three decades has few labelled decade tics: label 1-2-5 (under one decade
// 1-9) of each decade as well.
std::string log_tics(bool log, double lo, double hi) {
  if (!log || !(lo > 0.0) || !std::isfinite(hi) || hi / lo >= 1000.0) return "";
  const bool fine = hi / lo < 10.0;
  std::string tics;
  for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi)));
       ++e)
    for (int m = 1; m <= 9; ++m) {
      const double v = m * std::pow(10.0, e);
      if ((fine || m == 1 || m == 2 || m == 5) && v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12))
        tics += (tics.empty() ? "" : ", ") + display_tic(v);
    }
  return tics;
}

void axis_commands(std::ostream& g, char axis, bool log,
                   const std::optional<std::pair<double, double>>& range,
                   const std::vector<SeriesExtent>& extents) {
  if (log) g << "set logscale " << axis << "\n";
  if (range)
    g << "set " << axis << "range [" << format_number(range->first) << ":" << format_number(range->second)
      << "]\n";
  const auto [lo, hi] = axis_range(range, extents, axis == 'x');
  g << "set format " << axis << " " << quoted(tick_format(log, lo, hi)) << "\n";
  if (const std::string tics = log_tics(log, lo, hi); !tics.empty())
    g << "set " << axis << "tics add (" << tics << ")\n";
}
} // namespace

std::string tick_format(bool log, double lo, double hi) {
  return log && lo > 0.0 && std::isfinite(hi) && (lo < 1e-3 || hi > 1e5) ? "10^{%L}" : "%g";
}

std::vector<std::string> wrap_title(const std::string& title, std::size_t width) {
  std::vector<std::string> lines;
  std::string rest = title;
  while (rest.size() > width) {
    std::size_t cut = std::string::npos;
    for (std::size_t i = std::min(width, rest.size() - 1); i > width / 3 && cut == std::string::npos; --i)
      if ((rest[i] == ' ' && i > 0 && (rest[i - 1] == ',' || rest[i - 1] == ':' || rest[i - 1] == ';')) ||
          (rest[i] == ' ' && i + 1 < rest.size() && rest[i + 1] == '('))
        cut = i;
    if (cut == std::string::npos) cut = rest.rfind(' ', width);
    if (cut == std::string::npos || cut == 0) break; // one long word: leave it whole
    lines.push_back(rest.substr(0, cut));
    rest = rest.substr(cut + 1);
  }
  lines.push_back(rest);
  return lines;
}

std::string gnuplot_script(const FigureSpec& f, const std::vector<SeriesExtent>& extents) {
  std::ostringstream g;
  g << "# " << f.title << "\n# Re-render: gnuplot " << f.name << ".gp (in this folder); data: " << f.name
    << ".<series>.dat (x y); writes " << f.name << ".png and " << f.name << ".svg\n"
    << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n  set terminal pngcairo enhanced size 1000,720 font "
       "',11'\n"
    << "} else {\n  set terminal png enhanced size 1000,720\n}\n"
    << "set output " << quoted(f.name + ".png") << "\n"
    << "set title " << quoted_lines(wrap_title(f.title)) << " noenhanced\n"
    << "set xlabel " << quoted(f.xlabel) << " noenhanced\nset ylabel " << quoted(f.ylabel) << " noenhanced\n"
    << "set grid\n"
    << key_command(f.legend) << "\n";
  axis_commands(g, 'x', f.logx, f.xrange, extents);
  axis_commands(g, 'y', f.logy, f.yrange, extents);
  g << "plot ";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const SeriesSpec& s = f.series[i];
    g << (i ? ", \\\n     " : "") << quoted(f.name + "." + std::to_string(i + 1) + ".dat") << " using 1:2 "
      << style(f, i, i < extents.size() ? extents[i].points : 0)
      << (s.color.empty() ? "" : " lc rgb " + quoted(s.color)) << " title " << quoted(s.title);
  }
  g << "\nset terminal svg enhanced size 1000,720 dynamic font 'sans,11' background '#ffffff'\nset output "
    << quoted(f.name + ".svg") << "\nreplot\n";
  return g.str();
}

std::vector<FigureOutcome> render_figures(const CaseSpec& spec, const std::string& case_out,
                                          const std::string& root) {
  std::vector<FigureOutcome> out;
  const fs::path dir = fs::path(case_out) / "figures";
  fs::create_directories(dir);
  for (const FigureSpec& f : spec.figures) {
    FigureOutcome o{f.name, f.title, "", "", "figures/" + f.name + ".gp", ""};
    try {
      std::vector<SeriesExtent> extents;
      for (std::size_t i = 0; i < f.series.size(); ++i) {
        const SeriesSpec& s = f.series[i];
        const fs::path src =
            s.data == SeriesData::result ? fs::path(case_out) / s.file : fs::path(root) / s.file;
        extents.push_back(write_series_data(
            s, src.string(), (dir / (f.name + "." + std::to_string(i + 1) + ".dat")).string()));
      }
      io::write_text_atomically(dir / (f.name + ".gp"), gnuplot_script(f, extents));
      fs::remove(dir / (f.name + ".png"));
      fs::remove(dir / (f.name + ".svg"));
      const int rc = run_process({"gnuplot", f.name + ".gp"}, dir.string(), (dir / "gnuplot.log").string());
      if (rc == 0 && fs::exists(dir / (f.name + ".png"))) {
        o.png = "figures/" + f.name + ".png";
        if (fs::exists(dir / (f.name + ".svg"))) o.svg = "figures/" + f.name + ".svg";
      } else {
        o.message = rc == 127 ? "gnuplot could not be run (install gnuplot-nox)"
                              : "gnuplot exited with " + std::to_string(rc) + " (see figures/gnuplot.log)";
      }
    } catch (const std::exception& e) {
      o.message = e.what();
    }
    out.push_back(std::move(o));
  }
  return out;
}

} // namespace wetdem::verification
