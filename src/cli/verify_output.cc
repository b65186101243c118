// Linear onset against run-up onset for one model: the analyses, summary and figures.
#include "verify_output.h"

#include <fmt/format.h>

#include <cmath>

#include "campbell_output.h"
#include "plot.h"
#include "runup_execution.h"
#include "runup_output.h"

namespace whirl::cli {
namespace {

// The mode whose onset is compared, or else the least damped one.
int critical_mode(const CampbellResult& c) {
  if (c.onset) return c.onset->mode_id;
  int best = -1;
  double most = -std::numeric_limits<double>::infinity();
  for (const TrackedMode& m : c.modes)
    for (double r : m.damping_ratio)
      if (!std::isnan(r) && -r > most) {
        most = -r;
        best = m.id;
      }
  return best;
}

// Paper Fig. 7 in one picture: spectrogram, eigenfrequencies and the damping of the
// critical mode over one speed axis, both onsets marked.
void write_summary_figure(const CommandContext& context, const CampbellResult& campbell,
                          const VerifyResult& v, const std::string& title, bool have_spectrogram) {
  std::string lines;
  if (v.linear_speed_hz)
    lines += fmt::format("set arrow 1 from {0},graph 0 to {0},graph 1 nohead lw 2 dt 2 lc rgb 'red' front\n",
                         *v.linear_speed_hz);
  if (v.runup_speed_hz)
    lines += fmt::format("set arrow 2 from {0},graph 0 to {0},graph 1 nohead lw 2 dt 3 lc rgb 'cyan' front\n",
                         *v.runup_speed_hz);
  const int mode = critical_mode(campbell);
  int block = 0;
  for (size_t i = 0; i < campbell.modes.size(); ++i)
    if (campbell.modes[i].id == mode) block = static_cast<int>(i);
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
set yrange [*:*]
set title sprintf('damping of mode %d (red: linear onset, cyan: run-up onset)', {})
set ylabel 'damping ratio [-]'
set xlabel 'running speed [Hz]'
set xzeroaxis lt -1 lw 2
plot 'campbell_modes.dat' index {} u 1:4 w lp lw 2 pt 7 ps 0.5 lc {} t sprintf('mode %d', {})
unset multiplot
)", gnuplot_quote(title), x0, x1, lines, spectrogram, f_top, campbell.modes.size() - 1, block, block,
      block + 1, block);
  render_plot(context.out(), "verify", body, 1100, 1300);
}

int verify_exit_code(VerifyStatus status) {
  switch (status) {
    case VerifyStatus::kAgree: return kSuccess;
    case VerifyStatus::kDisagree: return kVerifyFailed;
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
  const CampbellResult campbell = sweep_campbell(context, model);
  context.say(fmt::format("whirl verify {}: {}run-up", spec.name, describe_onset(campbell)));
  const RunupExecution run = execute_runup(context, model);
  const RunupAnalysis* analysis = run.analysis ? &*run.analysis : nullptr;
  VerifyReport report;
  VerifyOptions options;
  options.tolerance = spec.verify.tolerance;
  const VerifyResult& v = report.outcome = compare_onsets(campbell, run.result, analysis, options);

  report.summary = verify_json(spec, v, campbell, run.result, analysis);
  if (context.has_out()) {
    write_campbell_artifacts(context, campbell, spec.name);
    if (analysis) write_spectrogram(context, run.result, *analysis, spec.name + ": run-up spectrogram");
    write_orbits_and_histories(context, model, run.result, default_orbit_speeds(run.result), 10,
                               spec.name);
    write_summary_figure(context, campbell, v, spec.name + ": linear onset vs run-up onset",
                         analysis != nullptr);
  }
  report.exit_code = verify_exit_code(v.status);
  return report;
}

std::string describe_verify(const std::string& case_name, const VerifyResult& v, double tolerance) {
  const auto show = [](const std::optional<double>& x) {
    return x ? fmt::format("{:.5g} Hz", *x) : std::string("none in the speed range");
  };
  return fmt::format("{}: linear onset {} (whirl {}), run-up onset {} (whirl {}): {}{}", case_name,
                     show(v.linear_speed_hz), show(v.linear_frequency_hz), show(v.runup_speed_hz),
                     show(v.runup_frequency_hz), v.agree ? "AGREE" : "DISAGREE",
                     std::isnan(v.relative_difference)
                         ? std::string()
                         : fmt::format(" (difference {:.1f} %, tolerance {:.1f} %)",
                                       100 * v.relative_difference, 100 * tolerance));
}

}  // namespace whirl::cli
