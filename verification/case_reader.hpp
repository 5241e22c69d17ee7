#pragma once
// The TOML reading layer of case files (case_spec.cpp, case_expansion.cpp): one table at a time, each error
// "<file>:<line>: key '<prefix><key>': <what>", unknown keys refused. Internal to the harness.
#include "core/errors.hpp"
#include "csv.hpp"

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
class CaseReader {
public:
  // `fallback_line`: the line named for a node without a source (a copy made by the expansion of `for`).
  CaseReader(const std::string& path, const toml::table& table, std::string prefix,
             std::size_t fallback_line = 0)
      : path_(path), table_(table), prefix_(std::move(prefix)), fallback_line_(fallback_line) {}

  [[noreturn]] void fail(const std::string& key, const toml::node* node, const std::string& what) const {
    const std::size_t at = node ? node->source().begin.line : 0;
    throw InputError(path_ + ":" + std::to_string(at ? at : line()) + ": key '" + prefix_ + key +
                     "': " + what);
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
      out.emplace_back(path_, *el.as_table(), prefix_ + key + "[" + std::to_string(i + 1) + "].", line());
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

  std::size_t line() const {
    const std::size_t at = table_.source().begin.line;
    return at ? at : fallback_line_;
  }
  const std::string& path() const { return path_; }

private:
  const std::string& path_;
  const toml::table& table_;
  std::string prefix_;
  std::size_t fallback_line_ = 0;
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
