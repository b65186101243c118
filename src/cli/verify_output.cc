// Linear onset against run-up onset for one model: the analyses, summary and figures.
#include "verify_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "campbell_output.h"
#include "plot.h"
#include "runup_execution.h"
#include "runup_output.h"

namespace whirl::cli {
namespace {

// The measured growth rates beside Re lambda at the same speeds, CSV and gnuplot data.
void write_growth_rates(const CommandContext& context, const VerifyResult& v) {
  std::ofstream csv(context.out() / "growth_rates.csv");
  csv << "speed [Hz],measured growth rate [1/s],linear Re lambda [1/s]\n";
  std::ofstream dat(context.out() / "growth_rates.dat");
  dat << "# speed [Hz], measured growth rate [1/s], Re lambda of the critical mode [1/s]\n";
  for (const GrowthComparison& g : v.growth_rates) {
    csv << fmt::format("{},{},{}\n", g.speed_hz, g.measured_per_s, g.linear_per_s);
    dat << fmt::format("{} {} {}\n", g.speed_hz, g.measured_per_s, g.linear_per_s);
  }
  if (v.growth_rates.empty()) dat << "NaN NaN NaN\n";  // gnuplot needs one row
}

// Vertical dashed lines at the onsets (linear red, lag-free run-up green, threshold cyan).
std::string onset_arrows(const VerifyResult& v) {
  std::string lines;
  const auto arrow = [&](int id, const std::optional<double>& x, int dash, const char* colour) {
    if (x)
      lines += fmt::format("set arrow {} from {},graph 0 to {},graph 1 nohead lw 2 dt {} lc rgb '{}' front\n", id,
                           *x, *x, dash, colour);
  };
  arrow(1, v.linear_speed_hz, 2, "red");
  arrow(2, v.growth_onset_speed_hz, 1, "dark-green");
  arrow(3, v.runup_speed_hz, 3, "cyan");
  return lines;
}

// The y range of the growth panel: the measured rates and as much below zero.
std::string growth_range(const VerifyResult& v) {
  double top = 0.0;
  for (const GrowthComparison& g : v.growth_rates) top = std::max({top, g.measured_per_s, g.linear_per_s});
  return top > 0.0 ? fmt::format("set yrange [{}:{}]\n", -1.5 * top, 1.5 * top) : "set yrange [*:*]\n";
}

// Paper Fig. 7 in one picture: spectrogram, eigenfrequencies and the growth rate of the
// critical mode (Re lambda) with the run-up's measured growth rates over one speed axis,
// the onsets marked.
void write_summary_figure(const CommandContext& context, const CampbellResult& campbell,
                          const VerifyResult& v, const std::string& title, bool have_spectrogram) {
  const std::string lines = onset_arrows(v);
  const int block = std::max(critical_mode_index(campbell), 0);
  const int mode = campbell.modes.empty() ? -1 : campbell.modes[static_cast<size_t>(block)].id;
  const double x0 = campbell.speeds_hz.front(), x1 = campbell.speeds_hz.back();
  const double f_top = 0.6 * x1;  // the subsynchronous band and the lower harmonics
  const std::string spectrogram = have_spectrogram ? fmt::format(R"(set title 'run-up spectrogram (log amplitude)'
set ylabel 'frequency [Hz]'
stats 'spectrogram.dat' u 4 nooutput
set logscale cb
set cbrange [STATS_max*1e-4:STATS_max]
{}
unset colorbox
set yrange [0:{}]
set view map
set pm3d map corners2color c1
splot 'spectrogram.dat' u 1:3:($4 > 0 ? $4 : 1e-30) w pm3d t ''
unset logscale cb
unset view
unset pm3d
)", kPalette, f_top) : "set title 'no spectrogram (run-up too short)'\nplot NaN notitle\n";
  // Equal margins so that the three speed axes line up.
  const std::string body = fmt::format(R"(set multiplot layout 3,1 title {}
set lmargin at screen 0.1
set rmargin at screen 0.95
set xrange [{}:{}]
set grid
set key inside left top
{}{}set title 'linearized eigenfrequencies (tracked modes)'
set ylabel 'frequency [Hz]'
set yrange [0:{}]
plot for [i=0:{}] 'campbell_modes.dat' index i u 1:2 w l lw 2 lc i+1 notitle, x w l dt 2 lc rgb 'gray40' t '1X', 0.5*x w l dt 4 lc rgb 'gray60' t '0.5X'
{}set title sprintf('growth rate of mode %d (onsets: red linear, green run-up growth, cyan run-up threshold)', {})
set ylabel 'growth rate [1/s]'
set xlabel 'running speed [Hz]'
set xzeroaxis lt -1 lw 2
plot 'campbell_modes.dat' index {} u 1:3 w lp lw 2 pt 7 ps 0.5 lc {} t sprintf('Re {{/Symbol l}}, mode %d', {}), \
  'growth_rates.dat' u 1:2 w p pt 6 ps 1 lc rgb 'black' t 'run-up d ln A/dt'
unset multiplot
)", gnuplot_quote(title), x0, x1, lines, spectrogram, f_top, campbell.modes.size() - 1, growth_range(v), mode,
      block, block + 1, mode);
  render_plot(context.out(), "verify", body, 1100, 1300);
}

int verify_exit_code(VerifyStatus status) {
  switch (status) {
    case VerifyStatus::kAgree: return kSuccess;
    case VerifyStatus::kDisagree:
    case VerifyStatus::kInconclusive: return kVerifyFailed;
    case VerifyStatus::kRunupInterrupted: return kInterrupted;
    case VerifyStatus::kRunupFailed:
    case VerifyStatus::kCampbellFailed: return kNumericalFailure;
  }
  return kNumericalFailure;
}

}  // namespace

VerifyReport verify_model(const CommandContext& context, const Model& model) {
  const CaseSpec& spec = model.spec;
  context.say(fmt::format("whirl verify {}: linear analysis", spec.name));
  const VerifyAnalysis a = verify_of_model(
      model, {campbell_request(context), runup_request(context)}, [&](const CampbellResult& campbell) {
        context.end_progress();
        context.say(fmt::format("whirl verify {}: {}run-up", spec.name, describe_onset(campbell)));
      });
  context.end_progress();
  const CampbellResult& campbell = a.campbell.data().result;
  const RunupResult& run = a.runup->result;
  const RunupAnalysis* analysis = a.runup->analysis ? &*a.runup->analysis : nullptr;
  VerifyReport report;
  const VerifyResult& v = report.outcome = a.result;
  report.summary = verify_summary_json(spec.name, v, campbell, run, analysis);
  if (context.has_out()) {
    write_campbell_artifacts(context, campbell, spec.name);
    if (analysis) write_spectrogram(context, run, *analysis, spec.name + ": run-up spectrogram");
    write_orbits_and_histories(context, model, run, default_orbit_speeds(run), 10, spec.name);
    write_growth_rates(context, v);
    write_summary_figure(context, campbell, v, spec.name + ": linear analysis vs run-up",
                         analysis != nullptr);
  }
  report.exit_code = verify_exit_code(v.status);
  return report;
}

std::string describe_verify(const std::string& case_name, const VerifyResult& v) {
  const auto show = [](const std::optional<double>& x) {
    return x ? fmt::format("{:.5g} Hz", *x) : std::string("none in the speed range");
  };
  const auto percent = [](double x) { return std::isnan(x) ? std::string("-") : fmt::format("{:.1f} %", 100 * x); };
  const bool growth = v.options.onset == VerifyOnset::kGrowth;
  return fmt::format("{}: linear onset {} (whirl {}), run-up ({}) growth onset {} (difference {}), threshold onset {} "
                     "(whirl {}, difference {}); {} onset compared, tolerance {}; growth rates at {} speeds: "
                     "difference {} (tolerance {}{}): {}",
                     case_name, show(v.linear_speed_hz), show(v.linear_frequency_hz),
                     v.unbalance ? "with unbalance" : "without unbalance", show(v.growth_onset_speed_hz),
                     percent(v.relative_difference), show(v.runup_speed_hz), show(v.runup_frequency_hz),
                     percent(v.threshold_relative_difference), growth ? "growth" : "threshold",
                     percent(v.options.tolerance), v.growth_rates.size(), percent(v.growth_difference),
                     percent(v.options.growth_tolerance), growth ? "" : ", not judged",
                     v.status == VerifyStatus::kInconclusive ? "INCONCLUSIVE: " + v.message
                                                             : std::string(v.agree ? "AGREE" : "DISAGREE"));
}

}  // namespace whirl::cli
