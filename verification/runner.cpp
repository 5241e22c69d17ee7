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
#include <sstream>
#include <sys/file.h>
#include <unistd.h>
#include <utility>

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

namespace {
// A case's scene files (case.toml [[scene]]), expanded from their templates; an error names the template.
struct SceneFiles {
  std::vector<std::pair<std::string, std::string>> files; // file name, text
  std::string error;
};
SceneFiles expand_scenes(const CaseSpec& spec) {
  SceneFiles out;
  for (const SceneFromTemplate& scene : spec.scenes) {
    const fs::path from = fs::path(spec.dir) / scene.template_file;
    std::ifstream in(from);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) {
      out.error = "scene template " + from.string() + ": cannot read it";
      return out;
    }
    out.files.emplace_back(scene.file, expand_variables(text.str(), scene.values));
  }
  return out;
}

// A case's commands with {wetdem} {out} {case} {root} substituted.
std::vector<std::vector<std::string>> expand_commands(const RunContext& ctx, const CaseSpec& spec,
                                                      const fs::path& dir) {
  const std::map<std::string, std::string> values{
      {"wetdem", ctx.wetdem}, {"out", fs::absolute(dir).string()}, {"case", spec.dir}, {"root", ctx.root}};
  std::vector<std::vector<std::string>> commands;
  for (const auto& command : spec.run) {
    std::vector<std::string> argv;
    for (const auto& arg : command)
      argv.push_back(substitute(arg, values));
    commands.push_back(std::move(argv));
  }
  return commands;
}

json run_record(const RunContext& ctx, const SceneFiles& scenes,
                const std::vector<std::vector<std::string>>& commands, std::size_t done) {
  json files = json::object();
  for (const auto& [file, text] : scenes.files)
    files[file] = text;
  json lines = json::array();
  for (std::size_t k = 0; k < done; ++k)
    lines.push_back(command_line(commands[k]));
  return {{"build", ctx.build}, {"scenes", files}, {"finished", lines}};
}

// How many of the commands an earlier run step finished, by its record: 0 (start over) when there is none,
// it is unreadable, or its build, scene files or a finished command line differ from this run's.
std::size_t finished_commands(const RunContext& ctx, const fs::path& dir, const SceneFiles& scenes,
                              const std::vector<std::vector<std::string>>& commands, std::string& why) {
  const fs::path file = dir / run_record_file;
  std::ifstream in(file);
  if (!in) {
    why = "no " + std::string(run_record_file);
    return 0;
  }
  json record;
  try {
    record = json::parse(in);
    const json want = run_record(ctx, scenes, commands, commands.size());
    if (record.at("build") != want.at("build")) {
      why = "its commands ran with another build (" + record.at("build").get<std::string>() + ")";
      return 0;
    }
    if (record.at("scenes") != want.at("scenes")) {
      why = "its scene files changed";
      return 0;
    }
    const json& done = record.at("finished");
    if (!done.is_array() || done.size() > commands.size()) {
      why = "its record lists more commands than the case has";
      return 0;
    }
    for (std::size_t k = 0; k < done.size(); ++k)
      if (done[k] != want.at("finished")[k]) {
        why = "its command " + std::to_string(k + 1) + " changed";
        return 0;
      }
    return done.size();
  } catch (const json::exception& e) {
    why = file.string() + " is unreadable (" + e.what() + ")";
    return 0;
  }
}

bool is_wetdem_run(const RunContext& ctx, const std::vector<std::string>& argv) {
  return argv.size() >= 2 && argv[0] == ctx.wetdem && argv[1] == "run";
}
// A case's `wetdem run` that does not choose how to resume itself (--resume / --resume-or-start excludes
// both, so a case command that already names one is run as written).
bool takes_resume_or_start(const RunContext& ctx, const std::vector<std::string>& argv) {
  if (!is_wetdem_run(ctx, argv)) return false;
  for (const std::string& a : argv)
    if (a == "--resume" || a.rfind("--resume=", 0) == 0 || a == "--resume-or-start") return false;
  return true;
}
} // namespace

RunOutcome run_case(const RunContext& ctx, const CaseSpec& spec) {
  throw_if_interrupted();
  const fs::path dir = case_out_dir(ctx, spec.name);
  const SceneFiles scenes = expand_scenes(spec);
  RunOutcome o;
  if (!scenes.error.empty()) {
    o.ok = false;
    o.error = scenes.error;
    return o;
  }
  const std::vector<std::vector<std::string>> commands = expand_commands(ctx, spec, dir);
  std::string why;
  const std::size_t first = ctx.resume ? finished_commands(ctx, dir, scenes, commands, why) : 0;
  if (first == 0) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& [file, text] : scenes.files) // written before any command
      io::write_text_atomically(dir / file, text);
  }
  o.kept_commands = first;
  if (ctx.resume)
    append_log_line((dir / "run.log").string(),
                    first > 0 ? "wetdem verify --resume: " + std::to_string(first) + " of " +
                                    std::to_string(commands.size()) + " command(s) finished earlier, kept"
                              : "wetdem verify --resume: starting over (" + why + ")");
  const auto start = std::chrono::steady_clock::now();
  const double limit = case_timeout_s(spec);
  for (std::size_t k = first; k < commands.size(); ++k) {
    std::vector<std::string> argv = commands[k];
    if (ctx.resume && takes_resume_or_start(ctx, argv)) argv.push_back("--resume-or-start"); // its checkpoint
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
    io::write_text_atomically(dir / run_record_file, run_record(ctx, scenes, commands, k + 1).dump(2) + "\n");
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

// outcome.json and run.json through nlohmann's typed mapping (to_json/from_json found by ADL). Numbers that
// may be NaN (a missing result row) are written as null and read back as NaN; a status that is not one of
// status_names is rejected (InputError), never read as another status.
namespace {
json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
double number_or_nan(const json& v) {
  return v.is_null() ? std::nan("") : v.get<double>();
}
} // namespace

void to_json(json& j, Status s) {
  j = to_string(s);
}
void from_json(const json& j, Status& s) {
  s = parse_status(j.get<std::string>());
}

namespace {
// Each field of a row and its key, once for both directions.
template <class T> using RowField = std::pair<const char*, T ComparisonRow::*>;
constexpr RowField<std::string> row_texts[] = {
    {"case", &ComparisonRow::case_name}, {"quantity", &ComparisonRow::quantity},
    {"result", &ComparisonRow::result},  {"column", &ComparisonRow::column},
    {"key", &ComparisonRow::key},        {"source", &ComparisonRow::source},
    {"note", &ComparisonRow::note}};
constexpr RowField<double> row_numbers[] = {{"value", &ComparisonRow::value},
                                            {"reference", &ComparisonRow::reference},
                                            {"deviation", &ComparisonRow::deviation},
                                            {"tolerance", &ComparisonRow::tolerance}};
constexpr RowField<bool> row_flags[] = {{"within_tolerance", &ComparisonRow::within},
                                        {"gate", &ComparisonRow::gate}};
} // namespace

void to_json(json& j, const ComparisonRow& r) {
  j = json::object();
  for (const auto& [key, field] : row_texts)
    j[key] = r.*field;
  for (const auto& [key, field] : row_numbers)
    j[key] = number_or_null(r.*field);
  for (const auto& [key, field] : row_flags)
    j[key] = r.*field;
  j["status"] = r.status;
  j["reference_kind"] = to_string(r.reference_kind);
  j["reference_in_band"] = r.reference_in_band ? json(*r.reference_in_band) : json(nullptr);
  // For the reader of the file only (not read back): deviation / |reference|.
  j["relative_deviation"] =
      number_or_null(r.reference != 0.0 ? r.deviation / std::abs(r.reference) : std::nan(""));
}
void from_json(const json& j, ComparisonRow& r) {
  for (const auto& [key, field] : row_texts)
    j.at(key).get_to(r.*field);
  for (const auto& [key, field] : row_numbers)
    r.*field = number_or_nan(j.at(key));
  for (const auto& [key, field] : row_flags)
    j.at(key).get_to(r.*field);
  j.at("status").get_to(r.status);
  r.reference_kind =
      parse_reference_kind(j.at("reference_kind").get<std::string>(), "outcome.json: reference_kind");
  if (const json& b = j.at("reference_in_band"); !b.is_null()) r.reference_in_band = b.get<bool>();
}
json to_json(const ComparisonRow& r) {
  return r;
}

// run.json's and a figure's keys are the members' names.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RunOutcome, ok, error, seconds)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FigureOutcome, name, title, png, svg, script, message)

void to_json(json& j, const CaseOutcome& o) {
  j = {{"case", o.name},       {"run", o.run},   {"error", o.error},
       {"failed", o.failed()}, {"rows", o.rows}, {"figures", o.figures}};
}
void from_json(const json& j, CaseOutcome& o) {
  j.at("case").get_to(o.name);
  j.at("run").get_to(o.run);
  j.at("error").get_to(o.error);
  j.at("rows").get_to(o.rows);
  j.at("figures").get_to(o.figures);
}

namespace {
// The record in `p` as a T: InputError naming the file when it is absent, not JSON, or not a T.
template <class T> T read_json_record(const fs::path& p, const std::string& what) {
  std::ifstream f(p);
  if (!f) throw InputError(p.string() + ": no " + what + " (run the earlier step first)");
  try {
    return json::parse(f).get<T>();
  } catch (const json::exception& e) {
    throw InputError(p.string() + ": damaged " + what + " (" + e.what() + "); run the earlier step again");
  } catch (const InputError& e) {
    throw InputError(p.string() + ": damaged " + what + " (" + e.what() + "); run the earlier step again");
  }
}
} // namespace

void write_run_outcome(const RunContext& ctx, const std::string& case_name, const RunOutcome& run) {
  io::write_text_atomically(fs::path(case_out_dir(ctx, case_name)) / "run.json", json(run).dump(2) + "\n");
}

RunOutcome read_run_outcome(const RunContext& ctx, const std::string& case_name) {
  return read_json_record<RunOutcome>(fs::path(case_out_dir(ctx, case_name)) / "run.json", "run step record");
}

void write_outcome(const RunContext& ctx, const CaseOutcome& o) {
  io::write_text_atomically(fs::path(case_out_dir(ctx, o.name)) / "outcome.json", json(o).dump(2) + "\n");
}

CaseOutcome read_outcome(const RunContext& ctx, const std::string& case_name) {
  return read_json_record<CaseOutcome>(fs::path(case_out_dir(ctx, case_name)) / "outcome.json",
                                       "case outcome");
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
