// The Markdown back-end of the report model: formatting only (report_render.hpp).
#include "report_render.hpp"

#include <sstream>

namespace wetdem::verification {

namespace {
std::string escape_md(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string cell_md(const Cell& c) {
  std::string t = escape_md(c.text);
  if (c.tone == Tone::fail || c.tone == Tone::outside) t = "**" + t + "**";
  if (!c.link.empty()) t = "[" + t + "](#" + c.link + ")";
  if (!c.detail.empty()) t += " (" + escape_md(c.detail) + ")";
  return t;
}

void table_md(std::ostream& md, const Table& t) {
  md << "\n|";
  for (const auto& h : t.head)
    md << ' ' << h << " |";
  md << "\n|";
  for (std::size_t i = 0; i < t.head.size(); ++i)
    md << "---|";
  md << "\n";
  for (const auto& row : t.rows) {
    md << '|';
    for (const auto& c : row)
      md << ' ' << cell_md(c) << " |";
    md << '\n';
  }
}

void case_md(std::ostream& md, const CaseSection& c) {
  md << "\n<a id=\"" << c.anchor << "\"></a>\n\n### " << c.name << " — " << c.heading << "\n\n**Shows:** "
     << c.shows << "\n\n"
     << c.facts << " Reproduce: `" << c.reproduce << "` (" << c.where << ").\n";
  if (!c.notes.empty()) md << "\n**Note:** " << c.notes << "\n";
  for (const auto& e : c.errors)
    md << "\n**" << e << "**\n";
  if (!c.deviations.rows.empty()) {
    if (c.deviations_folded) md << "\n<details><summary>Deviation table</summary>\n";
    table_md(md, c.deviations);
    if (c.deviations_folded) md << "\n</details>\n";
    md << "\nReferences:\n";
    for (const auto& s : c.references)
      md << "- " << s << "\n";
  }
  for (const auto& f : c.figures) {
    if (f.png.empty())
      md << "\n*" << f.title << ": not rendered (" << f.message << ")*\n";
    else
      md << "\n![" << f.title << "](" << f.png << ")\n\n*" << f.title << "* ("
         << (f.svg.empty() ? "" : "[SVG](" + f.svg + "), ") << "script: " << f.script << ")\n";
  }
}
} // namespace

std::string render_markdown(const ReportModel& m) {
  std::ostringstream md;
  md << "# " << m.title << "\n\n";
  for (const auto& [what, value] : m.header)
    md << "- **" << what << ":** " << value << "\n";
  md << "\n**Outcome: " << m.outcome.text << "** — " << m.outcome.detail << ".\n\n" << m.method << "\n";
  md << "\n## Summary\n";
  table_md(md, m.summary);
  if (!m.paper_tables.empty()) {
    md << "\n<a id=\"paper-tables\"></a>\n\n## The paper's tables in three columns\n";
    for (const auto& t : m.paper_tables) {
      md << "\n<a id=\"" << t.anchor << "\"></a>\n\n### " << t.title << "\n";
      table_md(md, t.table);
      md << "\n" << t.note << "\n";
    }
  }
  md << "\n## Contents\n\n";
  if (!m.paper_tables.empty()) md << "- [The paper's tables in three columns](#paper-tables)\n";
  for (const auto& s : m.sections) {
    md << "- [" << s.title << "](#" << s.anchor << ")\n";
    for (const auto& c : s.cases)
      md << "  - [" << c.name << "](#" << c.anchor << ")\n";
  }
  for (const auto& s : m.sections) {
    md << "\n<a id=\"" << s.anchor << "\"></a>\n\n## " << s.title << "\n";
    for (const auto& c : s.cases)
      case_md(md, c);
    if (s.cases.empty()) md << "\n" << s.empty_text << "\n";
  }
  return md.str();
}

} // namespace wetdem::verification
