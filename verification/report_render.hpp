#pragma once
// The two back-ends of the report model (report_model.hpp). They format, nothing else: every word, number
// and verdict they print is in the model.
#include "report_model.hpp"

#include <functional>
#include <string>

namespace wetdem::verification {

// report.md: GitHub-flavoured Markdown; figures as links to <case>/figures/<name>.png and .svg.
std::string render_markdown(const ReportModel& m);

// The bytes of a figure file given its path relative to the report folder ("" when it cannot be read).
using FigureReader = std::function<std::string(const std::string& relative_path)>;
// report.html: one self-contained page, PNG figures embedded (base64), each linking to its SVG.
std::string render_html(const ReportModel& m, const FigureReader& read_figure);

std::string base64(const std::string& bytes);

} // namespace wetdem::verification
