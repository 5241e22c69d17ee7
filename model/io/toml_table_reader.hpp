#pragma once
// The one reader of TOML tables, shared by the scene files (scene/section_reader.hpp) and the case files
// (verification/case_reader.hpp): one table of a file, read key by key, every error an InputError
// "<file>:<line>: <the key as the format names it>: <what>". Each format says how it names a key (label())
// and which keys it allows; the lookups, the type checks and the file:line of every message are here.
#include <cstddef>
#include <string>
#include <toml++/toml.h>

namespace wetdem::io {

class TomlTableReader {
public:
  const std::string& file() const { return file_; }
  const toml::table& table() const { return table_; }
  bool has(std::string_view key) const { return table_.contains(key); }
  // The node of `key`, nullptr when absent.
  const toml::node* node(const std::string& key) const { return table_.get(key); }
  // The table's line; `fallback_line` for a table without a source (a copy made by an expansion).
  std::size_t line() const;
  // The line a message about `at` names: its own, else the table's.
  std::size_t line_of(const toml::node* at) const;

  // InputError "<file>:<line>: <label(key)>: <what>" at the line of `at` (the table's when null).
  [[noreturn]] void fail(const std::string& key, const toml::node* at, const std::string& what) const;
  // InputError "<file>:<line>: <text>" (":<line>" left out when no line is known).
  [[noreturn]] void fail_at_line(std::size_t line, const std::string& text) const;

  // The node of `key` when present; InputError "<label>: <must_be>" when is(node) is false.
  template <class Is>
  const toml::node* typed(const std::string& key, Is is, const std::string& must_be) const {
    const toml::node* n = node(key);
    if (n && !is(*n)) fail(key, n, must_be);
    return n;
  }
  // A number node's value (a TOML integer is a number too).
  static double number_value(const toml::node& n);

protected:
  TomlTableReader(std::string file, const toml::table& table, std::size_t fallback_line = 0);
  TomlTableReader(const TomlTableReader&) = default;
  ~TomlTableReader() = default;
  // How the format's messages name a key: "[packing] cells" (scenes), "key 'compare[2].gate'" (cases).
  virtual std::string label(const std::string& key) const = 0;

private:
  std::string file_;
  const toml::table& table_;
  std::size_t fallback_line_ = 0;
};

// The predicates typed() takes.
inline bool is_number(const toml::node& n) {
  return n.is_number();
}
inline bool is_integer(const toml::node& n) {
  return n.is_integer();
}
inline bool is_string(const toml::node& n) {
  return n.is_string();
}
inline bool is_boolean(const toml::node& n) {
  return n.is_boolean();
}

} // namespace wetdem::io
