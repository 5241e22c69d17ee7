#include "golden.hpp"

#include "core/errors.hpp"
#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "process.hpp"
#include "reference.hpp"
#include "toolchain.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace wetdem::verification {

namespace fs = std::filesystem;

namespace {
// Data rows and column names only: the provenance lines (dates) do not count as a change.
bool same_data(const CsvTable& a, const CsvTable& b) {
  return a.columns == b.columns && a.rows == b.rows;
}

// The kind a result would be stored as: its own `# kind:` line (closed-form commands write theirs), else
// golden.
ReferenceKind kind_of_result(const CsvTable& result, const std::string& where) {
  for (const auto& c : result.comments)
    if (c.rfind("kind:", 0) == 0) {
      std::string k = c.substr(5);
      k.erase(0, k.find_first_not_of(" \t"));
      return parse_reference_kind(k, where);
    }
  return ReferenceKind::golden;
}
} // namespace

std::string diff_summary(const std::optional<CsvTable>& old_table, const CsvTable& new_table,
                         const std::string& key) {
  if (!old_table) return "new file (" + std::to_string(new_table.rows.size()) + " rows)";
  const CsvTable& o = *old_table;
  if (same_data(o, new_table)) return "unchanged";
  std::string s = std::to_string(o.rows.size()) + " -> " + std::to_string(new_table.rows.size()) + " rows";
  for (const auto& c : o.columns)
    if (!new_table.find_column(c)) s += "; column " + c + " removed";
  for (const auto& c : new_table.columns)
    if (!o.find_column(c)) s += "; column " + c + " added";
  if (o.rows.size() != new_table.rows.size() || !o.find_column(key) || !new_table.find_column(key)) return s;
  for (const auto& c : new_table.columns) {
    const auto oc = o.find_column(c);
    if (!oc || c == key) continue;
    const std::size_t nc = *new_table.find_column(c);
    double worst = 0.0, worst_rel = 0.0;
    std::string at;
    for (std::size_t i = 0; i < o.rows.size(); ++i) {
      if (o.rows[i][*oc] == new_table.rows[i][nc]) continue;
      double a = 0.0, b = 0.0;
      try {
        a = o.number(i, *oc);
        b = new_table.number(i, nc);
      } catch (const InputError&) {
        at = at.empty() ? o.rows[i][*oc] + " -> " + new_table.rows[i][nc] : at;
        worst = HUGE_VAL;
        continue;
      }
      const double d = std::abs(b - a);
      if (!(d <= worst)) {
        worst = d;
        worst_rel = a != 0.0 ? d / std::abs(a) : HUGE_VAL;
        at = key + "=" + new_table.rows[i][*new_table.find_column(key)];
      }
    }
    if (!at.empty())
      s += "; " + c + ": max |change| " + number_text(worst, 3) + " (rel " + number_text(worst_rel, 3) +
           ") at " + at;
  }
  return s;
}

std::string reference_text_for(const CsvTable& result, const CaseSpec& spec, const std::string& version,
                               const std::string& date) {
  CsvTable t = result;
  const bool has_kind = [&] {
    for (const auto& c : t.comments)
      if (c.rfind("kind:", 0) == 0) return true;
    return false;
  }();
  if (!has_kind) {
    std::vector<std::string> header{"kind: golden",
                                    "source: golden run of case " + spec.name + " (" + spec.shows + ")"};
    for (const auto& cmd : spec.run)
      header.push_back("command: " + command_line(cmd));
    header.push_back("version: wetdem " + version);
    if (spec.seed) header.push_back("seed: " + std::to_string(*spec.seed));
    // What a bitwise comparison needs to know whether this build can reproduce the bits (toolchain.hpp).
    header.push_back("toolchain: " + build_toolchain());
    header.push_back("build: " + build_type());
    t.comments.insert(t.comments.begin(), header.begin(), header.end());
  }
  t.comments.push_back("date: " + date + " (written by: wetdem reference update --case " + spec.name + ")");
  const std::string text = to_csv_text(t);
  parse_reference(text, "new reference for " + spec.name); // refuses NaN and incomplete provenance
  return text;
}

namespace {
// The earlier run in ctx.out/<case>/ that `reference update --from` takes its results from: it must exist
// and, when verify recorded it (run.json), have succeeded.
void require_earlier_run(const RunContext& ctx, const CaseSpec& spec) {
  const fs::path dir = case_out_dir(ctx, spec.name);
  if (!fs::is_directory(dir))
    throw InputError("--from " + ctx.out + ": no folder " + dir.string() +
                     " (the outputs of `wetdem verify --case " + spec.name + " --out " + ctx.out + "`)");
  if (!fs::exists(dir / "run.json")) return; // the case's commands run by hand into this layout
  const RunOutcome run = read_run_outcome(ctx, spec.name);
  if (!run.ok)
    throw CheckFailure("case " + spec.name + ": the earlier run in " + dir.string() +
                       " failed, nothing updated: " + run.error);
}

// Every result a comparison names, before any reference is written: a missing one must not leave the
// references half updated.
void require_results(const RunContext& ctx, const CaseSpec& spec) {
  for (const ComparisonSpec& c : spec.comparisons) {
    const fs::path p = fs::path(case_out_dir(ctx, spec.name)) / c.result;
    if (!fs::exists(p))
      throw InputError(p.string() + ": result of case " + spec.name + " not found, nothing updated");
  }
}
} // namespace

std::vector<UpdateLine> update_references(const RunContext& ctx, const CaseSpec& spec,
                                          const std::string& version, const std::string& date,
                                          ResultSource source) {
  if (source == ResultSource::earlier_run) {
    require_earlier_run(ctx, spec);
  } else {
    const RunOutcome run = run_case(ctx, spec);
    if (!run.ok)
      throw CheckFailure("case " + spec.name + ": the run step failed, nothing updated: " + run.error);
  }
  require_results(ctx, spec);
  std::vector<UpdateLine> lines;
  std::set<std::string> done;
  for (const ComparisonSpec& c : spec.comparisons) {
    if (!done.insert(c.reference).second) continue;
    if (c.columns.front().k > 0.0) { // a seed band: only `reference update --ensemble` writes it
      lines.push_back({c.reference, "skipped: a seed ensemble is written by --ensemble", false});
      continue;
    }
    const fs::path ref_path = fs::path(ctx.root) / c.reference;
    std::optional<CsvTable> old_table;
    ReferenceKind old_kind = ReferenceKind::golden;
    if (fs::exists(ref_path)) {
      const Reference old = read_reference(ref_path.string());
      if (!is_regenerable(old.provenance.kind)) {
        lines.push_back({c.reference,
                         "skipped: a " + to_string(old.provenance.kind) + " reference is never regenerated",
                         false});
        continue;
      }
      old_table = old.table;
      old_kind = old.provenance.kind;
    }
    const std::string result_path = (fs::path(case_out_dir(ctx, spec.name)) / c.result).string();
    const CsvTable result = read_csv(result_path);
    // A case that compares a model run with a closed form must never overwrite the closed form with its run
    // (nor a golden run with a closed form): a reference is rewritten only by a result of its own kind.
    const ReferenceKind new_kind = kind_of_result(result, result_path);
    if (old_table && new_kind != old_kind) {
      lines.push_back({c.reference,
                       "skipped: a " + to_string(old_kind) + " reference is rewritten only from a " +
                           to_string(old_kind) + " result (" + c.result + " would be " + to_string(new_kind) +
                           ")",
                       false});
      continue;
    }
    const std::string change = diff_summary(old_table, result, c.key);
    if (change == "unchanged") {
      lines.push_back({c.reference, change, false});
      continue;
    }
    const std::string text = reference_text_for(result, spec, version, date);
    fs::create_directories(ref_path.parent_path());
    io::write_text_atomically(ref_path, text); // never a golden cut mid-row
    lines.push_back({c.reference, change, true});
  }
  std::ostringstream log;
  log << "\n## " << date << ": `wetdem reference update --case " << spec.name
      << (source == ResultSource::earlier_run ? " --from " + ctx.out : std::string()) << "` (wetdem "
      << version << ")\n\n";
  for (const auto& l : lines)
    log << "- `" << l.reference << "`: " << l.change << "\n";
  io::append_text_atomically(fs::path(ctx.root) / "reference" / "CHANGELOG.md", log.str());
  return lines;
}

} // namespace wetdem::verification
