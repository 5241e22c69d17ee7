#include "runner.hpp"

#include "core/errors.hpp"
#include "csv.hpp"
#include "io/atomic_file.hpp"
#include "process.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/file.h>
#include <unistd.h>

namespace wetdem::verification {

namespace fs = std::filesystem;
using nlohmann::json;

bool CaseOutcome::failed() const {
  if (!run.ok || !error.empty()) return true;
  for (const auto& r : rows)
    if (r.status == Status::fail) return true;
  return false;
}

std::string case_out_dir(const RunContext& ctx, const std::string& case_name) {
  return (fs::path(ctx.out) / case_name).string();
}

double case_timeout_s(const CaseSpec& spec) {
  if (spec.timeout_s > 0.0) return spec.timeout_s;
  switch (spec.tier) {
  case Tier::fast:
    return default_timeout_fast_s;
  case Tier::full:
    return default_timeout_full_s;
  case Tier::study:
    return default_timeout_study_s;
  }
  return default_timeout_study_s;
}

RunOutcome run_case(const RunContext& ctx, const CaseSpec& spec) {
  throw_if_interrupted();
  const fs::path dir = case_out_dir(ctx, spec.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::map<std::string, std::string> values{
      {"wetdem", ctx.wetdem}, {"out", fs::absolute(dir).string()}, {"case", spec.dir}, {"root", ctx.root}};
  RunOutcome o;
  const auto start = std::chrono::steady_clock::now();
  const double limit = case_timeout_s(spec);
  for (const auto& command : spec.run) {
    std::vector<std::string> argv;
    for (const auto& arg : command)
      argv.push_back(substitute(arg, values));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int rc = run_process(argv, spec.dir, (dir / "run.log").string(), std::max(limit - elapsed, 1e-3));
    if (rc == timed_out_code) {
      o.ok = false;
      o.error = "timed out after " + format_number(limit) + " s (timeout_s): " + command_line(argv) +
                " (see " + spec.name + "/run.log)";
      break;
    }
    if (rc != 0) {
      o.ok = false;
      o.error =
          "exit code " + std::to_string(rc) + ": " + command_line(argv) + " (see " + spec.name + "/run.log)";
      break;
    }
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

CaseOutcome compare_case(const RunContext& ctx, const CaseSpec& spec, const RunOutcome& run,
                         BitwiseMode bitwise) {
  CaseOutcome o;
  o.name = spec.name;
  o.run = run;
  const fs::path dir = case_out_dir(ctx, spec.name);
  fs::create_directories(dir);
  for (const ComparisonSpec& c : spec.comparisons) {
    if (!comparison_selected(c, bitwise)) continue;
    // The reference is input: a broken one (NaN, no provenance, unknown column) is an InputError.
    const LoadedReference ref = load_reference(ctx.root, c);
    if (auto skipped = bitwise_skip(spec.name, c, ref.reference)) {
      o.rows.push_back(*skipped);
      continue;
    }
    try {
      const CsvTable result = read_csv((dir / c.result).string());
      auto rows = compare_tables(spec.name, c, result, ref.reference, ref.band ? &*ref.band : nullptr);
      o.rows.insert(o.rows.end(), rows.begin(), rows.end());
    } catch (const InputError& e) { // the run did not produce what the case expects
      o.error += (o.error.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (bitwise != BitwiseMode::only) o.figures = render_figures(spec, dir.string(), ctx.root);
  return o;
}

json to_json(const ComparisonRow& r) {
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  const double rel = r.reference != 0.0 ? r.deviation / std::abs(r.reference) : std::nan("");
  return {{"case", r.case_name},
          {"quantity", r.quantity},
          {"result", r.result},
          {"column", r.column},
          {"key", r.key},
          {"value", num(r.value)},
          {"reference", num(r.reference)},
          {"source", r.source},
          {"deviation", num(r.deviation)},
          {"relative_deviation", num(rel)},
          {"tolerance", num(r.tolerance)},
          {"within_tolerance", r.within},
          {"gate", r.gate},
          {"status", to_string(r.status)},
          {"note", r.note}};
}

namespace {
ComparisonRow row_from_json(const json& j) {
  auto num = [](const json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
  ComparisonRow r;
  r.case_name = j.at("case");
  r.quantity = j.at("quantity");
  r.result = j.at("result");
  r.column = j.at("column");
  r.key = j.at("key");
  r.value = num(j.at("value"));
  r.reference = num(j.at("reference"));
  r.source = j.at("source");
  r.deviation = num(j.at("deviation"));
  r.tolerance = num(j.at("tolerance"));
  r.within = j.at("within_tolerance");
  r.gate = j.at("gate");
  const std::string s = j.at("status");
  r.status = s == "pass"      ? Status::pass
             : s == "fail"    ? Status::fail
             : s == "skipped" ? Status::skipped
                              : Status::reported;
  r.note = j.at("note");
  return r;
}

json read_json(const fs::path& p, const std::string& what) {
  std::ifstream f(p);
  if (!f) throw InputError(p.string() + ": no " + what + " (run the earlier step first)");
  try {
    return json::parse(f);
  } catch (const json::exception& e) {
    throw InputError(p.string() + ": damaged " + what + " (" + e.what() + "); run the earlier step again");
  }
}

json run_json(const RunOutcome& run) {
  return {{"ok", run.ok}, {"error", run.error}, {"seconds", run.seconds}};
}
RunOutcome run_from_json(const json& j) {
  return {j.at("ok"), j.at("error"), j.at("seconds")};
}
} // namespace

void write_run_outcome(const RunContext& ctx, const std::string& case_name, const RunOutcome& run) {
  io::write_text_atomically(fs::path(case_out_dir(ctx, case_name)) / "run.json",
                            run_json(run).dump(2) + "\n");
}

RunOutcome read_run_outcome(const RunContext& ctx, const std::string& case_name) {
  return run_from_json(read_json(fs::path(case_out_dir(ctx, case_name)) / "run.json", "run step record"));
}

void write_outcome(const RunContext& ctx, const CaseOutcome& o) {
  json rows = json::array(), figures = json::array();
  for (const auto& r : o.rows)
    rows.push_back(to_json(r));
  for (const auto& f : o.figures)
    figures.push_back(
        {{"name", f.name}, {"title", f.title}, {"png", f.png}, {"script", f.script}, {"message", f.message}});
  const json j = {{"case", o.name},       {"run", run_json(o.run)}, {"error", o.error},
                  {"failed", o.failed()}, {"rows", rows},           {"figures", figures}};
  io::write_text_atomically(fs::path(case_out_dir(ctx, o.name)) / "outcome.json", j.dump(2) + "\n");
}

CaseOutcome read_outcome(const RunContext& ctx, const std::string& case_name) {
  const json j = read_json(fs::path(case_out_dir(ctx, case_name)) / "outcome.json", "case outcome");
  CaseOutcome o;
  o.name = j.at("case");
  o.run = run_from_json(j.at("run"));
  o.error = j.at("error");
  for (const auto& r : j.at("rows"))
    o.rows.push_back(row_from_json(r));
  for (const auto& f : j.at("figures"))
    o.figures.push_back({f.at("name"), f.at("title"), f.at("png"), f.at("script"), f.at("message")});
  return o;
}

OutputLock::OutputLock(const std::string& file, bool exclusive, const std::string& what) {
  fs::create_directories(fs::path(file).parent_path());
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(what + ": cannot create the lock file " + file + ": " + std::strerror(errno));
  if (::flock(fd_, (exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK) { // e.g. ENOLCK, ENOSYS: a shared filesystem without flock (docs/cluster.md)
      const std::string why = std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      throw InputError(what + ": cannot lock " + file + ": " + why +
                       " (the filesystem must support flock; docs/cluster.md)");
    }
    char holder[32] = {0};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "";
    pid.erase(std::remove(pid.begin(), pid.end(), '\n'), pid.end());
    throw InputError(what + ": another wetdem verify" + (pid.empty() ? "" : " (pid " + pid + ")") +
                     " is writing there (lock " + file + "); wait for it or choose another --out");
  }
  if (exclusive) {
    const std::string me = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    } // the pid is only for the message
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_); // releases the lock; the file stays (removing it would race a new locker)
}

} // namespace wetdem::verification
