#include "case_expansion.hpp"

#include <algorithm>
#include <cctype>

namespace wetdem::verification {

std::string expand_variables(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out = text;
  for (const auto& [name, value] : values) {
    const std::string placeholder = "{" + name + "}";
    for (std::size_t at = out.find(placeholder); at != std::string::npos;
         at = out.find(placeholder, at + value.size()))
      out.replace(at, placeholder.size(), value);
  }
  return out;
}

namespace {
using Assignment = std::map<std::string, std::string>;

// The variables `texts` mention ("{name}").
std::vector<std::string> mentioned(const Variables& vars, const std::vector<std::string>& texts) {
  std::vector<std::string> out;
  for (const auto& var : vars) { // not a structured binding: Clang 14 cannot capture one in the lambda
    const std::string placeholder = "{" + var.first + "}";
    if (std::any_of(texts.begin(), texts.end(),
                    [&](const std::string& t) { return t.find(placeholder) != std::string::npos; }))
      out.push_back(var.first);
  }
  return out;
}

// Every combination of the values of `names` (alphabetical: the last varies fastest); one empty assignment
// when no variable is named.
std::vector<Assignment> combinations(const Variables& vars, const std::vector<std::string>& names) {
  std::vector<Assignment> out{Assignment{}};
  for (const auto& name : names) {
    std::vector<Assignment> next;
    for (const auto& a : out)
      for (const auto& v : vars.at(name)) {
        Assignment b = a;
        b[name] = v;
        next.push_back(std::move(b));
      }
    out = std::move(next);
  }
  return out;
}

// Every string in a TOML tree, for mentioned(); and the same tree with the variables expanded.
void collect_strings(const toml::node& n, std::vector<std::string>& out) {
  if (const auto* s = n.as_string()) out.push_back(s->get());
  if (const auto* t = n.as_table())
    for (const auto& [k, v] : *t)
      collect_strings(v, out);
  if (const auto* a = n.as_array())
    for (const auto& e : *a)
      collect_strings(e, out);
}
void expand_strings(toml::node& n, const Assignment& values) {
  if (auto* s = n.as_string()) s->get() = expand_variables(s->get(), values);
  if (auto* t = n.as_table())
    for (auto&& [k, v] : *t)
      expand_strings(v, values);
  if (auto* a = n.as_array())
    for (auto& e : *a)
      expand_strings(e, values);
}

} // namespace

Variables read_variables(const CaseReader& r) {
  Variables vars;
  const toml::node* n = r.get("for", false);
  if (!n) return vars;
  const toml::table* t = n->as_table();
  if (!t) r.fail("for", n, "must be a table of variables, e.g. for = { d_mm = [0.2, 0.1] }");
  for (const auto& [k, v] : *t) {
    const std::string name(k.str());
    const bool word = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
    });
    if (!word || name == "wetdem" || name == "out" || name == "case" || name == "root")
      r.fail("for", &v, "variable '" + name + "': use letters, digits and '_', not wetdem, out, case, root");
    const toml::array* a = v.as_array();
    if (!a || a->empty()) r.fail("for", &v, "variable '" + name + "' must be a non-empty array of values");
    std::vector<std::string>& values = vars[name];
    for (const toml::node& e : *a) {
      if (e.is_string())
        values.push_back(e.as_string()->get());
      else if (e.is_integer())
        values.push_back(std::to_string(e.as_integer()->get()));
      else if (e.is_floating_point())
        values.push_back(format_number(e.as_floating_point()->get()));
      else
        r.fail("for", &e, "variable '" + name + "': every value must be a string or a number");
    }
  }
  return vars;
}

std::vector<std::vector<std::string>> expanded_commands(const CaseReader& root, const Variables& vars) {
  std::vector<std::vector<std::string>> out;
  for (const auto& command : root.commands("run"))
    for (const Assignment& values : combinations(vars, mentioned(vars, command))) {
      std::vector<std::string> argv;
      for (const auto& arg : command)
        argv.push_back(expand_variables(arg, values));
      out.push_back(std::move(argv));
    }
  return out;
}

std::vector<SceneFromTemplate> expanded_scenes(const CaseReader& root, const Variables& vars) {
  std::vector<SceneFromTemplate> out;
  for (const CaseReader& sc : root.tables("scene", false)) {
    sc.only({"template", "file"});
    SceneFromTemplate t;
    t.template_file = sc.string("template", true);
    check_relative_path(sc, "template", t.template_file);
    const std::string file = sc.string("file", true);
    if (file.find('/') != std::string::npos || file.find("..") != std::string::npos)
      sc.fail("file", sc.get("file", false), "'" + file + "': a file name in the output folder, no '/'");
    for (const Assignment& values : combinations(vars, mentioned(vars, {file}))) {
      t.file = expand_variables(file, values);
      t.values = values;
      out.push_back(t);
    }
  }
  return out;
}

// The [[compare]] blocks as the case means them: [compare_defaults] filled in, each block once per
// combination of the variables it mentions. A block that neither takes a default nor mentions a variable is
// the file's own table; a copy (toml++ copies carry no source) is named by its block's line.
namespace {
// One [[compare]] as written: its table with the defaults filled in (a copy when it takes one), its line and
// the variables it mentions.
struct WrittenBlock {
  const toml::table* table;
  std::size_t line;
  std::vector<std::string> names;
};

WrittenBlock written_block(const toml::table& block, const toml::table* defaults, const Variables& vars,
                           std::deque<toml::table>& copies) {
  bool takes_default = false;
  if (defaults)
    for (const auto& [k, v] : *defaults)
      takes_default = takes_default || !block.contains(k.str());
  const toml::table* full = &block;
  if (takes_default) {
    copies.push_back(block);
    for (const auto& [k, v] : *defaults)
      if (!copies.back().contains(k.str())) copies.back().insert(k, v);
    full = &copies.back();
  }
  std::vector<std::string> texts;
  collect_strings(*full, texts);
  return {full, block.source().begin.line, mentioned(vars, texts)};
}
} // namespace

std::vector<CompareBlock> expanded_compare_blocks(const CaseReader& r, const Variables& vars,
                                                  std::deque<toml::table>& copies) {
  const toml::table* defaults = nullptr;
  if (const toml::node* d = r.get("compare_defaults", false)) {
    defaults = d->as_table();
    if (!defaults) r.fail("compare_defaults", d, "must be a table of [[compare]] keys");
    CaseReader(r.path(), *defaults, "compare_defaults.")
        .only({"reference", "key", "reference_key", "key_tolerance", "gate", "bitwise", "band", "band_k",
               "columns"});
  }
  const toml::node* n = r.get("compare", true);
  const toml::array* a = n->as_array();
  if (!a) r.fail("compare", n, "must be an array of tables");
  if (a->empty()) r.fail("compare", n, "must not be empty");
  std::vector<WrittenBlock> written;
  for (const toml::node& el : *a) {
    if (!el.is_table())
      r.fail("compare", &el, "element " + std::to_string(written.size() + 1) + " must be a table");
    written.push_back(written_block(*el.as_table(), defaults, vars, copies));
  }
  // A run of consecutive blocks over the same variables repeats as a group, one combination after the other
  // (d = 0.2: blocks 1, 2, 3; d = 0.1: blocks 1, 2, 3; ...), so the comparisons keep the order of the copies
  // they replace.
  std::vector<CompareBlock> out;
  for (std::size_t first = 0; first < written.size();) {
    std::size_t last = first + 1;
    while (last < written.size() && written[last].names == written[first].names)
      ++last;
    for (const Assignment& values : combinations(vars, written[first].names))
      for (std::size_t b = first; b < last; ++b) {
        if (values.empty()) {
          out.push_back({written[b].table, written[b].line});
          continue;
        }
        copies.push_back(*written[b].table);
        expand_strings(copies.back(), values);
        out.push_back({&copies.back(), written[b].line});
      }
    first = last;
  }
  return out;
}

} // namespace wetdem::verification
