// Reader of [runup]: the speed profile (constant, linear, cosine or a table), the
// integrator's tolerances, the sample rate, the recorded channels and the seeding
// perturbation.
#include <fmt/format.h>

#include <algorithm>

#include "io/case_parts.h"
#include "model/speed_profile.h"

namespace whirl::case_io {

namespace {

void read_table_profile(Section& s, RunupSpec& r) {
  Context& ctx = s.context();
  const auto* times = s.get("times");
  const auto* speeds = s.get("speeds");
  if (times == nullptr) s.missing("times", "a list of increasing times (profile = \"table\")");
  if (speeds == nullptr) s.missing("speeds", "a list of speeds, one per time");
  if (times != nullptr && speeds != nullptr) {
    const auto* ta = ctx.array(*times, s.key_path("times"), 0, "a list of >= 2 times");
    const auto* sa = ctx.array(*speeds, s.key_path("speeds"), ta ? ta->size() : 0,
                                "a list of speeds, one per entry of times");
    if (ta != nullptr && ta->size() < 2) {
      s.bad(*times, "times", "a list of >= 2 increasing times");
    }
    if (ta != nullptr && sa != nullptr) {
      for (std::size_t i = 0; i < ta->size(); ++i) {
        const Check increasing =
            r.table_times.empty() ? kNonNegative : above(r.table_times.back());
        if (auto t = ctx.quantity((*ta)[i], fmt::format("{}[{}]", s.key_path("times"), i),
                                   QuantityKind::kTime, increasing)) {
          r.table_times.push_back(*t);
        }
        if (auto v = ctx.quantity((*sa)[i], fmt::format("{}[{}]", s.key_path("speeds"), i),
                                   QuantityKind::kSpeed, kPositive)) {
          r.table_speeds_hz.push_back(*v);
        }
      }
    }
  }
}

void read_record(Section& s, RunupSpec& r) {
  if (const auto* n = s.get("record")) {
    const auto* a = n->as_array();
    const bool strings =
        a != nullptr &&
        std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_string(); });
    if (!strings) {
      s.bad(*n, "record", "a list of channel names (strings)");
    } else {
      for (const auto& e : *a) r.record.push_back(e.as_string()->get());
    }
  }
}

// Where --set chose the profile, the file's keys of another profile are ignored with a
// note: switching profiles from the command line must not need an edited file. A key of
// another profile that is itself set by --set, or a file that mixes profiles, stays an error.
void ignore_other_profile(Section& s, const std::map<std::string, std::string>& hints) {
  Context& ctx = s.context();
  const auto* profile = s.table().get("profile");
  if (profile == nullptr || !ctx.from_override(*profile)) return;
  for (const auto& [key, reason] : hints) {
    const auto* n = s.table().get(key);
    if (n == nullptr || ctx.from_override(*n)) continue;
    s.get(key);
    ctx.note(fmt::format("{}: {} = {}; ignored ({}, set by {})", ctx.where(*n), s.key_path(key),
                         show(*n), reason, ctx.where(*profile)));
  }
}

// [runup.perturbation]; the level is a plain number in N/sqrt(Hz) (no unit kind for it).
void read_perturbation(Section s, const RotorSpec& rotor, PerturbationSpec& p) {
  Context& ctx = s.context();
  p.given = true;
  p.enabled = s.boolean("enabled").value_or(true);
  p.level_given = s.get("level") != nullptr;
  p.level = s.quantity_or("level", QuantityKind::kDimensionless, p.level, kPositive);
  if (const auto* band = s.get("band")) {
    const auto* a = ctx.array(*band, s.key_path("band"), 2, "[low, high] in Hz");
    if (a != nullptr && a->size() == 2) {
      const auto low = ctx.quantity((*a)[0], s.key_path("band") + "[0]", QuantityKind::kFrequency, kPositive);
      const auto high = ctx.quantity((*a)[1], s.key_path("band") + "[1]", QuantityKind::kFrequency, kPositive);
      if (low && high && !(*high > *low)) {
        s.bad(*band, "band", "[low, high] with high > low");
      } else if (low && high) {
        p.band_low_hz = *low;
        p.band_high_hz = *high;
      }
    }
  }
  p.line_spacing_hz =
      s.quantity_or("line_spacing", QuantityKind::kFrequency, p.line_spacing_hz, kPositive);
  const auto* spacing = s.get("line_spacing");
  if (spacing != nullptr && p.line_spacing_hz > p.band_high_hz - p.band_low_hz)
    ctx.add(*spacing, fmt::format("{} = {} Hz; expected <= the band's width ({} Hz)",
                                                s.key_path("line_spacing"), format_number(p.line_spacing_hz),
                                                format_number(p.band_high_hz - p.band_low_hz)));
  p.seed = static_cast<std::uint64_t>(s.integer("seed", 0, false, 2147483647).value_or(static_cast<int>(p.seed)));
  if (const auto* n = s.get("nodes")) {
    const auto* a = n->as_array();
    if (a == nullptr || a->empty()) {
      s.bad(*n, "nodes", "a list of node names or x positions");
    } else {
      for (std::size_t i = 0; i < a->size(); ++i)
        if (auto node = resolve_node(ctx, rotor, (*a)[i], fmt::format("{}[{}]", s.key_path("nodes"), i), false))
          p.nodes.push_back(*node);
    }
  }
  s.finish();
}

// sample_rate >= 2 x the highest shaft speed the run reaches within its duration: the 1X
// response and every subsynchronous whirl lie at or below the Nyquist frequency, so the
// spectrogram cannot alias them (a 93 Hz whirl sampled at 150 Hz read 56.5 Hz).
void check_sample_rate(Section& s, const RunupSpec& r) {
  double top_hz = 0.0;
  try {
    top_hz = SpeedProfile(r).reached_speeds_hz(r.duration).second;
  } catch (const std::invalid_argument&) {
    return;  // the profile's own keys are reported where they are read
  }
  if (r.sample_rate >= 2.0 * top_hz) return;
  const auto* n = s.get("sample_rate");
  s.context().add(n != nullptr ? *n : s.table(),
                  fmt::format("{} = {} Hz{}; expected >= 2 x the run's highest shaft speed ({} Hz), "
                              "{} Hz: below it the 1X response and the whirl alias",
                              s.key_path("sample_rate"), format_number(r.sample_rate),
                              n != nullptr ? "" : " (the default)", format_number(top_hz),
                              format_number(2.0 * top_hz)));
}

}  // namespace

void read_runup(Section s, const RotorSpec& rotor, RunupSpec& r) {
  Context& ctx = s.context();
  r.profile = s.choice<SpeedProfileKind>("profile",
                                         {{"constant", SpeedProfileKind::kConstant},
                                          {"linear", SpeedProfileKind::kLinear},
                                          {"cosine", SpeedProfileKind::kCosine},
                                          {"table", SpeedProfileKind::kTable}},
                                         r.profile)
                  .value_or(r.profile);
  const bool table = r.profile == SpeedProfileKind::kTable;
  std::map<std::string, std::string> hints;
  if (table) {
    read_table_profile(s, r);
    for (const char* k : {"speed_start", "speed_end", "hold", "ramp_end"}) {
      hints[k] = "not used with profile = \"table\"";
    }
  } else {
    r.speed_start_hz =
        s.quantity("speed_start", QuantityKind::kSpeed, kPositive, true).value_or(0.0);
    if (r.profile == SpeedProfileKind::kConstant) {
      hints["speed_end"] = "not used with profile = \"constant\"";
      r.speed_end_hz = r.speed_start_hz;
    } else {
      r.speed_end_hz =
          s.quantity("speed_end", QuantityKind::kSpeed, kPositive, true).value_or(0.0);
    }
    hints["times"] = hints["speeds"] = "only for profile = \"table\"";
  }
  const auto duration = s.quantity("duration", QuantityKind::kTime, kPositive, !table);
  r.duration = duration.value_or(table && !r.table_times.empty() ? r.table_times.back() : 0.0);
  if (!table && r.profile != SpeedProfileKind::kConstant) {
    r.hold = s.quantity_or("hold", QuantityKind::kTime, 0.0, kNonNegative);
    const auto ramp_end =
        s.quantity("ramp_end", QuantityKind::kTime, Check{r.hold, kInf, false, false}, false);
    r.ramp_end = ramp_end.value_or(r.duration);
    // ramp_end > duration is allowed: the run stops part-way up its ramp (e.g. a CI check
    // that only needs the onset region of a long run-up).
    if (!ramp_end && duration && r.hold > *duration) {
      ctx.add(*s.get("hold"),
               fmt::format("{} = {} s; expected <= duration ({} s)", s.key_path("hold"),
                           format_number(r.hold), format_number(*duration)));
    }
  } else if (r.profile == SpeedProfileKind::kConstant) {
    hints["hold"] = hints["ramp_end"] = "not used with profile = \"constant\"";
    r.ramp_end = r.duration;
  }
  const auto sample_rate = s.quantity("sample_rate", QuantityKind::kFrequency, kPositive, false);
  r.sample_rate = sample_rate.value_or(r.sample_rate);
  if (sample_rate || !s.has("sample_rate")) check_sample_rate(s, r);
  r.rtol = s.quantity_or("rtol", QuantityKind::kDimensionless, r.rtol, Check{0.0, 1.0, true, true});
  r.atol = s.quantity_or("atol", QuantityKind::kLength, r.atol, kPositive);
  read_record(s, r);
  if (const auto* t = s.subtable("perturbation"))
    read_perturbation(Section(ctx, *t, s.key_path("perturbation")), rotor, r.perturbation);
  ignore_other_profile(s, hints);
  s.finish(hints);
}

}  // namespace whirl::case_io
