#include "root.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace wetdem::verification {

namespace fs = std::filesystem;

bool is_root(const std::string& dir) {
  std::error_code ec;
  return !dir.empty() && fs::is_directory(fs::path(dir) / "cases", ec) &&
         fs::is_directory(fs::path(dir) / "reference", ec);
}

std::string resolve_root(const std::optional<std::string>& explicit_root,
                         const std::string& compiled_default) {
  if (explicit_root) {
    if (!is_root(*explicit_root))
      throw InputError("--root " + *explicit_root + ": not a folder with cases/ and reference/");
    return fs::absolute(*explicit_root).lexically_normal().string();
  }
  if (const char* env = std::getenv("WETDEM_ROOT"); env && *env) {
    if (!is_root(env))
      throw InputError(std::string("WETDEM_ROOT=") + env + ": not a folder with cases/ and reference/");
    return fs::absolute(env).lexically_normal().string();
  }
  if (is_root(compiled_default)) return fs::path(compiled_default).lexically_normal().string();
  std::error_code ec; // an installed wetdem: <prefix>/bin/wetdem with <prefix>/share/wetdem/{cases,reference}
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "wetdem";
    if (is_root(installed.string())) return installed.lexically_normal().string();
  }
  for (fs::path p = fs::current_path(); !p.empty(); p = p.parent_path()) {
    if (is_root(p.string())) return p.string();
    if (p == p.root_path()) break;
  }
  throw InputError("no repository root (a folder with cases/ and reference/): tried --root, $WETDEM_ROOT, " +
                   compiled_default +
                   ", <prefix>/share/wetdem and the current folder's parents; pass --root DIR");
}

std::vector<CaseSpec> discover_cases(const std::string& root, const std::vector<std::string>& only,
                                     std::optional<Tier> tier) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(fs::path(root) / "cases"))
    if (entry.is_directory() && fs::exists(entry.path() / "case.toml"))
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  for (const auto& n : only)
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      std::string known;
      for (const auto& k : names)
        known += (known.empty() ? "" : ", ") + k;
      throw InputError("--case " + n + ": no such case (cases: " + known + ")");
    }
  std::vector<CaseSpec> cases;
  for (const auto& n : names) {
    // Unselected cases are not even parsed: one broken spec does not stop the others' ctest tests.
    if (!only.empty() && std::find(only.begin(), only.end(), n) == only.end()) continue;
    CaseSpec c = parse_case_spec((fs::path(root) / "cases" / n / "case.toml").string());
    // An explicitly named case runs whatever its tier; otherwise a tier includes the tiers below it.
    if (only.empty() && tier && c.tier > *tier) continue;
    cases.push_back(std::move(c));
  }
  return cases;
}

} // namespace wetdem::verification
