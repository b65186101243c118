// Campbell diagram and damping map: data files and gnuplot scripts.
#include "campbell_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <fstream>

#include "list_option.h"
#include "plot.h"

namespace whirl::cli {
namespace {

int whirl_code(Whirl w) {
  switch (w) {
    case Whirl::kForward: return 1;
    case Whirl::kBackward: return -1;
    case Whirl::kMixed: return 0;
    case Whirl::kNone: return 2;
  }
  return 2;
}

// ", conical" after a mode id, nothing for an unlabelled mode.
std::string label_suffix(ModeLabel label) {
  return label == ModeLabel::kNone ? "" : fmt::format(", {}", to_string(label));
}

// gnuplot commands marking the onset on a plot whose y value there is y_expr.
std::string onset_marks(const CampbellResult& result, double y) {
  if (!result.onset) return "";
  return fmt::format(
      "set arrow from {0},graph 0 to {0},graph 1 nohead dt 3 lw 2 lc rgb 'red' front\n"
      "set label 'onset {0:.4g} Hz' at {0},{1} offset 1,0.7 tc rgb 'red' front\n",
      result.onset->speed_hz, y);
}

// A CSV field: the number, or empty where it is not finite (the log decrement of an
// overdamped mode, which has no oscillation to decrement).
std::string csv_number(double x) { return std::isfinite(x) ? fmt::format("{}", x) : std::string(); }

}  // namespace

namespace {

std::function<void(int, int)> campbell_progress(const CommandContext& context) {
  return [&context](int done, int total) { context.progress(fmt::format("campbell: {}/{} speeds", done, total)); };
}

}  // namespace

std::string describe_onset(const CampbellResult& result) {
  std::string text;
  if (result.onset_below_range)
    text += fmt::format("unstable already at the first speed {:.6g} Hz (mode {}{})\n",
                        result.speeds_hz.front(), result.onset->mode_id,
                        label_suffix(result.onset->label));
  else if (result.onset)
    text += fmt::format("onset of instability: {:.6g} Hz running speed, whirl at {:.6g} Hz (mode {}{})\n",
                        result.onset->speed_hz, result.onset->frequency_hz, result.onset->mode_id,
                        label_suffix(result.onset->label));
  else
    text += "no onset of instability in the speed range\n";
  for (const Crossing& c : result.crossings)
    text += fmt::format("  crossing to {:<8} at {:.6g} Hz, mode {}{} at {:.6g} Hz{}\n", to_string(c.to),
                        c.speed_hz, c.mode_id, label_suffix(c.label), c.frequency_hz,
                        !c.refined ? (c.appeared ? " (appeared unstable: not refined)" : " (not refined)")
                        : c.on_abscissa ? " (refined on the spectral abscissa)" : "");
  return text;
}

CampbellRequest campbell_request(const CommandContext& context, const std::string& speeds_override) {
  CampbellRequest request;
  if (!speeds_override.empty()) request.speeds_hz = parse_speed_list("--speeds", speeds_override);
  request.threads = context.options().threads;
  request.progress = campbell_progress(context);
  return request;
}

CampbellResult sweep_campbell(const CommandContext& context, const Model& model,
                              const std::string& speeds_override) {
  CampbellResult result = campbell_of_model(model, campbell_request(context, speeds_override)).data().result;
  context.end_progress();
  return result;
}

void write_campbell_artifacts(const CommandContext& context, const CampbellResult& result,
                              const std::string& case_name) {
  const auto& dir = context.out();
  {
    std::ofstream csv(dir / "campbell.csv");
    csv << "speed [Hz],mode id,frequency [Hz],real part [1/s],damping ratio [-],"
           "log decrement [-] (empty: overdamped),whirl,label\n";
    std::ofstream dat(dir / "campbell_modes.dat");
    dat << "# one block per mode id: speed [Hz], frequency [Hz], real part [1/s], damping ratio, "
           "whirl (1 forward, -1 backward, 0 mixed, 2 none)\n";
    for (const TrackedMode& m : result.modes) {
      dat << "# mode " << m.id << "\n";
      for (size_t k = 0; k < result.speeds_hz.size(); ++k) {
        if (std::isnan(m.frequency_hz[k])) continue;
        csv << fmt::format("{},{},{},{},{},{},{},{}\n", result.speeds_hz[k], m.id, m.frequency_hz[k],
                           csv_number(m.real_part[k]), csv_number(m.damping_ratio[k]),
                           csv_number(m.log_decrement[k]), to_string(m.whirl[k]), to_string(m.label[k]));
        dat << fmt::format("{} {} {} {} {}\n", result.speeds_hz[k], m.frequency_hz[k],
                           m.real_part[k], m.damping_ratio[k], whirl_code(m.whirl[k]));
      }
      dat << "\n\n";
    }
  }
  const int blocks = static_cast<int>(result.modes.size());
  if (blocks == 0) return;
  double top = 0.0;
  for (const TrackedMode& m : result.modes)
    for (double f : m.frequency_hz)
      if (!std::isnan(f)) top = std::max(top, f);
  const double onset_f = result.onset ? result.onset->frequency_hz : 0.0;
  // One explicit curve per mode: a distinct colour for each, and a key entry only for the
  // modes present over at least a fifth of the sweep (a mode that enters the lowest set for
  // a few speeds is drawn thin and grey, unlabelled).
  std::string forward, backward, damping_curves;
  static constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                             "#17becf", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"};
  int shown = 0;
  for (int i = 0; i < blocks; ++i) {
    const TrackedMode& m = result.modes[i];
    const auto present = std::count_if(m.frequency_hz.begin(), m.frequency_hz.end(),
                                       [](double f) { return !std::isnan(f); });
    const bool major = 5 * present >= static_cast<long>(result.speeds_hz.size());
    const std::string style =
        major ? fmt::format("lw 2 lc rgb '{}'", kColours[shown++ % std::size(kColours)])
              : std::string("lw 1 lc rgb 'gray70'");
    // The key names the mode's prevailing label (mode_labels.h), e.g. 'mode 0 (conical)'.
    const ModeLabel label = dominant_label(m);
    const std::string title =
        major ? fmt::format("t 'mode {}{}'", m.id,
                            label == ModeLabel::kNone ? "" : fmt::format(" ({})", to_string(label)))
              : std::string("notitle");
    forward += fmt::format(", \\\n  'campbell_modes.dat' index {} u 1:($5==-1?NaN:$2) w l {} {}", i, style, title);
    backward += fmt::format(", \\\n  'campbell_modes.dat' index {} u 1:($5==-1?$2:NaN) w l dt 2 {} notitle", i, style);
    damping_curves += fmt::format("{}'campbell_modes.dat' index {} u 1:4 w l {} {}", i ? ", \\\n  " : "", i,
                                  style, title);
  }
  const std::string campbell = fmt::format(R"(set title {}
set xlabel 'running speed [Hz]'
set ylabel 'natural frequency [Hz]'
set grid
set key outside right top
set yrange [0:{}]
{}set style line 100 lc rgb 'gray40' dt 2 lw 1.5
set style line 101 lc rgb 'gray60' dt 4 lw 1.5
plot x ls 100 t '1X', 0.5*x ls 101 t '0.5X'{}{}, \
  NaN w l lw 2 lc rgb 'black' t 'forward (solid)', NaN w l lw 2 dt 2 lc rgb 'black' t 'backward (dashed)'
)", gnuplot_quote(case_name + ": Campbell diagram"), 1.15 * top, onset_marks(result, onset_f),
      forward, backward);
  render_plot(dir, "campbell", campbell);
  const std::string damping = fmt::format(R"(set title {}
set xlabel 'running speed [Hz]'
set ylabel 'damping ratio {{/Symbol z}} = -Re {{/Symbol l}} / |{{/Symbol l}}| [-]'
set grid
set key outside right top
set xzeroaxis lt -1 lw 2
{}plot {}
)", gnuplot_quote(case_name + ": damping map (negative = unstable)"), onset_marks(result, 0.0),
      damping_curves);
  render_plot(dir, "damping", damping);
}

}  // namespace whirl::cli
