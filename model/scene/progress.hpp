#pragma once
// Progress of the long phases of a run (issue #18): the radius expansion, each consolidation and each suction
// step's relaxation report, at most once per interval, their phase, step, the criterion that still blocks
// equilibrium against its target, and an ETA. The reports only read the simulation (dem::RelaxObserver):
// a run is the same bit for bit with and without them.
//
// ETA: from the trend of the blocking criterion's ratio to its target, fitted (least squares of its log
// against the step) over the last 10 s of checks (at least 8), when the fitted slope is negative by more
// than twice its standard error; then ln(ratio now) / -slope steps to reach the target, over the step rate,
// or the time to max_steps when that comes first. Without such a trend: unknown (the time to max_steps is
// still said).
#include "dem/simulation.hpp"

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <string>

namespace wetdem::scene {

struct ProgressStatus {
  std::string phase; // "radius expansion", "consolidation 1/2 (100 kPa)", "relaxation 3/10 (5 kPa)"
  std::int64_t step = 0, max_steps = 0;
  std::string criterion;            // the one furthest from its target: "unbalanced force", ...
  double value = 0.0, target = 0.0; // its value and target
  double fraction = 0.0;            // of the phase done, in [0, 1] (a bar)
  static constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
  double eta_seconds = unknown;       // NaN: no trend
  bool eta_is_max_steps = false;      // the ETA is the time to max_steps (reached before the trend's)
  double max_steps_seconds = unknown; // time to max_steps at the current step rate
};

// "radius expansion: step 12350/2000000, unbalanced force 0.032 -> 0.01, ETA 41 s": the phase, step_text
// ("step 12350/2000000, unbalanced force 0.032 -> 0.01") and eta_text ("ETA 41 s", "ETA unknown (no trend;
// max_steps in 6 min 10 s)").
std::string status_line(const ProgressStatus& s);
std::string step_text(const ProgressStatus& s);
std::string eta_text(const ProgressStatus& s);

using StatusSink = std::function<void(const ProgressStatus&)>;

// A dem::RelaxObserver that reports a relaxation's progress to `sink`, first after `interval` seconds, then
// at most once per interval (the clock is read at the relaxation's checks, every check_every steps).
class RelaxProgressReporter {
public:
  RelaxProgressReporter(std::string phase, double interval, StatusSink sink);
  void operator()(const dem::RelaxProgress& p);

private:
  struct Sample {
    double t;
    double step;
    double log_ratio; // ln(value / target) of the blocking criterion
  };
  ProgressStatus status(const dem::RelaxProgress& p, double t) const;

  std::string phase_;
  double interval_;
  StatusSink sink_;
  std::chrono::steady_clock::time_point start_;
  double last_report_ = 0.0;
  std::deque<Sample> samples_;
};

// The observer for one phase (empty when there is no sink).
dem::RelaxObserver relax_reporter(const std::string& phase, double interval, const StatusSink& sink);

} // namespace wetdem::scene
