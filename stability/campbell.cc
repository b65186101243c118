// run_campbell: parallel modal solutions over speeds, tracking, and sign changes of the
// tracked real parts refined by bisection on the speed.
#include "stability/campbell.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "parallel/worker_threads.h"

namespace whirl {
namespace {

// Linearizes and solves at one speed; failures (exceptions, modal status) go to status.
ModalResult solve_at(const Linearizer& linearize, double speed_hz,
                     const ModalOptions& options, SpeedStatus& status) {
  ModalResult result;
  result.speed_hz = speed_hz;
  try {
    result = solve_modes(linearize(speed_hz), options);
    result.speed_hz = speed_hz;
    if (!result.ok()) {
      status.ok = false;
      status.message = fmt::format("speed {:g} Hz: {}", speed_hz, result.message);
    }
  } catch (const std::exception& e) {
    status.ok = false;
    status.message = fmt::format("speed {:g} Hz: {}", speed_hz, e.what());
    result.modes.clear();
  }
  return result;
}

struct Bracket {
  double speed_lo, speed_hi;
  Mode lo, hi;
  int mode_id;
  CrossingDirection to;
};

// Bisection on the speed: at each midpoint the mode is the one matching the bracket ends
// best (MAC x continuity with the eigenvalue interpolated between the ends).
// The crossing gets a linearizer of its own from the factory.
Crossing refine(const LinearizerFactory& make_linearizer, Bracket b, const CampbellOptions& options) {
  Crossing c;
  c.mode_id = b.mode_id;
  c.to = b.to;
  Linearizer linearize;
  try {
    linearize = make_linearizer();
  } catch (const std::exception& e) {
    c.refined = false;
    c.message = fmt::format("refining crossing of mode {}: {}", b.mode_id, e.what());
  }
  while (linearize && b.speed_hi - b.speed_lo > options.speed_tolerance * std::abs(b.speed_hi)) {
    const double mid = 0.5 * (b.speed_lo + b.speed_hi);
    if (!(mid > b.speed_lo && mid < b.speed_hi)) break;  // bracket at machine precision
    SpeedStatus status;
    const ModalResult r = solve_at(linearize, mid, options.modal, status);
    if (!status.ok) {
      c.refined = false;
      c.message = fmt::format("refining crossing of mode {}: {}", b.mode_id, status.message);
      break;
    }
    const double t = (mid - b.speed_lo) / (b.speed_hi - b.speed_lo);
    const std::complex<double> predicted = b.lo.eigenvalue + t * (b.hi.eigenvalue - b.lo.eigenvalue);
    int best = -1;
    double best_score = 0.0;
    for (size_t j = 0; j < r.modes.size(); ++j) {
      const double s = std::max(mac(b.lo.shape, r.modes[j].shape), mac(b.hi.shape, r.modes[j].shape)) *
                       continuity(r.modes[j].eigenvalue, predicted, options.tracking.relative_width);
      if (s > best_score) {
        best_score = s;
        best = static_cast<int>(j);
      }
    }
    if (best < 0 || best_score < options.tracking.min_score) {
      c.refined = false;
      c.message = fmt::format("refining crossing of mode {}: mode lost at {:g} Hz (best score {:g})",
                              b.mode_id, mid, best_score);
      break;
    }
    const Mode& m = r.modes[best];
    if ((m.real_part < 0.0) == (b.lo.real_part < 0.0)) {
      b.speed_lo = mid;
      b.lo = m;
    } else {
      b.speed_hi = mid;
      b.hi = m;
    }
  }
  // Zero of the real part interpolated linearly in the final bracket.
  const double t = b.lo.real_part / (b.lo.real_part - b.hi.real_part);
  c.speed_hz = b.speed_lo + t * (b.speed_hi - b.speed_lo);
  c.frequency_hz = b.lo.frequency_hz + t * (b.hi.frequency_hz - b.lo.frequency_hz);
  c.label = (t < 0.5 ? b.lo : b.hi).label;
  return c;
}

}  // namespace

const char* to_string(CrossingDirection d) {
  return d == CrossingDirection::kToUnstable ? "unstable" : "stable";
}

ModeLabel dominant_label(const TrackedMode& mode) {
  std::vector<std::pair<ModeLabel, int>> counts;  // in order of first appearance
  for (ModeLabel l : mode.label) {
    if (l == ModeLabel::kNone) continue;
    auto it = std::find_if(counts.begin(), counts.end(), [l](const auto& c) { return c.first == l; });
    if (it == counts.end()) counts.push_back({l, 1});
    else ++it->second;
  }
  ModeLabel best = ModeLabel::kNone;
  int most = 0;
  for (const auto& [l, n] : counts)
    if (n > most) {
      best = l;
      most = n;
    }
  return best;
}

bool CampbellResult::ok() const {
  return std::all_of(status.begin(), status.end(), [](const SpeedStatus& s) { return s.ok; }) &&
         std::all_of(crossings.begin(), crossings.end(),
                     [](const Crossing& c) { return c.refined || c.appeared; });
}

CampbellResult run_campbell(const Linearizer& linearize, const CampbellOptions& options) {
  return run_campbell([&linearize] { return linearize; }, options);
}

CampbellResult run_campbell(const LinearizerFactory& make_linearizer, const CampbellOptions& options) {
  const int count = static_cast<int>(options.speeds_hz.size());
  if (count < 1) throw std::invalid_argument("run_campbell: speeds_hz is empty; expected >= 1 speed");
  for (int k = 1; k < count; ++k)
    if (!(options.speeds_hz[k] > options.speeds_hz[k - 1]))
      throw std::invalid_argument(fmt::format(
          "run_campbell: speeds_hz[{}] = {:g} Hz after {:g} Hz; expected increasing speeds", k,
          options.speeds_hz[k], options.speeds_hz[k - 1]));
  if (options.threads < 1 || !(options.speed_tolerance > 0.0))
    throw std::invalid_argument(fmt::format(
        "run_campbell: threads = {}, speed_tolerance = {:g}; expected threads >= 1 and "
        "speed_tolerance > 0", options.threads, options.speed_tolerance));

  CampbellResult out;
  out.speeds_hz = options.speeds_hz;
  out.status.resize(count);
  out.modal.resize(count);
  std::mutex progress_mutex;
  int done = 0;
  // Contiguous chunks in speed order, so that a linearizer can warm start from its last speed.
  parallel_chunks(count, options.threads, [&](int begin, int end) {
    if (begin == end) return;
    Linearizer linearize;
    try {
      linearize = make_linearizer();
    } catch (const std::exception& e) {
      for (int k = begin; k < end; ++k)
        out.status[k] = {false, fmt::format("speed {:g} Hz: {}", options.speeds_hz[k], e.what())};
      return;
    }
    for (int k = begin; k < end; ++k) {
      out.modal[k] = solve_at(linearize, options.speeds_hz[k], options.modal, out.status[k]);
      if (options.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(++done, count);
      }
    }
  });

  // Track over the speeds that succeeded.
  std::vector<int> good;
  for (int k = 0; k < count; ++k)
    if (out.status[k].ok) good.push_back(k);
  std::vector<double> good_speeds;
  std::vector<std::vector<Mode>> good_modes;
  for (int k : good) {
    good_speeds.push_back(options.speeds_hz[k]);
    good_modes.push_back(out.modal[k].modes);
  }
  const TrackedSweep sweep = track_modes(good_speeds, good_modes, options.tracking);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.modes.resize(sweep.num_ids);
  for (int id = 0; id < sweep.num_ids; ++id) {
    TrackedMode& t = out.modes[id];
    t.id = id;
    t.frequency_hz.assign(count, nan);
    t.real_part.assign(count, nan);
    t.damping_ratio.assign(count, nan);
    t.log_decrement.assign(count, nan);
    t.whirl.assign(count, Whirl::kNone);
    t.label.assign(count, ModeLabel::kNone);
  }
  // Last appearance of each id (index into good), to find sign changes between appearances.
  std::vector<int> last(sweep.num_ids, -1);
  std::vector<Bracket> brackets;
  std::vector<Crossing> appeared;
  for (size_t g = 0; g < good.size(); ++g) {
    const int k = good[g];
    for (size_t j = 0; j < good_modes[g].size(); ++j) {
      const Mode& m = good_modes[g][j];
      const int id = sweep.ids[g][j];
      TrackedMode& t = out.modes[id];
      t.frequency_hz[k] = m.frequency_hz;
      t.real_part[k] = m.real_part;
      t.damping_ratio[k] = m.damping_ratio;
      t.log_decrement[k] = m.log_decrement;
      t.whirl[k] = m.whirl;
      t.label[k] = m.label;
      if (last[id] < 0 && g > 0 && m.real_part >= 0.0) {
        // A mode that enters the reported set already unstable has no bracket of its own:
        // the onset lies between the previous speed and this one, at this resolution.
        Crossing c{good_speeds[g], m.frequency_hz, id, CrossingDirection::kToUnstable, false,
                   fmt::format("mode {} appears unstable at {:g} Hz (not among the reported modes "
                               "at {:g} Hz): not refined", id, good_speeds[g], good_speeds[g - 1])};
        c.appeared = true;
        c.label = m.label;
        appeared.push_back(c);
      }
      if (last[id] >= 0) {
        const int gp = last[id];
        const auto& prev_ids = sweep.ids[gp];
        const Mode& p = good_modes[gp][std::find(prev_ids.begin(), prev_ids.end(), id) - prev_ids.begin()];
        if ((p.real_part < 0.0) != (m.real_part < 0.0))
          brackets.push_back({good_speeds[gp], good_speeds[g], p, m, id,
                              m.real_part < 0.0 ? CrossingDirection::kToStable
                                                : CrossingDirection::kToUnstable});
      }
      last[id] = static_cast<int>(g);
    }
  }
  out.crossings.resize(brackets.size());
  parallel_for(static_cast<int>(brackets.size()), options.threads,
               [&](int i) { out.crossings[i] = refine(make_linearizer, brackets[i], options); });
  out.crossings.insert(out.crossings.end(), appeared.begin(), appeared.end());
  std::stable_sort(out.crossings.begin(), out.crossings.end(),
                   [](const Crossing& a, const Crossing& b) { return a.speed_hz < b.speed_hz; });

  if (!good.empty()) {
    for (size_t j = 0; j < good_modes[0].size(); ++j) {
      const Mode& m = good_modes[0][j];
      if (m.real_part >= 0.0 && (!out.onset || m.frequency_hz < out.onset->frequency_hz)) {
        out.onset = Crossing{good_speeds[0], m.frequency_hz, sweep.ids[0][j],
                             CrossingDirection::kToUnstable, false,
                             fmt::format("mode {} is unstable at the first speed {:g} Hz",
                                         sweep.ids[0][j], good_speeds[0])};
        out.onset->label = m.label;
        out.onset_below_range = true;
      }
    }
  }
  if (!out.onset_below_range)
    for (const Crossing& c : out.crossings)
      if (c.to == CrossingDirection::kToUnstable) {
        out.onset = c;
        break;
      }
  return out;
}

}  // namespace whirl
