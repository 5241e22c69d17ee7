#include "case_spec.hpp"

#include "case_expansion.hpp"
#include "case_reader.hpp"
#include "core/enum_names.hpp"
#include "core/errors.hpp"
#include "csv.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <set>
#include <sstream>
#include <toml++/toml.h>

namespace wetdem::verification {

namespace {
constexpr EnumNames<Tier, 3> tier_names{
    "tier", {{{Tier::fast, "fast"}, {Tier::full, "full"}, {Tier::study, "study"}}}};
constexpr EnumNames<Label, 3> label_names{"label",
                                          {{{Label::verification, "verification"},
                                            {Label::validation, "validation"},
                                            {Label::comparison, "comparison"}}}};
template <class Enum, std::size_t N> std::set<std::string> name_set(const EnumNames<Enum, N>& names) {
  const auto v = names.names();
  return {v.begin(), v.end()};
}
} // namespace

std::string to_string(Tier t) {
  return std::string(tier_names.name(t));
}
std::string to_string(Label l) {
  return std::string(label_names.name(l));
}
Tier parse_tier(const std::string& name) {
  return tier_names.parse(name);
}

namespace {

ColumnSpec read_column(const CaseReader& r) {
  r.only({"name", "reference", "rel", "abs", "k"});
  ColumnSpec c;
  c.name = r.string("name", true);
  c.reference_name = r.string("reference", false, c.name);
  c.k = r.non_negative("k", false);
  if (c.k > 0.0 && r.get("rel", false))
    r.fail("rel", r.get("rel", false), "a band column (k) has no rel: its width is k sd with the abs floor");
  c.rel = c.k > 0.0 ? 0.0 : r.non_negative("rel", true);
  c.abs = r.non_negative("abs", true);
  if (c.rel == 0.0 && c.abs == 0.0 && c.k == 0.0)
    r.fail("rel", r.get("rel", false), "rel and abs are both 0: state a tolerance");
  return c;
}

ComparisonSpec read_comparison(const CaseReader& r) {
  r.only({"result", "reference", "key", "reference_key", "key_tolerance", "gate", "bitwise", "band", "band_k",
          "group", "columns"});
  ComparisonSpec c;
  c.line = r.line();
  c.result = r.string("result", true);
  check_relative_path(r, "result", c.result);
  c.reference = r.string("reference", true);
  check_relative_path(r, "reference", c.reference);
  c.key = r.string("key", true);
  c.reference_key = r.string("reference_key", false, c.key);
  c.key_tolerance = r.non_negative("key_tolerance", false, c.key_tolerance);
  c.gate = r.boolean("gate", true);
  c.bitwise = r.boolean("bitwise", false);
  c.band = r.string("band", false);
  if (!c.band.empty()) check_relative_path(r, "band", c.band);
  c.band_k = r.non_negative("band_k", !c.band.empty());
  if (c.band.empty() && c.band_k > 0.0)
    r.fail("band_k", r.get("band_k", false), "needs band = \"<ensemble file>\"");
  if (!c.band.empty() && c.band_k == 0.0) r.fail("band_k", r.get("band_k", false), "must be > 0");
  c.group = r.string("group", false);
  for (const CaseReader& col : r.tables("columns", true))
    c.columns.push_back(read_column(col));
  const bool any_k =
      std::any_of(c.columns.begin(), c.columns.end(), [](const ColumnSpec& x) { return x.k > 0; });
  const bool all_k =
      std::all_of(c.columns.begin(), c.columns.end(), [](const ColumnSpec& x) { return x.k > 0; });
  if (any_k && !all_k)
    r.fail("columns", r.get("columns", false), "either every column is a band column (k) or none is");
  if (any_k && c.bitwise) r.fail("bitwise", r.get("bitwise", false), "a band comparison is never bitwise");
  std::set<std::string> seen;
  for (const auto& col : c.columns)
    if (!seen.insert(col.name).second)
      r.fail("columns", r.get("columns", false), "column '" + col.name + "' listed twice");
  return c;
}

SeriesSpec read_series(const CaseReader& r) {
  r.only({"data", "file", "x", "y", "x_scale", "y_scale", "title", "style", "color"});
  SeriesSpec s;
  s.data = r.choice("data", {"result", "reference"}, true) == "result" ? SeriesData::result
                                                                       : SeriesData::reference;
  s.file = r.string("file", true);
  check_relative_path(r, "file", s.file);
  s.x = r.string("x", true);
  s.y = r.string("y", true);
  s.x_scale = r.number("x_scale", false, 1.0);
  s.y_scale = r.number("y_scale", false, 1.0);
  if (s.x_scale == 0.0 || s.y_scale == 0.0)
    r.fail("x_scale", r.get("x_scale", false), "scales must be non-zero");
  s.title = r.string("title", false, s.y);
  s.style = r.choice("style", {"lines", "dashed", "points", "linespoints"}, false,
                     s.data == SeriesData::reference ? "lines" : "points");
  s.color = r.string("color", false);
  for (char ch : s.color)
    if (ch == '\'' || ch == '"') r.fail("color", r.get("color", false), "quotes are not allowed in a colour");
  return s;
}

FigureSpec read_figure(const CaseReader& r) {
  r.only({"name", "title", "xlabel", "ylabel", "logx", "logy", "xrange", "yrange", "legend", "series"});
  FigureSpec f;
  f.name = r.string("name", true);
  for (char ch : f.name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.'))
      r.fail("name", r.get("name", false),
             "'" + f.name + "': use letters, digits, '-', '_', '.' only (a file name)");
  f.title = r.string("title", true);
  f.xlabel = r.string("xlabel", true);
  f.ylabel = r.string("ylabel", true);
  f.logx = r.boolean("logx", false);
  f.logy = r.boolean("logy", false);
  f.xrange = r.range("xrange");
  f.yrange = r.range("yrange");
  f.legend = r.choice("legend", {"top left", "top right", "bottom left", "bottom right", "outside", "off"},
                      false, "outside");
  for (const CaseReader& s : r.tables("series", true))
    f.series.push_back(read_series(s));
  return f;
}

} // namespace

CaseSpec parse_case_spec_text(const std::string& text, const std::string& path, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) +
                     ": TOML syntax: " + std::string(e.description()));
  }
  const CaseReader r(path, root, "");
  r.only({"shows", "notes", "tier", "label", "seed", "ensemble_members", "ensemble_first_seed",
          "ensemble_exclude", "timeout_s", "for", "scene", "run", "compare_defaults", "compare", "figure"});
  CaseSpec c;
  c.name = name;
  c.path = path;
  c.dir = std::filesystem::path(path).parent_path().string();
  c.shows = r.string("shows", true);
  c.notes = r.string("notes", false);
  c.tier = tier_names.parse(r.choice("tier", name_set(tier_names), true));
  c.label = label_names.parse(r.choice("label", name_set(label_names), true));
  if (const toml::node* s = r.get("seed", false)) {
    if (!s->is_integer()) r.fail("seed", s, "must be an integer");
    c.seed = s->as_integer()->get();
  }
  if (const toml::node* t = r.get("timeout_s", false)) { // the run step's limit (runner.hpp)
    if (!t->is_number() || !(t->value<double>().value_or(0.0) > 0.0))
      r.fail("timeout_s", t, "must be a number > 0 (s)");
    c.timeout_s = t->value<double>().value_or(0.0);
  }
  if (const toml::node* m = r.get("ensemble_members", false)) {
    if (!m->is_integer() || m->as_integer()->get() < 3 || m->as_integer()->get() > 1000)
      r.fail("ensemble_members", m, "must be an integer in [3, 1000] (a band needs a standard deviation)");
    c.ensemble_members = static_cast<int>(m->as_integer()->get());
  }
  if (const toml::node* f = r.get("ensemble_first_seed", false)) {
    if (!f->is_integer() || f->as_integer()->get() < 0)
      r.fail("ensemble_first_seed", f, "must be an integer >= 0");
    c.ensemble_first_seed = f->as_integer()->get();
  }
  if (const toml::node* x = r.get("ensemble_exclude", false)) {
    const char* allowed = "must be an array of seeds (integers) or of { seed = N, reason = \"...\" }";
    const toml::array* a = x->as_array();
    if (!a) r.fail("ensemble_exclude", x, allowed);
    for (const toml::node& e : *a) {
      const toml::table* t = e.as_table();
      const toml::node* seed = t ? t->get("seed") : &e;
      const toml::node* reason = t ? t->get("reason") : nullptr;
      if (!seed || !seed->is_integer() || (t && (!reason || !reason->is_string() || t->size() != 2)))
        r.fail("ensemble_exclude", &e, allowed);
      c.ensemble_exclude.push_back(seed->as_integer()->get());
      c.ensemble_exclude_reasons.push_back(reason ? reason->as_string()->get() : std::string());
    }
  }
  const Variables vars = read_variables(r);
  c.run = expanded_commands(r, vars);
  c.scenes = expanded_scenes(r, vars);
  std::deque<toml::table> copies; // stable addresses for the Readers
  const std::vector<CompareBlock> blocks = expanded_compare_blocks(r, vars, copies);
  for (std::size_t i = 0; i < blocks.size(); ++i)
    c.comparisons.push_back(read_comparison(
        CaseReader(path, *blocks[i].table, "compare[" + std::to_string(i + 1) + "].", blocks[i].line)));
  for (const CaseReader& fig : r.tables("figure", false))
    c.figures.push_back(read_figure(fig));
  std::set<std::string> names;
  for (const auto& f : c.figures)
    if (!names.insert(f.name).second)
      r.fail("figure", r.get("figure", false), "figure name '" + f.name + "' used twice");
  return c;
}

CaseSpec parse_case_spec(const std::string& path) {
  const std::string name = std::filesystem::path(path).parent_path().filename().string();
  return parse_case_spec_text(read_text_file(path, "case file"), path, name);
}

} // namespace wetdem::verification
