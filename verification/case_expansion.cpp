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
  for (const auto& [name, values] : vars)
    if (std::any_of(texts.begin(), texts.end(),
                    [&](const std::string& t) { return t.find("{" + name + "}") != std::string::npos; }))
      out.push_back(name);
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
  std::vector<CompareBlock> out;
  const toml::node* n = r.get("compare", true);
  const toml::array* a = n->as_array();
  if (!a) r.fail("compare", n, "must be an array of tables");
  if (a->empty()) r.fail("compare", n, "must not be empty");
  std::size_t i = 0;
  for (const toml::node& el : *a) {
    ++i;
    const toml::table* block = el.as_table();
    if (!block) r.fail("compare", &el, "element " + std::to_string(i) + " must be a table");
    const std::size_t line = block->source().begin.line;
    bool takes_default = false;
    if (defaults)
      for (const auto& [k, v] : *defaults)
        takes_default = takes_default || !block->contains(k.str());
    toml::table merged;
    if (takes_default) {
      merged = *block;
      for (const auto& [k, v] : *defaults)
        if (!merged.contains(k.str())) merged.insert(k, v);
    }
    const toml::table& full = takes_default ? merged : *block;
    std::vector<std::string> texts;
    collect_strings(full, texts);
    const std::vector<std::string> names = mentioned(vars, texts);
    if (names.empty() && !takes_default) {
      out.push_back({block, line});
      continue;
    }
    for (const Assignment& values : combinations(vars, names)) {
      copies.push_back(full);
      expand_strings(copies.back(), values);
      out.push_back({&copies.back(), line});
    }
  }
  return out;
}

} // namespace wetdem::verification
