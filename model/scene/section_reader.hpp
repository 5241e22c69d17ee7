#pragma once
// Reads one TOML table of a scene file key by key (io/toml_table_reader.hpp, the reader case files share),
// remembering which keys were used, so that finish() can reject every key the scene format does not know
// (with its line and the allowed keys). Internal to the scene parser.
#include "io/toml_table_reader.hpp"
#include "scene/keys.hpp"

#include <optional>
#include <string>
#include <toml++/toml.h>
#include <vector>

namespace wetdem::scene {

class SectionReader final : public io::TomlTableReader {
public:
  SectionReader(const toml::table& table, std::string section, std::string file);
  SectionReader(const SectionReader&) = default;
  using TomlTableReader::fail;

  // A number (integers are accepted); InputError if missing (required) or not a number.
  double number(const std::string& key);
  std::optional<double> optional_number(const std::string& key);
  std::int64_t integer(const std::string& key);
  std::optional<std::int64_t> optional_integer(const std::string& key);
  std::optional<std::string> optional_string(const std::string& key);
  std::optional<bool> optional_boolean(const std::string& key);
  std::optional<std::vector<double>> optional_number_array(const std::string& key);
  const toml::table* optional_table(const std::string& key);
  // An array of any elements (e.g. rows of a table); nullptr if absent. InputError if not an array.
  const toml::array* optional_array(const std::string& key);
  // Through a declaration (scene/keys.hpp): the value as written in the file (not converted to SI), its
  // default when absent (InputError "missing" when it has none), rejected outside the declared range.
  double number(const SceneKey& key);
  std::int64_t integer(const SceneKey& key);
  bool boolean(const SceneKey& key);
  // Absent: nullopt (no default applied); present: range-checked.
  std::optional<double> optional_number(const SceneKey& key);
  std::optional<std::int64_t> optional_integer(const SceneKey& key);
  // Every element range-checked and converted to SI; absent: empty.
  std::vector<double> si_numbers(const SceneKey& key);
  // The key's value in SI units (to_si of number(key)).
  double si_number(const SceneKey& key) { return to_si(key.unit, number(key)); }
  // Rejects `value` (of this key, as written) unless it lies in the declared range.
  void check(const SceneKey& key, double value) const {
    require(key.range.contains(value), std::string(key.name), std::string(key.allowed));
  }

  // InputError "<file>:<line>: [section] key = value: <allowed>" for the key's value.
  [[noreturn]] void reject(const std::string& key, const std::string& allowed) const;
  void require(bool ok, const std::string& key, const std::string& allowed) const {
    if (!ok) reject(key, allowed);
  }
  // Rejects every key not read so far.
  void finish() const;

  const std::string& section() const { return section_; }

private:
  std::string label(const std::string& key) const override { return "[" + section_ + "] " + key; }
  const toml::node& at(const std::string& key, const char* type) const;
  // The key's node (marked as read) or nullptr; InputError "must be <what>" when it is not of `type`.
  const toml::node* optional_node(const std::string& key, toml::node_type type, const char* what);
  [[noreturn]] void fail(const toml::source_region& where, const std::string& what) const {
    fail_at_line(where.begin.line, "[" + section_ + "] " + what);
  }

  std::string section_;
  std::vector<std::string> known_;
};

} // namespace wetdem::scene
