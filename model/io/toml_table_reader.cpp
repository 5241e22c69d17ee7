#include "io/toml_table_reader.hpp"

#include "core/errors.hpp"

namespace wetdem::io {

TomlTableReader::TomlTableReader(std::string file, const toml::table& table, std::size_t fallback_line)
    : file_(std::move(file)), table_(table), fallback_line_(fallback_line) {}

std::size_t TomlTableReader::line() const {
  const std::size_t at = table_.source().begin.line;
  return at ? at : fallback_line_;
}

std::size_t TomlTableReader::line_of(const toml::node* at) const {
  const std::size_t own = at ? at->source().begin.line : 0;
  return own ? own : line();
}

void TomlTableReader::fail(const std::string& key, const toml::node* at, const std::string& what) const {
  fail_at_line(line_of(at), label(key) + ": " + what);
}

void TomlTableReader::fail_at_line(std::size_t line, const std::string& text) const {
  throw InputError(file_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + text);
}

double TomlTableReader::number_value(const toml::node& n) {
  return n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
}

} // namespace wetdem::io
