#include "scene/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace wetdem::scene {

namespace {
constexpr double window_seconds = 10.0;      // the checks the trend is fitted over
constexpr std::size_t min_trend_samples = 8; // checks needed for a trend

std::string duration_text(double s) {
  char buf[48];
  if (s < 99.5)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5940.0)
    std::snprintf(buf, sizeof buf, "%.0f min %02.0f s", std::floor(s / 60.0), std::fmod(s, 60.0));
  else
    std::snprintf(buf, sizeof buf, "%.0f h %02.0f min", std::floor(s / 3600.0), std::fmod(s / 60.0, 60.0));
  return buf;
}

struct Blocking {
  const char* name;
  double value, target;
};

// The criterion furthest from its target (largest value / target), as dem::Simulation::at_equilibrium
// checks them: unbalanced force, kinetic ratio (with elastic energy), stress error (with a servo).
Blocking blocking_criterion(const dem::RelaxProgress& p) {
  const dem::EquilibriumCriterion& c = *p.criterion;
  Blocking b{"unbalanced force", p.unbalanced_force, c.unbalanced_force};
  if (p.kinetic_ratio > 0.0 && p.kinetic_ratio / c.kinetic_ratio > b.value / b.target)
    b = {"kinetic ratio", p.kinetic_ratio, c.kinetic_ratio};
  if (p.servo && p.stress_error / c.stress_tolerance > b.value / b.target)
    b = {"stress error", p.stress_error, c.stress_tolerance};
  return b;
}
} // namespace

std::string step_text(const ProgressStatus& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "step %lld/%lld, %s %.2g -> %.2g", static_cast<long long>(s.step),
                static_cast<long long>(s.max_steps), s.criterion.c_str(), s.value, s.target);
  return buf;
}

std::string eta_text(const ProgressStatus& s) {
  if (!std::isnan(s.eta_seconds))
    return "ETA " + duration_text(s.eta_seconds) + (s.eta_is_max_steps ? " (reaches max_steps first)" : "");
  std::string text = "ETA unknown (no trend";
  if (!std::isnan(s.max_steps_seconds)) text += "; max_steps in " + duration_text(s.max_steps_seconds);
  return text + ")";
}

std::string status_line(const ProgressStatus& s) {
  return s.phase + ": " + step_text(s) + ", " + eta_text(s);
}

RelaxProgressReporter::RelaxProgressReporter(std::string phase, double interval, StatusSink sink)
    : phase_(std::move(phase)), interval_(interval), sink_(std::move(sink)),
      start_(std::chrono::steady_clock::now()) {}

void RelaxProgressReporter::operator()(const dem::RelaxProgress& p) {
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const Blocking b = blocking_criterion(p);
  samples_.push_back({t, static_cast<double>(p.steps), std::log(std::max(b.value, 1e-300) / b.target)});
  while (samples_.size() > 8 && samples_.front().t < t - window_seconds)
    samples_.pop_front();
  if (t < last_report_ + interval_ || t < interval_) return;
  last_report_ = t;
  sink_(status(p, t));
}

ProgressStatus RelaxProgressReporter::status(const dem::RelaxProgress& p, double t) const {
  const Blocking b = blocking_criterion(p);
  ProgressStatus s;
  s.phase = phase_;
  s.step = p.steps;
  s.max_steps = p.max_steps;
  s.criterion = b.name;
  s.value = b.value;
  s.target = b.target;
  s.fraction = static_cast<double>(p.steps) / static_cast<double>(p.max_steps);
  const Sample &first = samples_.front(), &last = samples_.back();
  const double dt = last.t - first.t, dsteps = last.step - first.step;
  if (!(dt > 0.0 && dsteps > 0.0)) { // one sample: the rate since the phase began
    if (t > 0.0) s.max_steps_seconds = static_cast<double>(p.max_steps - p.steps) * t / last.step;
    return s;
  }
  const double rate = dsteps / dt; // steps per second
  s.max_steps_seconds = static_cast<double>(p.max_steps - p.steps) / rate;
  // Least squares of ln(ratio) against the step over the window: slope and its standard error.
  const double n = static_cast<double>(samples_.size());
  double mx = 0.0, my = 0.0;
  for (const Sample& q : samples_) {
    mx += q.step / n;
    my += q.log_ratio / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (const Sample& q : samples_) {
    sxx += (q.step - mx) * (q.step - mx);
    sxy += (q.step - mx) * (q.log_ratio - my);
  }
  const double slope = sxy / sxx;
  double ssr = 0.0;
  for (const Sample& q : samples_) {
    const double e = q.log_ratio - (my + slope * (q.step - mx));
    ssr += e * e;
  }
  const double se = std::sqrt(ssr / (n - 2.0) / sxx);
  // No trend (ETA unknown): too few checks, a slope not below zero by twice its error, or a criterion
  // already under its target (another one, or the check itself, is what remains).
  if (samples_.size() < min_trend_samples || !(slope + 2.0 * se < 0.0) || !(last.log_ratio > 0.0)) return s;
  const double steps_left = last.log_ratio / -slope;
  const double eta = steps_left / rate;
  s.eta_is_max_steps = s.max_steps_seconds < eta;
  s.eta_seconds = std::min(eta, s.max_steps_seconds);
  s.fraction = std::max(s.fraction, last.step / (last.step + steps_left));
  return s;
}

dem::RelaxObserver relax_reporter(const std::string& phase, double interval, const StatusSink& sink) {
  if (!sink) return {};
  auto reporter = std::make_shared<RelaxProgressReporter>(phase, interval, sink);
  return [reporter](const dem::RelaxProgress& p) { (*reporter)(p); };
}

} // namespace wetdem::scene
