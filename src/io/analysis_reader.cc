// Readers of the analysis tables: [campbell] (speeds, operating point, modes),
// [spectrogram] (window, channel, onset threshold) and [verify] (tolerance).
#include <fmt/format.h>

#include "io/case_parts.h"
#include "io/input_error.h"

namespace whirl::case_io {

void read_campbell(Section s, CampbellSpec& c) {
  Context& ctx = s.context();
  if (const auto* n = s.get("speeds")) {
    if (const auto* t = n->as_table()) {
      Section r(ctx, *t, s.key_path("speeds"));
      const auto from = r.quantity("from", QuantityKind::kSpeed, kPositive, true);
      const auto to = r.quantity("to", QuantityKind::kSpeed, kPositive, true);
      const auto count = r.integer("count", 1, true, kMaxListLength);
      if (from && to && !(*to > *from)) {
        ctx.add(*r.get("to"),
                 fmt::format("{} = {} Hz; expected > from ({} Hz)", r.key_path("to"),
                             format_number(*to), format_number(*from)));
      } else if (from && to && count) {
        for (int i = 0; i < *count; ++i) {
          c.speeds_hz.push_back(*count == 1 ? *from : *from + (*to - *from) * i / (*count - 1));
        }
      }
      r.finish();
    } else if (const auto* a = ctx.array(*n, s.key_path("speeds"), 0,
                                          "{from, to, count} or a list of speeds")) {
      if (a->size() > static_cast<std::size_t>(kMaxListLength)) {
        ctx.add(*n, fmt::format("{} = [{} speeds]; expected at most {} speeds",
                                s.key_path("speeds"), a->size(), kMaxListLength));
      }
      for (std::size_t i = 0; i < a->size() && i < static_cast<std::size_t>(kMaxListLength); ++i) {
        const Check increasing = c.speeds_hz.empty() ? kPositive : above(c.speeds_hz.back());
        if (auto v = ctx.quantity((*a)[i], fmt::format("{}[{}]", s.key_path("speeds"), i),
                                   QuantityKind::kSpeed, increasing)) {
          c.speeds_hz.push_back(*v);
        }
      }
    }
  }
  c.linearize_about = s.choice<OperatingPoint>("linearize_about",
                                               {{"equilibrium", OperatingPoint::kEquilibrium},
                                                {"transient", OperatingPoint::kTransient}},
                                               c.linearize_about)
                          .value_or(c.linearize_about);
  c.settle_time = s.quantity_or("settle_time", QuantityKind::kTime, c.settle_time, kPositive);
  c.modes = s.integer("modes", 1, false).value_or(c.modes);
  c.penalty_stiffness = s.quantity_or("penalty_stiffness", QuantityKind::kStiffness,
                                      c.penalty_stiffness, kPositive);
  s.finish();
}

void read_spectrogram(Section s, SpectrogramSpec& g) {
  g.window = s.quantity_or("window", QuantityKind::kTime, g.window, kPositive);
  g.shift = s.quantity_or("shift", QuantityKind::kTime, 0.6 * g.window, kPositive);
  if (auto channel = s.string("channel", false)) g.channel = *channel;
  g.threshold = s.quantity_or("threshold", QuantityKind::kDimensionless, g.threshold, kPositive);
  s.finish();
}

void read_verify(Section s, VerifySpec& verify) {
  verify.onset = s.choice<VerifyOnset>("onset", {{"growth", VerifyOnset::kGrowth}, {"threshold", VerifyOnset::kThreshold}},
                                       verify.onset)
                     .value_or(verify.onset);
  verify.tolerance =
      s.quantity_or("tolerance", QuantityKind::kDimensionless, verify.tolerance, kPositive);
  verify.growth_tolerance = s.quantity_or("growth_tolerance", QuantityKind::kDimensionless,
                                          verify.growth_tolerance, kPositive);
  verify.unbalance = s.boolean("unbalance").value_or(verify.unbalance);
  s.finish();
}

}  // namespace whirl::case_io
