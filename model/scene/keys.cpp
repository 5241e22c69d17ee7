#include "scene/keys.hpp"

#include "bridge/law.hpp"
#include "core/number_text.hpp"
#include "dem/cell.hpp"

#include <cstdio>

namespace wetdem::scene {

std::string_view to_string(KeyType t) {
  static constexpr std::array<std::string_view, 8> names{"number", "whole number", "true/false", "string",
                                                         "name",   "numbers",      "rows",       "table"};
  return names[static_cast<std::size_t>(t)];
}

std::string_view to_string(Unit u) {
  static constexpr std::array<std::string_view, 7> names{"", "mm", "kPa", "MPa", "deg", "kg/m^3", "N/m"};
  return names[static_cast<std::size_t>(u)];
}

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Choices that come from a registry in the model rather than from the declaration's text.
std::string allowed_text(const SceneKey& k) {
  if (k.section == "bridges" && k.name == "law") return join(bridge::bridge_law_names());
  if (k.section == "boundary" && k.name == "kind") return dem::boundary_names.allowed();
  return std::string(k.allowed);
}

std::string default_text(const SceneKey& k) {
  if (!k.has_default()) return std::string(k.default_doc);
  if (k.type == KeyType::boolean) return k.fallback != 0.0 ? "true" : "false";
  return number_text(k.fallback, 10);
}

// Markdown table cells may not hold '|'.
std::string cell(std::string_view text) {
  std::string out;
  for (char c : text)
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}
} // namespace

std::string scene_keys_markdown() {
  std::string md =
      "# Scene keys\n\n"
      "Generated from model/scene/keys.hpp (every key is declared there once); do not edit by hand.\n"
      "Regenerate with `build/release/tests/scene/scene_keys_doc docs/scene-keys.md`; the test\n"
      "`scene-keys-doc` fails when this file is out of date. Units are those written in the scene\n"
      "file (SI inside the model).\n";
  std::string_view section;
  for (const SceneKey& k : scene_keys) {
    if (k.section != section) {
      section = k.section;
      md += "\n## [" + std::string(section) +
            "]\n\n| key | type | unit | default | allowed | meaning |\n"
            "| --- | --- | --- | --- | --- | --- |\n";
    }
    md += "| `" + std::string(k.name) + "` | " + std::string(to_string(k.type)) + " | " +
          std::string(to_string(k.unit)) + " | " + cell(default_text(k)) + " | " + cell(allowed_text(k)) +
          " | " + cell(k.doc) + " |\n";
  }
  return md;
}

} // namespace wetdem::scene
