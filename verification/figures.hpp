#pragma once
// The figures of a case: for each [[figure]] a gnuplot script and its data files in <case out>/figures/,
// rendered by gnuplot to PNG (pngcairo when available, png otherwise) and to SVG beside it. Figures never
// gate: a figure that cannot be drawn is recorded with the reason and the run goes on.
#include "case_spec.hpp"

#include <string>
#include <vector>

namespace wetdem::verification {

struct FigureOutcome {
  std::string name;
  std::string title;
  std::string png;     // relative to the case output folder ("figures/<name>.png"); empty when not rendered
  std::string svg;     // the same figure as SVG ("figures/<name>.svg"); empty when not rendered
  std::string script;  // relative to the case output folder
  std::string message; // why it was not rendered (empty when it was)
};

// What the script needs to know of a series' data: its point count (markers of a long linespoints curve are
// thinned) and its extent (decides the tick format of a log axis).
struct SeriesExtent {
  std::size_t points = 0;
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
};

// The gnuplot script for `f` whose series i reads "<f.name>.<i+1>.dat" (two columns: x, y) and writes
// <f.name>.png and <f.name>.svg. `extents` (one per series, may be empty) refines marker spacing and ticks.
std::string gnuplot_script(const FigureSpec& f, const std::vector<SeriesExtent>& extents = {});

// gnuplot tick format of an axis over [lo, hi]: "10^{%L}" on a log axis reaching below 1e-3 or above 1e5,
// "%g" otherwise (0.1, 1, 10, 100; never gnuplot's fixed "0.0000010").
std::string tick_format(bool log, double lo, double hi);

// A title over lines of at most `width` characters, broken after ", ", ": " or before " (" (so gnuplot
// never clips it at the canvas edge); a word longer than the width stays whole.
std::vector<std::string> wrap_title(const std::string& title, std::size_t width = 80);

// Writes the data files and the script of every figure of `spec` and runs gnuplot on each.
// case_out: the case output folder (result files), root: repository root (reference files).
std::vector<FigureOutcome> render_figures(const CaseSpec& spec, const std::string& case_out,
                                          const std::string& root);

} // namespace wetdem::verification
