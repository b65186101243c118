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

// The growth tolerance a crossing is bisected with: 0 when the end that does not grow decays
// (Re < 0: a real onset, located at Re lambda = 0 exactly), else the decision's own (a neutral
// mode starting to grow).
double crossing_tolerance(double calm_real_part, const CampbellOptions& options) {
  return calm_real_part < 0.0 ? 0.0 : options.modal.growth_tolerance;
}

// A crossing's own linearizer from the factory; empty when the factory throws, and the
// crossing then says why (what: which refinement).
Linearizer crossing_linearizer(const LinearizerFactory& make_linearizer, Crossing& c,
                               const std::string& what) {
  try {
    return make_linearizer();
  } catch (const std::exception& e) {
    c.refined = false;
    c.message = fmt::format("{}: {}", what, e.what());
    return {};
  }
}

// Bisection on the speed: at each midpoint the mode is the one matching the bracket ends
// best (MAC x continuity with the eigenvalue interpolated between the ends).
Crossing refine(const LinearizerFactory& make_linearizer, Bracket b, const CampbellOptions& options) {
  Crossing c;
  c.mode_id = b.mode_id;
  c.to = b.to;
  const Linearizer linearize =
      crossing_linearizer(make_linearizer, c, fmt::format("refining crossing of mode {}", b.mode_id));
  const double tol = crossing_tolerance(b.lo.growing ? b.hi.real_part : b.lo.real_part, options);
  const auto grows = [tol](const Mode& m) { return growth_margin(m.eigenvalue, tol) > 0.0; };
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
    if (grows(m) == grows(b.lo)) {
      b.speed_lo = mid;
      b.lo = m;
    } else {
      b.speed_hi = mid;
      b.hi = m;
    }
  }
  // Zero of the growth margin interpolated linearly in the final bracket.
  const double m_lo = growth_margin(b.lo.eigenvalue, tol), m_hi = growth_margin(b.hi.eigenvalue, tol);
  const double t = m_lo / (m_lo - m_hi);
  c.speed_hz = b.speed_lo + t * (b.speed_hi - b.speed_lo);
  c.frequency_hz = b.lo.frequency_hz + t * (b.hi.frequency_hz - b.lo.frequency_hz);
  c.label = (t < 0.5 ? b.lo : b.hi).label;
  return c;
}

// The spectral abscissa as a growth margin: the largest growth_margin over the modes
// (-inf without modes) and the index of the mode attaining it (-1 without modes).
struct Abscissa {
  double margin = -std::numeric_limits<double>::infinity();
  int mode = -1;
};

Abscissa abscissa(const std::vector<Mode>& modes, double growth_tolerance) {
  Abscissa a;
  for (size_t j = 0; j < modes.size(); ++j) {
    const double m = growth_margin(modes[j].eigenvalue, growth_tolerance);
    if (m > a.margin) a = {m, static_cast<int>(j)};
  }
  return a;
}

// A verdict change (some reported mode grows) between two speeds that no tracked mode
// explains; mode_id is the most growing mode at the unstable end.
struct AbscissaBracket {
  double speed_lo, speed_hi;
  std::vector<Mode> lo, hi;
  int mode_id;
  CrossingDirection to;
};

// Bisection on the speed of the verdict, re-linearizing at each midpoint; the crossing is the
// zero of the spectral abscissa interpolated linearly in the final bracket, with the frequency
// and label of the most growing mode at its unstable end.
Crossing refine_on_abscissa(const LinearizerFactory& make_linearizer, AbscissaBracket b,
                            const CampbellOptions& options) {
  Crossing c;
  c.mode_id = b.mode_id;
  c.to = b.to;
  c.on_abscissa = true;
  const Linearizer linearize = crossing_linearizer(
      make_linearizer, c, fmt::format("refining the verdict change of mode {}", b.mode_id));
  const bool lo_grows = b.to == CrossingDirection::kToStable;
  const double tol = crossing_tolerance(abscissa(lo_grows ? b.hi : b.lo, 0.0).margin, options);
  while (linearize && b.speed_hi - b.speed_lo > options.speed_tolerance * std::abs(b.speed_hi)) {
    const double mid = 0.5 * (b.speed_lo + b.speed_hi);
    if (!(mid > b.speed_lo && mid < b.speed_hi)) break;  // bracket at machine precision
    SpeedStatus status;
    ModalResult r = solve_at(linearize, mid, options.modal, status);
    if (!status.ok) {
      c.refined = false;
      c.message = fmt::format("refining the verdict change of mode {}: {}", b.mode_id, status.message);
      break;
    }
    if ((abscissa(r.modes, tol).margin > 0.0) == lo_grows) {
      b.speed_lo = mid;
      b.lo = std::move(r.modes);
    } else {
      b.speed_hi = mid;
      b.hi = std::move(r.modes);
    }
  }
  const Abscissa a_lo = abscissa(b.lo, tol), a_hi = abscissa(b.hi, tol);
  // A side without modes has no finite abscissa: the crossing is then at that side.
  const double t = !std::isfinite(a_lo.margin) ? 0.0
                   : !std::isfinite(a_hi.margin) ? 1.0
                                                 : a_lo.margin / (a_lo.margin - a_hi.margin);
  c.speed_hz = b.speed_lo + t * (b.speed_hi - b.speed_lo);
  const Mode& growing = lo_grows ? b.lo[a_lo.mode] : b.hi[a_hi.mode];
  c.frequency_hz = growing.frequency_hz;
  c.label = growing.label;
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

namespace {

void validate(const CampbellOptions& options) {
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
}

// Fills out.status and out.modal at every speed, on the worker threads in contiguous chunks
// in speed order, so that a linearizer can warm start from its last speed.
void solve_speeds(const LinearizerFactory& make_linearizer, const CampbellOptions& options,
                  CampbellResult& out) {
  const int count = static_cast<int>(options.speeds_hz.size());
  std::mutex progress_mutex;
  int done = 0;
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
}

// The speeds that succeeded (index into speeds_hz), their modes, and the modes tracked over them.
struct GoodSweep {
  std::vector<int> index;
  std::vector<double> speeds_hz;
  std::vector<std::vector<Mode>> modes;
  TrackedSweep tracked;
};

GoodSweep track_good_speeds(const CampbellOptions& options, const CampbellResult& out) {
  GoodSweep g;
  for (std::size_t k = 0; k < options.speeds_hz.size(); ++k) {
    if (!out.status[k].ok) continue;
    g.index.push_back(static_cast<int>(k));
    g.speeds_hz.push_back(options.speeds_hz[k]);
    g.modes.push_back(out.modal[k].modes);
  }
  g.tracked = track_modes(g.speeds_hz, g.modes, options.tracking);
  return g;
}

// Sign changes of Re(lambda) between a mode's appearances (to be refined) and modes that
// enter the reported set already unstable (not refinable).
struct SweepCrossings {
  std::vector<Bracket> brackets;
  std::vector<Crossing> appeared;
};

// Fills out.modes (NaN where a mode is absent) and finds the sweep's crossings.
SweepCrossings fill_tracked_modes(const GoodSweep& g, int count, CampbellResult& out) {
  const TrackedSweep& sweep = g.tracked;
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
  // Last appearance of each id (index into the good speeds), to find sign changes.
  std::vector<int> last(sweep.num_ids, -1);
  SweepCrossings found;
  for (size_t gi = 0; gi < g.index.size(); ++gi) {
    const int k = g.index[gi];
    for (size_t j = 0; j < g.modes[gi].size(); ++j) {
      const Mode& m = g.modes[gi][j];
      const int id = sweep.ids[gi][j];
      TrackedMode& t = out.modes[id];
      t.frequency_hz[k] = m.frequency_hz;
      t.real_part[k] = m.real_part;
      t.damping_ratio[k] = m.damping_ratio;
      t.log_decrement[k] = m.log_decrement;
      t.whirl[k] = m.whirl;
      t.label[k] = m.label;
      if (last[id] < 0 && gi > 0 && m.growing) {
        // A mode that enters the reported set already unstable has no bracket of its own:
        // the onset lies between the previous speed and this one, at this resolution.
        Crossing c{g.speeds_hz[gi], m.frequency_hz, id, CrossingDirection::kToUnstable, false,
                   fmt::format("mode {} appears unstable at {:g} Hz (not among the reported modes "
                               "at {:g} Hz): not refined", id, g.speeds_hz[gi], g.speeds_hz[gi - 1])};
        c.appeared = true;
        c.label = m.label;
        found.appeared.push_back(c);
      }
      if (last[id] >= 0) {
        const int gp = last[id];
        const auto& prev_ids = sweep.ids[gp];
        const Mode& p = g.modes[gp][std::find(prev_ids.begin(), prev_ids.end(), id) - prev_ids.begin()];
        if (p.growing != m.growing)
          found.brackets.push_back({g.speeds_hz[gp], g.speeds_hz[gi], p, m, id,
                                    m.growing ? CrossingDirection::kToUnstable
                                              : CrossingDirection::kToStable});
      }
      last[id] = static_cast<int>(gi);
    }
  }
  return found;
}

bool any_growing(const std::vector<Mode>& modes) {
  return std::any_of(modes.begin(), modes.end(), [](const Mode& m) { return m.growing; });
}

// The verdict changes between consecutive good speeds without a refined tracked crossing of
// that direction between them.
std::vector<AbscissaBracket> unexplained_changes(const GoodSweep& g, const CampbellOptions& options,
                                                 const std::vector<Crossing>& crossings) {
  std::vector<AbscissaBracket> out;
  for (size_t gi = 1; gi < g.index.size(); ++gi) {
    const bool before = any_growing(g.modes[gi - 1]), after = any_growing(g.modes[gi]);
    if (before == after) continue;
    const double lo = g.speeds_hz[gi - 1], hi = g.speeds_hz[gi];
    const CrossingDirection to = after ? CrossingDirection::kToUnstable : CrossingDirection::kToStable;
    const bool explained = std::any_of(crossings.begin(), crossings.end(), [&](const Crossing& c) {
      return c.refined && c.to == to && c.speed_hz >= lo && c.speed_hz <= hi;
    });
    if (explained) continue;
    const size_t unstable = after ? gi : gi - 1;
    const int j = abscissa(g.modes[unstable], options.modal.growth_tolerance).mode;
    out.push_back({lo, hi, g.modes[gi - 1], g.modes[gi], g.tracked.ids[unstable][j], to});
  }
  return out;
}

// Refines the unexplained verdict changes on the spectral abscissa; their crossings replace
// the unrefined ones (modes that appeared unstable, lost brackets) of the same direction there.
void refine_unexplained_changes(const LinearizerFactory& make_linearizer, const GoodSweep& g,
                                const CampbellOptions& options, std::vector<Crossing>& crossings) {
  const std::vector<AbscissaBracket> changes = unexplained_changes(g, options, crossings);
  std::vector<Crossing> refined(changes.size());
  parallel_for(static_cast<int>(changes.size()), options.threads,
               [&](int i) { refined[i] = refine_on_abscissa(make_linearizer, changes[i], options); });
  for (const AbscissaBracket& b : changes)
    std::erase_if(crossings, [&b](const Crossing& c) {
      return !c.refined && c.to == b.to && c.speed_hz >= b.speed_lo && c.speed_hz <= b.speed_hi;
    });
  crossings.insert(crossings.end(), refined.begin(), refined.end());
}

// The onset: the least-frequency mode unstable at the first good speed (below the range),
// else the first crossing to unstable.
void find_onset(const GoodSweep& g, CampbellResult& out) {
  if (!g.index.empty()) {
    for (size_t j = 0; j < g.modes[0].size(); ++j) {
      const Mode& m = g.modes[0][j];
      if (m.growing && (!out.onset || m.frequency_hz < out.onset->frequency_hz)) {
        out.onset = Crossing{g.speeds_hz[0], m.frequency_hz, g.tracked.ids[0][j],
                             CrossingDirection::kToUnstable, false,
                             fmt::format("mode {} is unstable at the first speed {:g} Hz",
                                         g.tracked.ids[0][j], g.speeds_hz[0])};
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
}

}  // namespace

CampbellResult run_campbell(const LinearizerFactory& make_linearizer, const CampbellOptions& options) {
  validate(options);
  const int count = static_cast<int>(options.speeds_hz.size());
  CampbellResult out;
  out.speeds_hz = options.speeds_hz;
  out.status.resize(count);
  out.modal.resize(count);
  solve_speeds(make_linearizer, options, out);

  const GoodSweep good = track_good_speeds(options, out);
  const SweepCrossings found = fill_tracked_modes(good, count, out);
  out.crossings.resize(found.brackets.size());
  parallel_for(static_cast<int>(found.brackets.size()), options.threads,
               [&](int i) { out.crossings[i] = refine(make_linearizer, found.brackets[i], options); });
  out.crossings.insert(out.crossings.end(), found.appeared.begin(), found.appeared.end());
  refine_unexplained_changes(make_linearizer, good, options, out.crossings);
  std::stable_sort(out.crossings.begin(), out.crossings.end(),
                   [](const Crossing& a, const Crossing& b) { return a.speed_hz < b.speed_hz; });
  find_onset(good, out);
  return out;
}

}  // namespace whirl
