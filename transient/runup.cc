// Run-up integration with SUNDIALS IDA; see runup.h. The DAE is RunupProblem
// (runup_problem.h), integrated by IdaSession (ida_session.h); this file validates, samples,
// reports progress and stops.
#include "transient/runup.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>

#include "transient/ida_session.h"
#include "transient/runup_problem.h"
#include "model/speed_profile.h"
#include "units/rotation.h"

namespace whirl {
namespace {

void validate(const RunupSpec& spec, const RunupOptions& o) {
  const auto require = [](bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument(message);
  };
  require(spec.duration > 0.0, fmt::format("runup.duration = {} s; expected > 0", spec.duration));
  require(spec.sample_rate > 0.0, fmt::format("runup.sample_rate = {} Hz; expected > 0", spec.sample_rate));
  require(spec.rtol > 0.0 && spec.rtol < 1.0, fmt::format("runup.rtol = {}; expected in (0, 1)", spec.rtol));
  require(spec.atol > 0.0, fmt::format("runup.atol = {} m; expected > 0", spec.atol));
  require(o.massless_mass >= 0.0, fmt::format("run-up massless_mass = {} kg; expected >= 0", o.massless_mass));
  require(o.massless_accuracy > 0.0 && o.massless_accuracy <= 1.0,
          fmt::format("run-up massless_accuracy = {}; expected in (0, 1]", o.massless_accuracy));
  require(o.threads >= 1, fmt::format("run-up threads = {}; expected >= 1", o.threads));
  require(o.progress_interval > 0.0,
          fmt::format("run-up progress_interval = {} s; expected > 0", o.progress_interval));
}

double settle_time(const RunupOptions& options) {
  return options.settle_time >= 0.0 ? options.settle_time
         : options.initial_state   ? 0.0
                                   : RunupOptions::kDefaultSettleTime;
}

// Times where the profile's acceleration jumps (the BDF history restarts there), then the end.
std::vector<double> stop_times(const SpeedProfile& profile, double t0, double duration) {
  std::vector<double> stops;
  for (double b : profile.breakpoints())
    if (b > t0 && b < duration) stops.push_back(b);
  stops.push_back(duration);
  return stops;
}

void open_recording(const Model& model, const RunupSpec& spec, const RunupOptions& options,
                    std::optional<ModelChannels>& channels, RunupResult& result) {
  if (!options.record) return;
  channels.emplace(model, spec.record);
  result.recording = Recording(channels->channels());
  if (!options.output_dir.empty()) {
    const std::string path = (std::filesystem::path(options.output_dir) / options.csv_name).string();
    result.recording.stream_to(path);
    result.files.push_back(path);
  }
}

// The failed call that ended the run, into result's status and message.
void report_failure(const IdaSession& ida, const SpeedProfile& profile, RunupResult& result) {
  const IdaFailure& failure = *ida.failure();
  const CallbackEvents& events = ida.events();
  if (events.film_closed) {
    FilmClosure fc;
    fc.time = events.film_closed_time;
    fc.speed_hz = profile.speed(fc.time) * kHzPerRad;
    fc.eccentricity_ratio = events.film_closed->eccentricity_ratio();
    fc.bearing = events.film_closed_bearing;
    result.status = RunupStatus::kFilmClosed;
    result.message = fmt::format("film closed at t = {:.6g} s, {:.6g} Hz{}: eccentricity ratio {:.4g} ({})",
                                 fc.time, fc.speed_hz, fc.bearing.empty() ? "" : ", bearing '" + fc.bearing + "'",
                                 fc.eccentricity_ratio, events.film_closed->what());
    result.film_closed = fc;
  } else {
    const double t = ida.time();
    result.status = RunupStatus::kSolverFailure;
    result.message = fmt::format("{} failed at t = {:.6g} s ({:.6g} Hz): {}{}{}{}", failure.call, t,
                                 profile.speed(t) * kHzPerRad, IdaSession::flag_name(failure.flag),
                                 events.ida_message.empty() ? "" : "; " + events.ida_message,
                                 events.fatal.empty() ? "" : "; " + events.fatal,
                                 events.recoverable.empty() ? "" : "; last recoverable failure: " + events.recoverable);
  }
  result.solver_flag = failure.flag;
}

// The run after IDA's setup: settling, then one sample per output time (recorded, reported,
// checked for a stop request).
class SampleLoop {
 public:
  SampleLoop(const Model& model, const RunupOptions& options, const RunupSpec& spec, const SpeedProfile& profile,
             RunupProblem& problem, IdaSession& ida, std::optional<ModelChannels>& channels, RunupResult& result)
      : options_(options), spec_(spec), profile_(profile), problem_(problem), ida_(ida), channels_(channels),
        result_(result), record_workspace_(model.make_workspace()),
        row_(options.record ? result.recording.channels().size() : 0), next_progress_(ida.time()) {}

  void run(double settle) {
    const double dt_out = 1.0 / spec_.sample_rate;
    bool running = ida_.start(settle > 0.0 ? 0.0 : dt_out);
    if (running && settle > 0.0) running = settle_until_zero(dt_out);
    const long samples = static_cast<long>(std::floor(spec_.duration * spec_.sample_rate + 1e-9)) + 1;
    for (long k = 0; running && k < samples; ++k) {
      const double tout = std::min(k * dt_out, spec_.duration);
      if (!ida_.advance(tout) || !record(tout)) break;
      report_progress(tout);
      if (stop_requested()) {
        if (k + 1 < samples) {
          result_.status = RunupStatus::kInterrupted;
          result_.message =
              fmt::format("interrupted at t = {:.6g} s ({:.6g} Hz)", tout, profile_.speed(tout) * kHzPerRad);
        }
        break;
      }
    }
    if (options_.record) result_.recording.close();
  }

 private:
  // One row at tout; false (and the run fails) when the film closed between accepted steps.
  bool record(double tout) {
    if (!options_.record) return true;
    try {
      const double* y = ida_.y();
      const KnownBearingForces known = problem_.balanced_forces(tout, y);
      channels_->evaluate(tout, problem_.state_at(tout, y), record_workspace_, row_, known);
    } catch (const FilmClosedError& e) {
      ida_.note_film_closed(e, tout, ida_.y());
      return ida_.fail(-1, "recording");
    }
    result_.recording.append(row_);
    return true;
  }

  // Settling from t0 < 0 to 0 in steps of the sample spacing, so that progress shows and a
  // stop request ends it. IDA's first step scales with the first target, so the settling
  // path differs from one call to 0 within the tolerances. False when stopped.
  bool settle_until_zero(double dt_out) {
    while (ida_.time() < 0.0) {
      report_progress(ida_.time());
      if (stop_requested()) {
        result_.status = RunupStatus::kInterrupted;
        result_.message = fmt::format("interrupted while settling at t = {:.6g} s", ida_.time());
        return false;
      }
      if (!ida_.advance(std::min(ida_.time() + dt_out, 0.0))) return false;
    }
    next_progress_ = 0.0;  // the run's reports start at t = 0, as without settling
    return true;
  }

  bool stop_requested() const { return options_.stop && options_.stop->load(); }

  void report_progress(double time) {
    if (time < next_progress_ && time < spec_.duration) return;
    next_progress_ = time + options_.progress_interval;
    const RunupProgress p{time, spec_.duration, profile_.speed(time) * kHzPerRad, ida_.steps()};
    if (options_.progress) {
      options_.progress(p);
    } else if (!options_.quiet) {
      fmt::print(stderr, "runup: t = {:.3f} s of {:.3f} s, {:.1f} Hz, {} steps\n", p.time, p.duration,
                 p.speed_hz, p.steps);
    }
  }

  const RunupOptions& options_;
  const RunupSpec& spec_;
  const SpeedProfile& profile_;
  RunupProblem& problem_;
  IdaSession& ida_;
  std::optional<ModelChannels>& channels_;
  RunupResult& result_;
  ModelWorkspace record_workspace_;
  std::vector<double> row_;
  double next_progress_ = 0.0;
};

}  // namespace

const char* to_string(RunupStatus status) {
  switch (status) {
    case RunupStatus::kCompleted: return "completed";
    case RunupStatus::kInterrupted: return "interrupted";
    case RunupStatus::kFilmClosed: return "film_closed";
    case RunupStatus::kSolverFailure: return "solver_failure";
  }
  return "?";
}

RunupResult run_runup(const Model& model, const RunupOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const RunupSpec& spec = options.runup ? *options.runup : model.spec.runup;
  validate(spec, options);
  const SpeedProfile profile(spec);
  const ModelState initial = options.initial_state.value_or(model.rest_state());
  check_state_sizes(model, initial, "run-up initial state");
  const double settle = settle_time(options), t0 = -settle;

  RunupResult result;
  std::optional<ModelChannels> channels;
  open_recording(model, spec, options, channels, result);
  const double omega_ref = std::max(profile.max_speed(), 2.0 * std::numbers::pi);
  RunupProblem problem(model, profile, options.massless_mass, spec.atol, spec.rtol, omega_ref, spec.perturbation,
                       options.massless_accuracy, options.threads);
  RunupStatistics& statistics = result.statistics;
  statistics.unknowns = problem.size();
  statistics.sparse = options.linear_solver == LinearSolverKind::kKlu ||
                      (options.linear_solver == LinearSolverKind::kAuto && problem.size() > options.dense_limit);
  IdaSession ida(problem, initial,
                 {t0, spec.rtol, 1.0 / spec.sample_rate, statistics.sparse, stop_times(profile, t0, spec.duration)});

  SampleLoop(model, options, spec, profile, problem, ida, channels, result).run(settle);
  if (ida.failure()) report_failure(ida, profile, result);
  result.end_time = ida.time();
  result.final_state = problem.state_at(ida.time(), ida.y());
  ida.add_statistics(statistics);
  statistics.massless_iterations = problem.massless_statistics().iterations;
  statistics.massless_balances = problem.massless_statistics().balances;
  statistics.massless_jacobians = problem.massless_statistics().jacobians;
  statistics.velocity_tolerance_frequency = problem.velocity_tolerance_frequency();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

RunupResult settle_at_speed(const Model& model, double speed_hz, double settle_time, RunupOptions options) {
  RunupSpec spec = options.runup.value_or(model.spec.runup);
  spec.profile = SpeedProfileKind::kConstant;
  spec.speed_start_hz = spec.speed_end_hz = speed_hz;
  spec.duration = settle_time;
  spec.perturbation.enabled = false;  // the steady state under the rotor's own loads, unseeded
  options.runup = spec;
  options.record = false;
  options.settle_time = 0.0;
  return run_runup(model, options);
}

}  // namespace whirl
