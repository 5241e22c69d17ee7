#pragma once
// Copies expanded (case_spec.hpp): the case's variables (`for`), the commands, scenes and [[compare]] blocks
// that mention them, and [compare_defaults]. Internal to the harness.
#include "case_reader.hpp"
#include "case_spec.hpp"

#include <deque>
#include <map>
#include <string>
#include <vector>

namespace wetdem::verification {

// The case's variables (case.toml `for`), name -> values as written (numbers in their shortest form).
using Variables = std::map<std::string, std::vector<std::string>>;
Variables read_variables(const CaseReader& root);

// The run commands, each once per combination of the variables it mentions.
std::vector<std::vector<std::string>> expanded_commands(const CaseReader& root, const Variables& vars);
// The [[scene]] entries, each once per combination of the variables its file name mentions.
std::vector<SceneFromTemplate> expanded_scenes(const CaseReader& root, const Variables& vars);

// A [[compare]] block as the case means it ([compare_defaults] filled in, the variables expanded) and the
// line of the block it came from (toml++ copies carry no source).
struct CompareBlock {
  const toml::table* table;
  std::size_t line;
};
// `copies` keeps the expanded tables (their addresses stay valid while it lives).
std::vector<CompareBlock> expanded_compare_blocks(const CaseReader& root, const Variables& vars,
                                                  std::deque<toml::table>& copies);

} // namespace wetdem::verification
