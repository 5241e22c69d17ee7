#include "parallel.hpp"

#include "core/errors.hpp"
#include "process.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <thread>

namespace wetdem::verification {

namespace fs = std::filesystem;

std::vector<RunOutcome>
run_cases_in_parallel(const RunContext& ctx, const std::vector<CaseSpec>& cases, int jobs,
                      const std::function<void(std::size_t, const RunOutcome&)>& done) {
  require_input(jobs >= 1, "--jobs", jobs, "must be >= 1");
  const fs::path logs = fs::path(ctx.out) / "logs";
  fs::create_directories(logs);
  std::vector<RunOutcome> outcomes(cases.size());
  // Start order: the higher tiers first (their cases are the long ones: a 16-minute case started last would
  // set the wall time alone), in case order within a tier; outcomes and reports stay in case order.
  std::vector<std::size_t> order(cases.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cases[a].tier > cases[b].tier; });
  std::atomic<std::size_t> next{0};
  std::mutex report;
  auto worker = [&] {
    for (std::size_t k = next++; k < cases.size(); k = next++) {
      const std::size_t i = order[k];
      const std::string& name = cases[i].name;
      const fs::path log = logs / (name + ".log");
      fs::remove(log);
      fs::remove(fs::path(case_out_dir(ctx, name)) / "run.json"); // never read a stale record
      int rc = 0;
      try { // the child has its own per-case timeout; after SIGINT/SIGTERM no new case starts
        std::vector<std::string> argv{ctx.wetdem, "verify", "--root", ctx.root, "--out",
                                      ctx.out,    "--case", name,     "--step", "run"};
        if (ctx.resume) argv.push_back("--resume"); // the child goes on after the case's finished commands
        rc = run_process(argv, ctx.root, log.string());
      } catch (const Interrupted&) {
        return;
      }
      RunOutcome o;
      try {
        o = read_run_outcome(ctx, name);
      } catch (const InputError&) {
        o.ok = false;
        o.error =
            "wetdem verify --step run exited with " + std::to_string(rc) + " (see logs/" + name + ".log)";
      }
      outcomes[i] = o;
      const std::lock_guard<std::mutex> lock(report);
      done(i, o);
    }
  };
  // The children run under this verify's lock of --out (runner.hpp OutputLock): they take none of their own.
  setenv("WETDEM_VERIFY_LOCK_HELD", "1", 1);
  std::vector<std::thread> threads;
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(jobs), cases.size());
  for (std::size_t t = 0; t < n; ++t)
    threads.emplace_back(worker);
  for (auto& t : threads)
    t.join();
  throw_if_interrupted();
  return outcomes;
}

} // namespace wetdem::verification
