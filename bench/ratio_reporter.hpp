#pragma once
// A console reporter that prints, beside each run, its time as a ratio to the family's baseline run: the
// first run whose name starts with the same prefix (the name up to its second '/'). So a table reads
// "this configuration is N x the baseline", measured in the same process, side by side.
#include <benchmark/benchmark.h>
#include <cstdio>
#include <map>
#include <string>

namespace wetdem::bench {

// What a run's ratio compares: its real time per iteration, or its CPU time per item of its "batch" counter
// (a run evaluating `batch` queries per iteration; CPU time, since wall time is noisy on a shared machine).
enum class RatioMeasure { real_time, cpu_per_batch_item };

class RatioReporter : public benchmark::ConsoleReporter {
public:
  explicit RatioReporter(RatioMeasure measure = RatioMeasure::real_time) : measure_(measure) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      const std::string name = r.benchmark_name();
      const std::size_t first = name.find('/');
      const std::string family =
          name.substr(0, first == std::string::npos ? first : name.find('/', first + 1));
      const double t = value(r);
      const auto [it, inserted] = baseline_.emplace(family, std::make_pair(name, t));
      if (measure_ == RatioMeasure::cpu_per_batch_item)
        std::printf("    CPU %8.3f %s/%s, ratio to %-28s %7.3f\n", t,
                    benchmark::GetTimeUnitString(r.time_unit),
                    r.time_unit == benchmark::kNanosecond ? "query" : "item", it->second.first.c_str(),
                    t / it->second.second);
      else
        std::printf("    ratio to baseline %-40s %8.3f%s\n", it->second.first.c_str(), t / it->second.second,
                    inserted ? "  (baseline)" : "");
    }
  }

private:
  double value(const Run& r) const {
    if (measure_ == RatioMeasure::real_time) return r.GetAdjustedRealTime();
    const auto batch = r.counters.find("batch");
    return r.GetAdjustedCPUTime() / (batch == r.counters.end() ? 1.0 : batch->second.value);
  }

  RatioMeasure measure_;
  std::map<std::string, std::pair<std::string, double>> baseline_;
};

// BENCHMARK_MAIN with the ratio reporter.
inline int run_with_ratios(int argc, char** argv, RatioMeasure measure = RatioMeasure::real_time) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter(measure);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

} // namespace wetdem::bench
