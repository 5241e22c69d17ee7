#include "scene/section_reader.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <sstream>

namespace wetdem::scene {

SectionReader::SectionReader(const toml::table& table, std::string section, std::string file)
    : TomlTableReader(std::move(file), table), section_(std::move(section)) {}

double SectionReader::number(const SceneKey& key) {
  const std::string name(key.name);
  if (!has(name) && key.has_default()) {
    known_.push_back(name);
    return key.fallback;
  }
  const double x = number(name);
  check(key, x);
  return x;
}

std::int64_t SectionReader::integer(const SceneKey& key) {
  const std::string name(key.name);
  if (!has(name) && key.has_default()) {
    known_.push_back(name);
    return static_cast<std::int64_t>(key.fallback);
  }
  const std::int64_t n = integer(name);
  check(key, static_cast<double>(n));
  return n;
}

bool SectionReader::boolean(const SceneKey& key) {
  return optional_boolean(std::string(key.name)).value_or(key.fallback != 0.0);
}

std::optional<double> SectionReader::optional_number(const SceneKey& key) {
  const auto x = optional_number(std::string(key.name));
  if (x) check(key, *x);
  return x;
}

std::optional<std::int64_t> SectionReader::optional_integer(const SceneKey& key) {
  const auto n = optional_integer(std::string(key.name));
  if (n) check(key, static_cast<double>(*n));
  return n;
}

std::vector<double> SectionReader::si_numbers(const SceneKey& key) {
  std::vector<double> out;
  if (auto list = optional_number_array(std::string(key.name)))
    for (double x : *list) {
      check(key, x);
      out.push_back(to_si(key.unit, x));
    }
  return out;
}

const toml::node& SectionReader::at(const std::string& key, const char* type) const {
  const toml::node* n = node(key);
  if (!n) fail(table().source(), key + ": missing; a " + std::string(type) + " is required");
  return *n;
}

void SectionReader::reject(const std::string& key, const std::string& allowed) const {
  const toml::node* n = node(key);
  if (!n) fail(table().source(), key + ": missing; " + allowed);
  std::ostringstream v;
  {
    if (auto s = n->value_exact<std::string>())
      v << '"' << *s << '"';
    else if (auto d = n->value<double>())
      v << *d;
    else
      v << "(" << n->type() << ")";
  }
  fail(n->source(), key + " = " + v.str() + ": " + allowed);
}

double SectionReader::number(const std::string& key) {
  known_.push_back(key);
  at(key, "number");
  return *typed(key, io::is_number, "must be a number")->value<double>();
}

std::optional<double> SectionReader::optional_number(const std::string& key) {
  if (!has(key)) {
    known_.push_back(key);
    return std::nullopt;
  }
  return number(key);
}

std::int64_t SectionReader::integer(const std::string& key) {
  known_.push_back(key);
  at(key, "whole number");
  return *typed(key, io::is_integer, "must be a whole number")->value<std::int64_t>();
}

std::optional<std::int64_t> SectionReader::optional_integer(const std::string& key) {
  if (!has(key)) {
    known_.push_back(key);
    return std::nullopt;
  }
  return integer(key);
}

std::optional<std::string> SectionReader::optional_string(const std::string& key) {
  known_.push_back(key);
  const toml::node* n = typed(key, io::is_string, "must be a string");
  if (!n) return std::nullopt;
  return *n->value<std::string>();
}

std::optional<bool> SectionReader::optional_boolean(const std::string& key) {
  known_.push_back(key);
  const toml::node* n = typed(key, io::is_boolean, "must be true or false");
  if (!n) return std::nullopt;
  return *n->value<bool>();
}

std::optional<std::vector<double>> SectionReader::optional_number_array(const std::string& key) {
  known_.push_back(key);
  const toml::node* n = typed(
      key, [](const toml::node& x) { return x.is_array(); }, "must be an array of numbers");
  if (!n) return std::nullopt;
  std::vector<double> out;
  for (const toml::node& e : *n->as_array()) {
    if (!e.is_number()) fail(key, &e, "every element must be a number");
    out.push_back(*e.value<double>());
  }
  return out;
}

const toml::node* SectionReader::optional_node(const std::string& key, toml::node_type type,
                                               const char* what) {
  known_.push_back(key);
  return typed(
      key, [type](const toml::node& x) { return x.type() == type; }, std::string("must be ") + what);
}

const toml::table* SectionReader::optional_table(const std::string& key) {
  const toml::node* n = optional_node(key, toml::node_type::table, "a table");
  return n ? n->as_table() : nullptr;
}

const toml::array* SectionReader::optional_array(const std::string& key) {
  const toml::node* n = optional_node(key, toml::node_type::array, "an array");
  return n ? n->as_array() : nullptr;
}

void SectionReader::finish() const {
  for (auto&& [k, v] : table()) {
    const std::string name(k.str());
    if (std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
    std::string allowed;
    for (const auto& a : known_)
      allowed += (allowed.empty() ? "" : ", ") + a;
    fail(k.source(), name + ": unknown key; allowed: " + allowed);
  }
}

} // namespace wetdem::scene
