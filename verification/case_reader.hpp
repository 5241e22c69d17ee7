#pragma once
// The TOML reading layer of case files (case_spec.cpp, case_expansion.cpp): one table at a time, each error
// "<file>:<line>: key '<prefix><key>': <what>", unknown keys refused. The reader itself is the one scene
// files use too (io/toml_table_reader.hpp). Internal to the harness.
#include "core/errors.hpp"
#include "csv.hpp"
#include "io/toml_table_reader.hpp"

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <utility>
#include <vector>

namespace wetdem::verification {

// Reads one TOML table of a case file, naming file, line and key in every error.
class CaseReader final : public io::TomlTableReader {
public:
  // `fallback_line`: the line named for a node without a source (a copy made by the expansion of `for`).
  CaseReader(const std::string& path, const toml::table& table, std::string prefix,
             std::size_t fallback_line = 0)
      : TomlTableReader(path, table, fallback_line), prefix_(std::move(prefix)) {}
  CaseReader(const CaseReader&) = default;

  // Unknown keys are errors: a misspelt 'gate' must not silently leave the default.
  void only(const std::set<std::string>& allowed) const {
    for (const auto& [k, v] : table()) {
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
    const toml::node* n = node(key);
    if (!n && required) fail(key, nullptr, "missing (required)");
    return n;
  }

  std::string string(const std::string& key, bool required, const std::string& fallback = "") const {
    const toml::node* n = get(key, required);
    if (!n) return fallback;
    typed(key, io::is_string, "must be a string");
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
    const double v = number_value(*typed(key, io::is_number, "must be a number"));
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
    return typed(key, io::is_boolean, "must be true or false")->as_boolean()->get();
  }

  std::optional<std::pair<double, double>> range(const std::string& key) const {
    const toml::node* n = get(key, false);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
      fail(key, n, "must be [min, max], two numbers");
    const double lo = number_value((*a)[0]), hi = number_value((*a)[1]);
    if (!(lo < hi)) fail(key, n, "min must be < max");
    return std::make_pair(lo, hi);
  }

  // An array of tables (TOML [[key]] or key = [{...}, ...]); each element gets its own Reader.
  std::vector<CaseReader> tables(const std::string& key, bool required) const {
    std::vector<CaseReader> out;
    const toml::node* n = get(key, required);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, n, "must be an array of tables");
    if (required && a->empty()) fail(key, n, "must not be empty");
    std::size_t i = 0;
    for (const toml::node& el : *a) {
      if (!el.is_table()) fail(key, &el, "element " + std::to_string(i + 1) + " must be a table");
      out.emplace_back(file(), *el.as_table(), prefix_ + key + "[" + std::to_string(i + 1) + "].", line());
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

  const std::string& path() const { return file(); }

private:
  std::string label(const std::string& key) const override { return "key '" + prefix_ + key + "'"; }

  std::string prefix_;
};

// A file named in the spec stays inside its folder: no absolute paths, no '..'.
inline void check_relative_path(const CaseReader& r, const std::string& key, const std::string& value) {
  const std::filesystem::path p(value);
  bool up = false;
  for (const auto& part : p)
    if (part == "..") up = true;
  if (p.is_absolute() || up)
    r.fail(key, r.get(key, false), "'" + value + "': must be a relative path without '..'");
}

} // namespace wetdem::verification
