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
#include <fstream>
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
  for (std::int64_t seed = spec.ensemble_first_seed; static_cast<int>(s.size()) < spec.ensemble_members; ++seed)
    if (std::find(spec.ensemble_exclude.begin(), spec.ensemble_exclude.end(), seed) == spec.ensemble_exclude.end())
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
  for (std::size_t i = 0; i < t.rows.size(); ++i) try {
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
    if (c != kc && std::all_of(members.begin(), members.end(), [c](const CsvTable& t) { return numeric_column(t, c); }))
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

CsvTable ensemble_members_table(const std::vector<CsvTable>& members, const std::vector<std::int64_t>& seeds) {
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

// Runs (or reuses) one member; returns the folder holding its results.
fs::path run_member(const RunContext& ctx, const CaseSpec& spec, std::int64_t seed,
                    const std::function<void(const std::string&)>& progress, double& member_seconds) {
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
    throw InputError(spec.path + ": case " + spec.name + " has no band comparison (columns with k) and no band =");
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

std::vector<UpdateLine> update_ensembles(const RunContext& ctx, const CaseSpec& spec, const std::string& version,
                                         const std::string& date,
                                         const std::function<void(const std::string&)>& progress) {
  const std::vector<std::int64_t> seeds = ensemble_seeds(spec);
  const std::vector<EnsembleTarget> targets = targets_of(spec);
  const auto start = std::chrono::steady_clock::now();
  std::vector<fs::path> dirs;
  double member_seconds = 0.0; // the members' own run steps, also of those reused from an earlier invocation
  for (auto seed : seeds) {
    double m = 0.0;
    dirs.push_back(run_member(ctx, spec, seed, progress, m));
    member_seconds += m;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<UpdateLine> lines;
  std::vector<std::pair<fs::path, std::string>> texts; // everything is built before anything is written
  for (const EnsembleTarget& t : targets) {
    std::vector<CsvTable> members;
    for (const auto& d : dirs)
      members.push_back(read_csv((d / t.result).string()));
    CsvTable stats = ensemble_statistics(members, seeds, t.key);
    stats.comments = {"kind: ensemble",
                      "source: seed ensemble of case " + spec.name + ", result " + t.result + " (" + spec.shows + ")",
                      "command: wetdem reference update --case " + spec.name + " --ensemble",
                      "seeds: " + seeds_text(seeds),
                      "members: " + std::to_string(seeds.size()),
                      "toolchain: " + build_toolchain(),
                      "build: " + build_type(),
                      "version: wetdem " + version,
                      "date: " + date,
                      "columns: per key, <name>_mean, <name>_sd (sample, n - 1), <name>_min, <name>_max over the "
                      "members; members file " + fs::path(t.ensemble).stem().string() + ".members.csv",
                      "band: pass when |value - mean| <= max(k sd, abs), k and abs per column in cases/" + spec.name +
                          "/case.toml (docs/reproducibility.md)"};
    std::string change = "new ensemble of " + std::to_string(seeds.size()) + " seeds";
    for (const ComparisonSpec* b : t.bands) {
      const LeaveOneOut l = leave_one_out(members, seeds, *b);
      stats.comments.push_back("leave-one-out: " + loo_text(l));
      change += "; leave-one-out " + std::to_string(l.outside) + "/" + std::to_string(l.checks) + " outside";
    }
    const std::string text = to_csv_text(stats);
    parse_reference(text, t.ensemble); // refuses NaN and incomplete provenance
    const fs::path path = fs::path(ctx.root) / t.ensemble;
    texts.emplace_back(path, text);
    CsvTable all = ensemble_members_table(members, seeds);
    all.comments = {"members of " + t.ensemble + ": " + t.result + " of case " + spec.name + " per seed",
                    "toolchain: " + build_toolchain() + " (" + build_type() + "), wetdem " + version + ", " + date};
    texts.emplace_back(path.parent_path() / (path.stem().string() + ".members.csv"), to_csv_text(all));
    lines.push_back({t.ensemble, change, true});
  }
  for (const auto& [path, text] : texts) {
    fs::create_directories(path.parent_path());
    io::write_text_atomically(path, text);
  }
  char secs[96];
  std::snprintf(secs, sizeof secs, "%.0f s wall summed over the members' runs, this invocation %.0f s",
                member_seconds, seconds);
  std::string log;
  log += "\n## " + date + ": `wetdem reference update --case " + spec.name + " --ensemble` (wetdem " + version +
         ", " + build_toolchain() + " " + build_type() + "; seeds " + seeds_text(seeds) + "; member runs " + secs + ")\n\n";
  for (const auto& l : lines)
    log += "- `" + l.reference + "`: " + l.change + "\n";
  std::ofstream(fs::path(ctx.root) / "reference" / "CHANGELOG.md", std::ios::app) << log;
  return lines;
}

std::string ensemble_member_out(const RunContext& ctx, const CaseSpec& spec, std::int64_t seed) {
  return (fs::path(ctx.out) / (spec.name + "-ensemble") / ("seed-" + std::to_string(seed))).string();
}

void run_ensemble_member(const RunContext& ctx, const CaseSpec& spec, std::int64_t seed,
                         const std::function<void(const std::string&)>& progress) {
  const auto seeds = ensemble_seeds(spec);
  if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end())
    throw InputError("--member " + std::to_string(seed) + ": not a seed of case " + spec.name + "'s ensemble (" +
                     seeds_text(seeds) + ")");
  double seconds = 0.0;
  run_member(ctx, spec, seed, progress, seconds);
}

} // namespace wetdem::verification
