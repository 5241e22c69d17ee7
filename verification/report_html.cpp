// The HTML back-end of the report model: formatting only (report_render.hpp). One self-contained page.
#include "report_render.hpp"

#include <sstream>

namespace wetdem::verification {

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6)
      out += table[(v >> s) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += rest == 2 ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {
std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '&':
      out += "&amp;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

const char* css_class(Tone t) {
  switch (t) {
  case Tone::pass:
    return "pass";
  case Tone::fail:
    return "fail";
  case Tone::outside:
    return "outside";
  case Tone::muted:
    return "muted";
  case Tone::plain:
    break;
  }
  return "";
}

std::string cell_html(const Cell& c) {
  std::string t = esc(c.text);
  if (c.tone != Tone::plain) t = std::string("<span class=\"") + css_class(c.tone) + "\">" + t + "</span>";
  if (!c.link.empty()) t = "<a href=\"#" + esc(c.link) + "\">" + t + "</a>";
  if (!c.detail.empty()) t += " <small>(" + esc(c.detail) + ")</small>";
  return t;
}

void table_html(std::ostream& h, const Table& t) {
  h << "<table><tr>";
  for (const auto& th : t.head)
    h << "<th>" << esc(th) << "</th>";
  h << "</tr>\n";
  for (const auto& row : t.rows) {
    h << "<tr>";
    for (const auto& c : row)
      h << "<td>" << cell_html(c) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";
}

void figure_html(std::ostream& h, const Figure& f, const FigureReader& read_figure) {
  if (f.png.empty()) {
    h << "<p><i>" << esc(f.title) << ": not rendered (" << esc(f.message) << ")</i></p>\n";
    return;
  }
  h << "<figure><img alt=\"" << esc(f.title) << "\" src=\"data:image/png;base64,"
    << base64(read_figure(f.png)) << "\"><figcaption>" << esc(f.title) << " ("
    << (f.svg.empty() ? "" : "<a href=\"" + esc(f.svg) + "\">SVG</a>, ") << "script: " << esc(f.script)
    << ")</figcaption></figure>\n";
}

void case_html(std::ostream& h, const CaseSection& c, const FigureReader& read_figure) {
  h << "<section class=\"case\" id=\"" << esc(c.anchor) << "\"><h3>" << esc(c.name) << " &mdash; "
    << esc(c.heading) << "</h3>\n<p><b>Shows:</b> " << esc(c.shows) << "</p>\n<p>" << esc(c.facts)
    << " Reproduce: <code>" << esc(c.reproduce) << "</code> (" << esc(c.where) << ")</p>\n";
  if (!c.commands.empty()) {
    h << "<details><summary>Commands</summary><pre>";
    for (const auto& cmd : c.commands)
      h << esc(cmd) << "\n";
    h << "</pre></details>\n";
  }
  if (!c.notes.empty()) h << "<p class=\"note\"><b>Note:</b> " << esc(c.notes) << "</p>\n";
  for (const auto& e : c.errors)
    h << "<p class=\"fail\">" << esc(e) << "</p>\n";
  if (!c.deviations.rows.empty()) {
    if (c.deviations_folded) h << "<details><summary>Deviation table</summary>\n";
    table_html(h, c.deviations);
    if (c.deviations_folded) h << "</details>\n";
    h << "<p>References:</p><ul>";
    for (const auto& s : c.references)
      h << "<li>" << esc(s) << "</li>";
    h << "</ul>\n";
  }
  if (!c.figures.empty()) {
    h << "<div class=\"figures\">\n";
    for (const auto& f : c.figures)
      figure_html(h, f, read_figure);
    h << "</div>\n";
  }
  h << "</section>\n";
}

constexpr const char* style =
    "body{font-family:sans-serif;max-width:80em;margin:2em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:.8em 0;font-size:.9em}td,th{border:1px solid #bbb;padding:.25em "
    ".5em;"
    "text-align:right;vertical-align:top}td:first-child,th:first-child,td:last-child{text-align:left}"
    "th{background:#eee}.pass{color:#176117}.fail{color:#b00;font-weight:bold}.outside{color:#b35900;font-"
    "weight:bold}.muted{color:#666}"
    "small{color:#555}section.case{border-top:1px solid #ccc;margin-top:1.5em}"
    "h2{margin-top:2em;border-bottom:3px solid #444}dl.header{display:grid;grid-template-columns:max-content "
    "auto;"
    "gap:.1em 1em}dl.header dt{font-weight:bold}dl.header dd{margin:0}"
    ".figures{display:grid;grid-template-columns:repeat(auto-fill,minmax(34em,1fr));gap:1em}"
    "img{max-width:100%;border:1px solid #ddd}.note{background:#fff6dd;padding:.5em}";
} // namespace

std::string render_html(const ReportModel& m, const FigureReader& read_figure) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(m.title)
    << "</title>\n<style>" << style << "</style></head><body>\n<h1>" << esc(m.title)
    << "</h1>\n<dl class=\"header\">";
  for (const auto& [what, value] : m.header)
    h << "<dt>" << esc(what) << "</dt><dd>" << esc(value) << "</dd>";
  h << "</dl>\n<p><b>Outcome: " << cell_html({m.outcome.text, m.outcome.tone, "", ""}) << "</b> &mdash; "
    << esc(m.outcome.detail) << ".</p>\n<p>" << esc(m.method) << "</p>\n<h2 id=\"summary\">Summary</h2>\n";
  table_html(h, m.summary);
  if (!m.paper_tables.empty()) {
    h << "<h2 id=\"paper-tables\">The paper's tables in three columns</h2>\n";
    for (const auto& t : m.paper_tables) {
      h << "<h3 id=\"" << esc(t.anchor) << "\">" << esc(t.title) << "</h3>\n";
      table_html(h, t.table);
      h << "<p class=\"note\">" << esc(t.note) << "</p>\n";
    }
  }
  h << "<h2 id=\"contents\">Contents</h2>\n<nav><ul>\n";
  if (!m.paper_tables.empty())
    h << "<li><a href=\"#paper-tables\">The paper's tables in three columns</a></li>\n";
  for (const auto& s : m.sections) {
    h << "<li><a href=\"#" << esc(s.anchor) << "\">" << esc(s.title) << "</a><ul>";
    for (const auto& c : s.cases)
      h << "<li><a href=\"#" << esc(c.anchor) << "\">" << esc(c.name) << "</a></li>";
    h << "</ul></li>\n";
  }
  h << "</ul></nav>\n";
  for (const auto& s : m.sections) {
    h << "<h2 id=\"" << esc(s.anchor) << "\">" << esc(s.title) << "</h2>\n";
    for (const auto& c : s.cases)
      case_html(h, c, read_figure);
    if (s.cases.empty()) h << "<p>" << esc(s.empty_text) << "</p>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

} // namespace wetdem::verification
