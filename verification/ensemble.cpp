#include "ensemble.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "process.hpp"
#include "toolchain.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <map>
#include <regex>
#include <set>

namespace wetdem::verification {

namespace fs = std::filesystem;

std::vector<std::int64_t> ensemble_seeds(const CaseSpec& spec) {
  if (spec.ensemble_members <= 0)
    throw InputError(spec.path + ": case " + spec.name +
                     " has no seed ensemble (set ensemble_members = N, N >= 3, in its case.toml)");
  std::vector<std::int64_t> s;
  for (std::int64_t seed = spec.ensemble_first_seed; static_cast<int>(s.size()) < spec.ensemble_members;
       ++seed)
    if (std::find(spec.ensemble_exclude.begin(), spec.ensemble_exclude.end(), seed) ==
        spec.ensemble_exclude.end())
      s.push_back(seed);
  return s;
}

std::string with_seed(const std::string& text, std::int64_t seed, int& count) {
  static const std::regex line(R"(^([ \t]*seed[ \t]*=[ \t]*)[0-9]+([ \t]*(#.*)?)$)");
  std::string out;
  count = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    const bool nl = end != std::string::npos;
    if (!nl) end = text.size();
    std::string l = text.substr(start, end - start);
    std::smatch m;
    if (std::regex_match(l, m, line)) {
      l = m[1].str() + std::to_string(seed) + m[2].str();
      ++count;
    }
    out += l;
    if (nl) out += '\n';
    start = end + 1;
  }
  return out;
}

namespace {
struct Moments {
  double mean = 0.0, sd = 0.0, min = HUGE_VAL, max = -HUGE_VAL;
};

// Mean and sample sd (n - 1) of xs without xs[skip] (skip >= xs.size(): all of them).
Moments moments(const std::vector<double>& xs, std::size_t skip = SIZE_MAX) {
  Moments m;
  std::size_t n = 0;
  for (std::size_t i = 0; i < xs.size(); ++i)
    if (i != skip) {
      m.mean += xs[i];
      m.min = std::min(m.min, xs[i]);
      m.max = std::max(m.max, xs[i]);
      ++n;
    }
  m.mean /= static_cast<double>(n);
  double ss = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i)
    if (i != skip) ss += (xs[i] - m.mean) * (xs[i] - m.mean);
  m.sd = n > 1 ? std::sqrt(ss / static_cast<double>(n - 1)) : 0.0;
  return m;
}

bool numeric_column(const CsvTable& t, std::size_t c) {
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    try {
      (void)t.number(i, c);
    } catch (const InputError&) {
      return false;
    }
  return !t.rows.empty();
}

// Every member has the first member's columns and the same keys in the same rows.
void check_members(const std::vector<CsvTable>& members, const std::vector<std::int64_t>& seeds,
                   const std::string& key) {
  if (members.size() < 3 || members.size() != seeds.size())
    throw InputError("ensemble: needs at least 3 members, one per seed");
  const CsvTable& first = members.front();
  const std::size_t kc = first.column(key);
  for (std::size_t m = 1; m < members.size(); ++m) {
    const CsvTable& t = members[m];
    const std::string who = t.path + " (seed " + std::to_string(seeds[m]) + ")";
    if (t.columns != first.columns) throw InputError(who + ": columns differ from " + first.path);
    if (t.rows.size() != first.rows.size())
      throw InputError(who + ": " + std::to_string(t.rows.size()) + " rows, " + first.path + " has " +
                       std::to_string(first.rows.size()));
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      if (t.rows[i][kc] != first.rows[i][kc])
        throw InputError(who + ":" + std::to_string(t.row_lines[i]) + ": key " + key + " = " + t.rows[i][kc] +
                         ", the first member has " + first.rows[i][kc]);
  }
}

std::vector<double> across(const std::vector<CsvTable>& members, std::size_t row, std::size_t col) {
  std::vector<double> xs;
  for (const auto& t : members)
    xs.push_back(t.number(row, col));
  return xs;
}
} // namespace

CsvTable ensemble_statistics(const std::vector<CsvTable>& members, const std::vector<std::int64_t>& seeds,
                             const std::string& key) {
  check_members(members, seeds, key);
  const CsvTable& first = members.front();
  const std::size_t kc = first.column(key);
  std::vector<std::size_t> cols;
  for (std::size_t c = 0; c < first.columns.size(); ++c)
    if (c != kc &&
        std::all_of(members.begin(), members.end(), [c](const CsvTable& t) { return numeric_column(t, c); }))
      cols.push_back(c);
  CsvTable out;
  out.columns.push_back(key);
  for (std::size_t c : cols)
    for (const char* s : {"_mean", "_sd", "_min", "_max"})
      out.columns.push_back(first.columns[c] + s);
  for (std::size_t i = 0; i < first.rows.size(); ++i) {
    std::vector<std::string> row{first.rows[i][kc]};
    for (std::size_t c : cols) {
      const std::vector<double> xs = across(members, i, c);
      for (double x : xs)
        if (!std::isfinite(x))
          throw InputError(first.columns[c] + " @ " + key + "=" + first.rows[i][kc] +
                           ": a member's value is not finite; an ensemble states finite values only");
      const Moments m = moments(xs);
      for (double v : {m.mean, m.sd, m.min, m.max})
        row.push_back(format_number(v));
    }
    out.rows.push_back(std::move(row));
  }
  return out;
}

CsvTable ensemble_members_table(const std::vector<CsvTable>& members,
                                const std::vector<std::int64_t>& seeds) {
  CsvTable out;
  out.columns.push_back("seed");
  out.columns.insert(out.columns.end(), members.front().columns.begin(), members.front().columns.end());
  for (std::size_t m = 0; m < members.size(); ++m)
    for (const auto& r : members[m].rows) {
      std::vector<std::string> row{std::to_string(seeds[m])};
      row.insert(row.end(), r.begin(), r.end());
      out.rows.push_back(std::move(row));
    }
  return out;
}

CsvTable member_of(const CsvTable& members_table, std::int64_t seed) {
  const std::size_t sc = members_table.column("seed");
  CsvTable t;
  t.path = members_table.path + " (seed " + std::to_string(seed) + ")";
  for (std::size_t c = 0; c < members_table.columns.size(); ++c)
    if (c != sc) t.columns.push_back(members_table.columns[c]);
  for (std::size_t i = 0; i < members_table.rows.size(); ++i) {
    const auto& r = members_table.rows[i];
    if (r[sc] != std::to_string(seed)) continue;
    std::vector<std::string> row;
    for (std::size_t c = 0; c < r.size(); ++c)
      if (c != sc) row.push_back(r[c]);
    t.rows.push_back(std::move(row));
    t.row_lines.push_back(i < members_table.row_lines.size() ? members_table.row_lines[i] : 0);
  }
  return t;
}

std::vector<std::int64_t> member_seeds(const CsvTable& members_table) {
  const std::size_t sc = members_table.column("seed");
  std::vector<std::int64_t> seeds;
  for (std::size_t i = 0; i < members_table.rows.size(); ++i) {
    const auto seed = static_cast<std::int64_t>(members_table.number(i, sc));
    if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
  }
  return seeds;
}

std::string first_difference(const CsvTable& stored, const CsvTable& run) {
  if (stored.columns != run.columns) return "the columns differ";
  if (stored.rows.size() != run.rows.size())
    return std::to_string(stored.rows.size()) + " rows stored, " + std::to_string(run.rows.size()) + " now";
  for (std::size_t i = 0; i < stored.rows.size(); ++i)
    for (std::size_t c = 0; c < stored.columns.size(); ++c)
      if (stored.rows[i][c] != run.rows[i][c])
        return "row " + std::to_string(i + 1) + ", " + stored.columns[c] + ": " + stored.rows[i][c] +
               " stored, " + run.rows[i][c] + " now";
  return "";
}

std::string exclusions_text(const CaseSpec& spec) {
  std::string s;
  for (std::size_t i = 0; i < spec.ensemble_exclude.size(); ++i) {
    const std::string why = i < spec.ensemble_exclude_reasons.size() ? spec.ensemble_exclude_reasons[i] : "";
    s += (s.empty() ? "" : "; ") + std::to_string(spec.ensemble_exclude[i]) + " (" +
         (why.empty() ? "no reason given in case.toml" : why) + ")";
  }
  return s;
}

LeaveOneOut leave_one_out(const std::vector<CsvTable>& members, const std::vector<std::int64_t>& seeds,
                          const ComparisonSpec& c) {
  check_members(members, seeds, c.key);
  LeaveOneOut l;
  const CsvTable& first = members.front();
  const std::size_t kc = first.column(c.key);
  for (const ColumnSpec& col : c.columns) {
    const std::size_t cc = first.column(col.name);
    for (std::size_t i = 0; i < first.rows.size(); ++i) {
      const std::vector<double> xs = across(members, i, cc);
      for (std::size_t j = 0; j < xs.size(); ++j) {
        const Moments m = moments(xs, j);
        const double half = std::max(col.k * m.sd, col.abs);
        const double d = std::abs(xs[j] - m.mean);
        const double ratio = half > 0.0 ? d / half : (d == 0.0 ? 0.0 : HUGE_VAL);
        ++l.checks;
        if (d > half) ++l.outside;
        if (ratio > l.worst_ratio || l.worst.empty()) {
          l.worst_ratio = ratio;
          l.worst = col.name + " @ " + c.key + "=" + first.rows[i][kc] + ", seed " + std::to_string(seeds[j]);
        }
      }
    }
  }
  return l;
}

namespace {
// The case folder copied into `to` with every seed line replaced; "" when no file has one.
void copy_with_seed(const CaseSpec& spec, const fs::path& to, std::int64_t seed) {
  fs::create_directories(to);
  int total = 0;
  for (const auto& e : fs::directory_iterator(spec.dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name == "case.toml") continue; // the commands are run from the case spec
    std::string text = read_text_file(e.path().string(), "case file");
    int n = 0;
    text = with_seed(text, seed, n);
    total += n;
    const fs::path target = to / name;
    std::string old;
    if (fs::exists(target)) old = read_text_file(target.string());
    if (old != text) io::write_text_atomically(target, text);
    fs::permissions(target, fs::status(e.path()).permissions());
  }
  std::vector<fs::path> stale; // nothing else: what a member ran is exactly the copy
  for (const auto& e : fs::directory_iterator(to))
    if (e.path().filename() == "case.toml" || !fs::exists(fs::path(spec.dir) / e.path().filename()))
      stale.push_back(e.path());
  for (const auto& p : stale)
    fs::remove_all(p);
  if (total == 0)
    throw InputError(spec.dir + ": no scene or script of case " + spec.name +
                     " has a 'seed = N' line: nothing to vary for an ensemble");
}

// Runs (or reuses) one member; returns the folder holding its results. only_reuse: "" instead of running
// when there is no finished run to reuse.
fs::path run_member(const RunContext& ctx, const CaseSpec& spec, std::int64_t seed,
                    const std::function<void(const std::string&)>& progress, double& member_seconds,
                    bool only_reuse = false) {
  const fs::path root = ensemble_member_out(ctx, spec, seed);
  const fs::path scenes = root / "scenes";
  // A member is reused only when its scenes are what this case would write now and its run succeeded.
  const fs::path stamp = root / "scenes.stamp";
  std::string before;
  if (fs::exists(stamp)) before = read_text_file(stamp.string());
  copy_with_seed(spec, scenes, seed);
  std::vector<fs::path> files; // sorted: the stamp must not depend on the directory's order
  for (const auto& e : fs::directory_iterator(scenes))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string now;
  for (const auto& f : files)
    now += f.filename().string() + "\n" + read_text_file(f.string());
  CaseSpec member = spec;
  member.dir = scenes.string();
  const RunContext mctx{ctx.root, root.string(), ctx.wetdem};
  const fs::path run_json = fs::path(case_out_dir(mctx, spec.name)) / "run.json";
  if (before == now && fs::exists(run_json)) {
    const RunOutcome earlier = read_run_outcome(mctx, spec.name);
    if (earlier.ok) {
      member_seconds = earlier.seconds;
      progress("seed " + std::to_string(seed) + ": reused " + case_out_dir(mctx, spec.name));
      return case_out_dir(mctx, spec.name);
    }
  }
  if (only_reuse) return {};
  fs::remove(stamp);
  const RunOutcome run = run_case(mctx, member);
  write_run_outcome(mctx, spec.name, run);
  if (!run.ok)
    throw CheckFailure("case " + spec.name + ", seed " + std::to_string(seed) + ": " + run.error +
                       "; nothing written (rerun to resume: finished members are reused)");
  io::write_text_atomically(stamp, now);
  member_seconds = run.seconds;
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.1f s", run.seconds);
  progress("seed " + std::to_string(seed) + ": ran in " + secs);
  return case_out_dir(mctx, spec.name);
}

struct EnsembleTarget {
  std::string result, ensemble, key;
  std::vector<const ComparisonSpec*> bands; // the band comparisons it serves (their k, abs)
};

std::vector<EnsembleTarget> targets_of(const CaseSpec& spec) {
  std::vector<EnsembleTarget> t;
  // A band comparison names the result its ensemble is made of; a `band =` (a paper value set against the
  // ensemble) may name another result file with the same key (vg-fit-psd1.csv beside vg-fit.csv) and adds
  // an ensemble only when no band comparison makes it.
  auto find = [&t](const std::string& file) {
    return std::find_if(t.begin(), t.end(), [&](const EnsembleTarget& x) { return x.ensemble == file; });
  };
  for (const ComparisonSpec& c : spec.comparisons) {
    if (c.columns.front().k == 0.0) continue;
    auto it = find(c.reference);
    if (it == t.end()) {
      t.push_back({c.result, c.reference, c.key, {}});
      it = t.end() - 1;
    } else if (it->result != c.result) {
      throw InputError(spec.path + ": " + c.reference + " is the band of two results (" + it->result + ", " +
                       c.result + ")");
    }
    it->bands.push_back(&c);
  }
  for (const ComparisonSpec& c : spec.comparisons)
    if (!c.band.empty() && find(c.band) == t.end()) t.push_back({c.result, c.band, c.key, {}});
  if (t.empty())
    throw InputError(spec.path + ": case " + spec.name +
                     " has no band comparison (columns with k) and no band =");
  return t;
}

std::string seeds_text(const std::vector<std::int64_t>& seeds) {
  std::string s;
  for (auto x : seeds) {
    if (!s.empty()) s += ' ';
    s += std::to_string(x);
  }
  return s;
}

std::string loo_text(const LeaveOneOut& l) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", l.worst_ratio);
  return std::to_string(l.outside) + " of " + std::to_string(l.checks) +
         " member quantities outside the band of the other members (largest |x - mean| / half-width " + buf +
         ": " + l.worst + ")";
}
} // namespace

namespace {
// The stored members of every target (reference/ensemble/<case>/<x>.members.csv), for reuse: each file must
// have been made by this toolchain and build.
std::vector<CsvTable> stored_members(const RunContext& ctx, const std::vector<EnsembleTarget>& targets) {
  std::vector<CsvTable> stored;
  const std::string ours = "toolchain: " + build_toolchain() + " (" + build_type() + ")";
  for (const EnsembleTarget& t : targets) {
    const fs::path ens = fs::path(ctx.root) / t.ensemble;
    const fs::path file = ens.parent_path() / (ens.stem().string() + ".members.csv");
    if (!fs::exists(file))
      throw InputError(file.string() +
                       ": no stored members to reuse (generate the ensemble without reusing)");
    CsvTable m = read_csv(file.string());
    const bool same = std::any_of(m.comments.begin(), m.comments.end(),
                                  [&](const std::string& c) { return c.rfind(ours, 0) == 0; });
    if (!same)
      throw InputError(file.string() + ": its members were not made by this build (" + ours.substr(11) +
                       "): reusing them would mix toolchains in one ensemble; generate without reusing");
    stored.push_back(std::move(m));
  }
  return stored;
}

// The seeds every stored members file holds.
std::set<std::int64_t> seeds_in_all(const std::vector<CsvTable>& stored) {
  std::set<std::int64_t> common;
  for (std::size_t i = 0; i < stored.size(); ++i) {
    const auto s = member_seeds(stored[i]);
    std::set<std::int64_t> these(s.begin(), s.end());
    if (i == 0) {
      common = these;
      continue;
    }
    std::set<std::int64_t> both;
    std::set_intersection(common.begin(), common.end(), these.begin(), these.end(),
                          std::inserter(both, both.begin()));
    common = both;
  }
  return common;
}

std::string stored_date(const CsvTable& members) {
  for (const auto& c : members.comments)
    if (c.rfind("toolchain: ", 0) == 0) return c.substr(11);
  return "?";
}
} // namespace

std::vector<UpdateLine> update_ensembles(const RunContext& ctx, const CaseSpec& spec,
                                         const std::string& version, const std::string& date,
                                         const std::function<void(const std::string&)>& progress,
                                         const EnsembleOptions& options) {
  const std::vector<std::int64_t> seeds = ensemble_seeds(spec);
  const std::vector<EnsembleTarget> targets = targets_of(spec);
  const std::vector<CsvTable> stored =
      options.reuse_stored ? stored_members(ctx, targets) : std::vector<CsvTable>{};
  const std::set<std::int64_t> storable = seeds_in_all(stored);
  // The first stored seed of the ensemble is rerun all the same: the check that the stored members are what
  // this build and these scenes give.
  const auto check = std::find_if(seeds.begin(), seeds.end(), [&](auto s) { return storable.count(s) > 0; });
  const std::int64_t check_seed = check == seeds.end() ? -1 : *check;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<CsvTable>> members(targets.size()); // [target][seed]
  std::vector<std::int64_t> taken, rerun_checked, ran;
  double member_seconds = 0.0; // the members' own run steps, also of those reused from an earlier invocation
  for (auto seed : seeds) {
    double m = 0.0;
    const bool may_take = storable.count(seed) > 0 && seed != check_seed;
    fs::path dir = run_member(ctx, spec, seed, progress, m, may_take);
    if (dir.empty()) { // a stored member, not rerun
      for (std::size_t t = 0; t < targets.size(); ++t)
        members[t].push_back(member_of(stored[t], seed));
      taken.push_back(seed);
      progress("seed " + std::to_string(seed) + ": taken from the stored members");
      continue;
    }
    member_seconds += m;
    for (std::size_t t = 0; t < targets.size(); ++t) {
      members[t].push_back(read_csv((dir / targets[t].result).string()));
      if (storable.count(seed) == 0) continue;
      const std::string diff = first_difference(member_of(stored[t], seed), members[t].back());
      if (!diff.empty())
        throw CheckFailure(
            "case " + spec.name + ", seed " + std::to_string(seed) + ", " + targets[t].result +
            ": the run differs from its stored member (" + diff +
            "): the stored members belong to another model or scene; nothing written, generate "
            "the ensemble without reusing them");
    }
    (storable.count(seed) ? rerun_checked : ran).push_back(seed);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<UpdateLine> lines;
  std::vector<std::pair<fs::path, std::string>> texts; // everything is built before anything is written
  for (std::size_t ti = 0; ti < targets.size(); ++ti) {
    const EnsembleTarget& t = targets[ti];
    CsvTable stats = ensemble_statistics(members[ti], seeds, t.key);
    stats.comments = {
        "kind: ensemble",
        "source: seed ensemble of case " + spec.name + ", result " + t.result + " (" + spec.shows + ")",
        "command: wetdem reference update --case " + spec.name + " --ensemble" +
            (options.reuse_stored ? " --reuse-stored" : ""),
        "seeds: " + seeds_text(seeds),
        "members: " + std::to_string(seeds.size()),
        "toolchain: " + build_toolchain(),
        "build: " + build_type(),
        "version: wetdem " + version,
        "date: " + date,
        "columns: per key, <name>_mean, <name>_sd (sample, n - 1), <name>_min, <name>_max over the "
        "members; members file " +
            fs::path(t.ensemble).stem().string() + ".members.csv",
        "band: pass when |value - mean| <= max(k sd, abs), k and abs per column in cases/" + spec.name +
            "/case.toml (docs/reproducibility.md)"};
    if (!spec.ensemble_exclude.empty()) stats.comments.push_back("excluded: " + exclusions_text(spec));
    if (!taken.empty())
      stats.comments.push_back(
          "stored members: seeds " + seeds_text(taken) + " taken from the members file (" +
          stored_date(stored[ti]) + "), not rerun; seed" + (rerun_checked.size() > 1 ? "s " : " ") +
          seeds_text(rerun_checked) + " rerun and equal to the stored rows in every cell; seeds " +
          (ran.empty() ? std::string("none") : seeds_text(ran)) + " run now");
    std::string change = "new ensemble of " + std::to_string(seeds.size()) + " seeds";
    if (!taken.empty()) change += " (" + std::to_string(taken.size()) + " stored members reused)";
    for (const ComparisonSpec* b : t.bands) {
      const LeaveOneOut l = leave_one_out(members[ti], seeds, *b);
      stats.comments.push_back("leave-one-out: " + loo_text(l));
      change += "; leave-one-out " + std::to_string(l.outside) + "/" + std::to_string(l.checks) + " outside";
    }
    const std::string text = to_csv_text(stats);
    parse_reference(text, t.ensemble); // refuses NaN and incomplete provenance
    const fs::path path = fs::path(ctx.root) / t.ensemble;
    texts.emplace_back(path, text);
    CsvTable all = ensemble_members_table(members[ti], seeds);
    all.comments = {"members of " + t.ensemble + ": " + t.result + " of case " + spec.name + " per seed",
                    "toolchain: " + build_toolchain() + " (" + build_type() + "), wetdem " + version + ", " +
                        date};
    if (!taken.empty())
      all.comments.push_back("seeds " + seeds_text(taken) + ": stored members of " + stored_date(stored[ti]) +
                             ", reused (seed " + seeds_text(rerun_checked) + " rerun and equal)");
    texts.emplace_back(path.parent_path() / (path.stem().string() + ".members.csv"), to_csv_text(all));
    lines.push_back({t.ensemble, change, true});
  }
  for (const auto& [path, text] : texts) {
    fs::create_directories(path.parent_path());
    io::write_text_atomically(path, text);
  }
  char secs[128];
  std::snprintf(secs, sizeof secs, "%.0f s wall summed over the members' runs, this invocation %.0f s",
                member_seconds, seconds);
  std::string log;
  log += "\n## " + date + ": `wetdem reference update --case " + spec.name + " --ensemble" +
         (options.reuse_stored ? " --reuse-stored" : "") + "` (wetdem " + version + ", " + build_toolchain() +
         " " + build_type() + "; seeds " + seeds_text(seeds) + "; member runs " + secs +
         (taken.empty() ? std::string() : "; stored members reused: seeds " + seeds_text(taken)) + ")\n\n";
  for (const auto& l : lines)
    log += "- `" + l.reference + "`: " + l.change + "\n";
  io::append_text_atomically(fs::path(ctx.root) / "reference" / "CHANGELOG.md", log);
  return lines;
}

std::string ensemble_member_out(const RunContext& ctx, const CaseSpec& spec, std::int64_t seed) {
  return (fs::path(ctx.out) / (spec.name + "-ensemble") / ("seed-" + std::to_string(seed))).string();
}

void run_ensemble_member(const RunContext& ctx, const CaseSpec& spec, std::int64_t seed,
                         const std::function<void(const std::string&)>& progress) {
  const auto seeds = ensemble_seeds(spec);
  if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end())
    throw InputError("--member " + std::to_string(seed) + ": not a seed of case " + spec.name +
                     "'s ensemble (" + seeds_text(seeds) + ")");
  double seconds = 0.0;
  run_member(ctx, spec, seed, progress, seconds);
}

} // namespace wetdem::verification
