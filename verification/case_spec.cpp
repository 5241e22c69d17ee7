#include "case_spec.hpp"

#include "core/errors.hpp"
#include "csv.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <toml++/toml.h>

namespace wetdem::verification {

std::string to_string(Tier t) {
  return t == Tier::fast ? "fast" : t == Tier::full ? "full" : "study";
}
std::string to_string(Label l) {
  switch (l) {
  case Label::verification:
    return "verification";
  case Label::validation:
    return "validation";
  case Label::comparison:
    return "comparison";
  }
  return "verification";
}

Tier parse_tier(const std::string& name) {
  if (name == "fast") return Tier::fast;
  if (name == "full") return Tier::full;
  if (name == "study") return Tier::study;
  throw InputError("tier = '" + name + "': allowed fast, full, study");
}

namespace {

// Reads one TOML table of a case file, naming file, line and key in every error.
class Reader {
public:
  Reader(const std::string& path, const toml::table& table, std::string prefix)
      : path_(path), table_(table), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& what) const {
    const auto line = node ? node->source().begin.line : table_.source().begin.line;
    throw InputError(path_ + ":" + std::to_string(line) + ": key '" + prefix_ + key + "': " + what);
  }

  // Unknown keys are errors: a misspelt 'gate' must not silently leave the default.
  void only(const std::set<std::string>& allowed) const {
    for (const auto& [k, v] : table_) {
      const std::string key(k.str());
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed)
          list += (list.empty() ? "" : ", ") + a;
        fail(key, &v, "unknown key (allowed: " + list + ")");
      }
    }
  }

  const toml::node* get(const std::string& key, bool required) const {
    const toml::node* n = table_.get(key);
    if (!n && required) fail(key, nullptr, "missing (required)");
    return n;
  }

  std::string string(const std::string& key, bool required, const std::string& fallback = "") const {
    const toml::node* n = get(key, required);
    if (!n) return fallback;
    if (!n->is_string()) fail(key, n, "must be a string");
    std::string s = n->as_string()->get();
    if (required && s.empty()) fail(key, n, "must not be empty");
    return s;
  }

  std::string choice(const std::string& key, const std::set<std::string>& allowed, bool required,
                     const std::string& fallback = "") const {
    const std::string s = string(key, required, fallback);
    if (!allowed.count(s)) {
      std::string list;
      for (const auto& a : allowed)
        list += (list.empty() ? "" : ", ") + a;
      fail(key, get(key, false), "'" + s + "': allowed " + list);
    }
    return s;
  }

  double number(const std::string& key, bool required, double fallback = 0.0) const {
    const toml::node* n = get(key, required);
    if (!n) return fallback;
    if (!n->is_number()) fail(key, n, "must be a number");
    const double v =
        n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
    if (!std::isfinite(v)) fail(key, n, "must be finite");
    return v;
  }

  double non_negative(const std::string& key, bool required, double fallback = 0.0) const {
    const double v = number(key, required, fallback);
    if (v < 0.0) fail(key, get(key, false), format_number(v) + ": must be >= 0");
    return v;
  }

  bool boolean(const std::string& key, bool required, bool fallback = false) const {
    const toml::node* n = get(key, required);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, n, "must be true or false");
    return n->as_boolean()->get();
  }

  std::optional<std::pair<double, double>> range(const std::string& key) const {
    const toml::node* n = get(key, false);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
      fail(key, n, "must be [min, max], two numbers");
    auto num = [](const toml::node& x) {
      return x.is_integer() ? static_cast<double>(x.as_integer()->get()) : x.as_floating_point()->get();
    };
    const double lo = num((*a)[0]), hi = num((*a)[1]);
    if (!(lo < hi)) fail(key, n, "min must be < max");
    return std::make_pair(lo, hi);
  }

  // An array of tables (TOML [[key]] or key = [{...}, ...]); each element gets its own Reader.
  std::vector<Reader> tables(const std::string& key, bool required) const {
    std::vector<Reader> out;
    const toml::node* n = get(key, required);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, n, "must be an array of tables");
    if (required && a->empty()) fail(key, n, "must not be empty");
    std::size_t i = 0;
    for (const toml::node& el : *a) {
      if (!el.is_table()) fail(key, &el, "element " + std::to_string(i + 1) + " must be a table");
      out.emplace_back(path_, *el.as_table(), prefix_ + key + "[" + std::to_string(i + 1) + "].");
      ++i;
    }
    return out;
  }

  std::vector<std::vector<std::string>> commands(const std::string& key) const {
    std::vector<std::vector<std::string>> out;
    const toml::node* n = get(key, true);
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(key, n, "must be a non-empty array of commands, each an array of strings");
    for (const toml::node& cmd : *a) {
      const toml::array* args = cmd.as_array();
      if (!args || args->empty()) fail(key, &cmd, "each command must be a non-empty array of strings");
      std::vector<std::string> argv;
      for (const toml::node& arg : *args) {
        if (!arg.is_string()) fail(key, &arg, "command arguments must be strings");
        argv.push_back(arg.as_string()->get());
      }
      out.push_back(std::move(argv));
    }
    return out;
  }

  std::size_t line() const { return table_.source().begin.line; }
  const std::string& path() const { return path_; }

private:
  const std::string& path_;
  const toml::table& table_;
  std::string prefix_;
};

// A file named in the spec stays inside its folder: no absolute paths, no '..'.
void check_relative_path(const Reader& r, const std::string& key, const std::string& value) {
  const std::filesystem::path p(value);
  bool up = false;
  for (const auto& part : p)
    if (part == "..") up = true;
  if (p.is_absolute() || up)
    r.fail(key, r.get(key, false), "'" + value + "': must be a relative path without '..'");
}

ColumnSpec read_column(const Reader& r) {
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

ComparisonSpec read_comparison(const Reader& r) {
  r.only({"result", "reference", "key", "reference_key", "key_tolerance", "gate", "bitwise", "band", "band_k",
          "columns"});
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
  for (const Reader& col : r.tables("columns", true))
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

SeriesSpec read_series(const Reader& r) {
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
  s.style = r.choice("style", {"lines", "points", "linespoints"}, false,
                     s.data == SeriesData::reference ? "lines" : "points");
  s.color = r.string("color", false);
  for (char ch : s.color)
    if (ch == '\'' || ch == '"') r.fail("color", r.get("color", false), "quotes are not allowed in a colour");
  return s;
}

FigureSpec read_figure(const Reader& r) {
  r.only({"name", "title", "xlabel", "ylabel", "logx", "logy", "xrange", "yrange", "series"});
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
  for (const Reader& s : r.tables("series", true))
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
  const Reader r(path, root, "");
  r.only({"shows", "notes", "tier", "label", "seed", "ensemble_members", "ensemble_first_seed",
          "ensemble_exclude", "timeout_s", "run", "compare", "figure"});
  CaseSpec c;
  c.name = name;
  c.path = path;
  c.dir = std::filesystem::path(path).parent_path().string();
  c.shows = r.string("shows", true);
  c.notes = r.string("notes", false);
  c.tier = parse_tier(r.choice("tier", {"fast", "full", "study"}, true));
  const std::string label = r.choice("label", {"verification", "validation", "comparison"}, true);
  c.label = label == "verification" ? Label::verification
            : label == "validation" ? Label::validation
                                    : Label::comparison;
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
  c.run = r.commands("run");
  for (const Reader& cmp : r.tables("compare", true))
    c.comparisons.push_back(read_comparison(cmp));
  for (const Reader& fig : r.tables("figure", false))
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
