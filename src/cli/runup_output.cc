// Run-up data files and gnuplot scripts.
#include "runup_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "plot.h"

namespace whirl::cli {
namespace {

// Names of the ring-speed channels recorded in the run.
std::vector<std::string> ring_speed_channels(const Recording& r) {
  std::vector<std::string> names;
  for (const Channel& c : r.channels())
    if (c.name.size() > 11 && c.name.ends_with(".ring.speed")) names.push_back(c.name);
  return names;
}

}  // namespace

void write_spectrogram(const CommandContext& context, const RunupResult& result,
                       const RunupAnalysis& analysis, const std::string& title,
                       const std::string& extra_marks) {
  const Spectrogram& s = analysis.spectrogram;
  if (s.times.empty()) return;
  const auto [low_speed, top_speed] = std::minmax_element(s.speeds_hz.begin(), s.speeds_hz.end());
  const double f_max = 1.1 * *top_speed;
  // Over shaft speed (a run-down too); at one constant speed over time, with 1X at that speed.
  const bool over_time = !(*top_speed > *low_speed);
  const auto& dir = context.out();
  double amplitude_max = 0.0;
  {
    std::ofstream dat(dir / "spectrogram.dat");
    dat << "# channel " << analysis.channel
        << ": shaft speed [Hz], time [s], frequency [Hz], amplitude [unit of the channel]\n";
    for (size_t w = 0; w < s.times.size(); ++w) {
      for (size_t k = 0; k < s.frequencies_hz.size() && s.frequencies_hz[k] <= f_max; ++k) {
        amplitude_max = std::max(amplitude_max, s.amplitude(w, k));
        dat << fmt::format("{} {} {} {:.6e}\n", s.speeds_hz[w], s.times[w], s.frequencies_hz[k],
                           s.amplitude(w, k));
      }
      dat << "\n";
    }
  }
  // Ring speeds over shaft speed, averaged over each spectrogram window.
  const Recording& r = result.recording;
  const auto rings = ring_speed_channels(r);
  std::string ring_plots;
  if (!rings.empty()) {
    std::ofstream dat(dir / "ring_speeds.dat");
    dat << "# shaft speed [Hz]";
    for (const auto& name : rings) dat << ", " << name << " [Hz]";
    dat << "\n";
    const auto speed = r.column("speed");
    std::vector<std::vector<double>> columns;
    for (const auto& name : rings) columns.push_back(r.column(name));
    const size_t stride = std::max<size_t>(1, speed.size() / 2000);
    for (size_t i = 0; i < speed.size(); i += stride) {
      dat << speed[i];
      for (const auto& c : columns) dat << " " << c[i];
      dat << "\n";
    }
    for (size_t j = 0; j < rings.size(); ++j)
      ring_plots += fmt::format(", 'ring_speeds.dat' u 1:{}:({}) w l lw 2 lc rgb '{}' t {}", j + 2,
                                amplitude_max, j ? "orange" : "green", gnuplot_quote(rings[j]));
  }
  std::string marks = extra_marks;
  // Label texts climb in three rows, so that events close in speed stay readable.
  for (size_t i = 0; i < analysis.events.size(); ++i) {
    const WhirlEvent& e = analysis.events[i];
    marks += fmt::format("set label {} at {},{},{} front point pt 7 ps 1.5 lc rgb 'red' tc rgb 'white' offset 1,{}\n",
                         gnuplot_quote(fmt::format("{} {:.4g} Hz at {:.4g} Hz", to_string(e.kind),
                                                   e.frequency_hz, e.speed_hz)),
                         over_time ? e.time_s : e.speed_hz, e.frequency_hz, amplitude_max, 1 + 1.5 * (i % 3));
  }
  const std::string body = fmt::format(R"(set title {}
set xlabel {}
set ylabel 'frequency [Hz]'
set cblabel {}
set view map
set pm3d map corners2color c1
set logscale cb
set cbrange [{}:{}]
{}
set xrange [{}:{}]
set yrange [0:{}]
set key outside top horizontal
{}splot 'spectrogram.dat' u {}:3:($4 > 0 ? $4 : 1e-30) w pm3d t '', \
  '+' u 1:({}):({}) w l lw 1.5 dt 2 lc rgb 'white' t '1X', \
  '+' u 1:(0.5*{}):({}) w l lw 1.5 dt 4 lc rgb 'gray' t '0.5X'{}
)", gnuplot_quote(title), over_time ? "'time [s]'" : "'shaft speed [Hz]'",
      gnuplot_quote(fmt::format("amplitude of {} (log scale)", analysis.channel)), amplitude_max * 1e-4,
      amplitude_max, kPalette, over_time ? s.times.front() : *low_speed, over_time ? s.times.back() : *top_speed,
      f_max, marks, over_time ? 2 : 1, over_time ? fmt::format("{}", *top_speed) : "$1", amplitude_max,
      over_time ? fmt::format("{}", *top_speed) : "$1", amplitude_max, over_time ? "" : ring_plots);
  render_plot(dir, "spectrogram", body);
}

std::vector<double> default_orbit_speeds(const RunupResult& result) {
  const Recording& r = result.recording;
  if (r.num_rows() == 0) return {};
  const auto speed = r.column("speed");
  const auto [lo, hi] = std::minmax_element(speed.begin(), speed.end());
  return {*lo + (*hi - *lo) / 3.0, *lo + 2.0 * (*hi - *lo) / 3.0};
}

namespace {

// Orbits of the first bearing's journal (or ring and shaft-in-ring) at the given speeds.
void write_orbits(const CommandContext& context, const Model& model, const Recording& r,
                  const std::vector<double>& speeds_hz, int revolutions, const std::string& title) {
  const auto& dir = context.out();
  const BearingPlacement& first = model.bearings.front();
  const std::string journal = model.rotor.nodes.at(model.spec.bearings.front().node).label;
  const std::string bearing = first.bearing->name();
  const bool ring = first.bearing->has_ring();
  const auto clearances = first.bearing->clearances();

  // Orbits: (name of the curve, channel y, channel z, clearance circle)
  struct Curve {
    std::string label, y, z;
    double clearance;
  };
  std::vector<Curve> curves;
  if (clearances.empty()) {  // a linear bearing: no film to draw the orbit in
    context.say("whirl: no orbit plot: the first bearing has no fluid film");
  } else if (ring) {
    curves.push_back({"ring in housing", bearing + ".ring.y", bearing + ".ring.z", clearances.at(1)});
    curves.push_back({"shaft relative to ring", bearing + ".relative.y", bearing + ".relative.z",
                      clearances.at(0)});
  } else {
    curves.push_back({"journal " + journal, journal + ".y", journal + ".z", clearances.at(0)});
  }
  int index = 0;
  std::string panels;
  for (double speed : speeds_hz) {
    std::string panel = fmt::format("set title '{:.5g} Hz ({} revolutions)'\n", speed, revolutions);
    std::string curves_text;
    for (const Curve& c : curves) {
      Orbit orbit;
      try {
        orbit = extract_orbit(r, c.y, c.z, speed, revolutions);
      } catch (const std::invalid_argument& e) {
        context.say(fmt::format("whirl: orbit at {} Hz skipped: {}", speed, e.what()));
        continue;
      }
      const std::string file = fmt::format("orbit_{}.dat", index++);
      std::ofstream dat(dir / file);
      dat << "# " << c.label << " at " << speed << " Hz: y [um], z [um]\n";
      for (size_t i = 0; i < orbit.y.size(); ++i) dat << orbit.y[i] * 1e6 << " " << orbit.z[i] * 1e6 << "\n";
      curves_text += fmt::format("'{}' u 1:2 w l lw 1.5 t {}, ", file, gnuplot_quote(c.label));
      curves_text += fmt::format("{0}*cos(t),{0}*sin(t) w l dt 2 lc rgb 'gray30' t {1}, ",
                                 c.clearance * 1e6,
                                 gnuplot_quote(fmt::format("clearance {:.3g} um", c.clearance * 1e6)));
    }
    if (curves_text.empty()) continue;
    curves_text.resize(curves_text.size() - 2);
    panels += panel + "plot " + curves_text + "\n";
  }
  if (!panels.empty()) {
    const std::string body = fmt::format(R"(set parametric
set trange [0:2*pi]
set size ratio -1
set grid
set xlabel 'y [um]'
set ylabel 'z [um]'
set key bottom outside
set multiplot layout 1,{} title {}
{}unset multiplot
)", speeds_hz.size(), gnuplot_quote(title + ": orbits"), panels);
    render_plot(dir, "orbits", body, 550 * static_cast<int>(speeds_hz.size()), 620);
  }
}

// Eccentricity ratios and ring speeds over time (decimated for plotting).
void write_histories(const CommandContext& context, const Recording& r, const std::string& title) {
  const auto& dir = context.out();
  std::vector<std::string> eps, speeds{"speed"};
  for (const Channel& c : r.channels()) {
    if (c.name.ends_with(".eps")) eps.push_back(c.name);
    if (c.name.ends_with(".ring.speed")) speeds.push_back(c.name);
  }
  {
    std::ofstream dat(dir / "histories.dat");
    dat << "# time [s]";
    for (const auto& n : eps) dat << ", " << n << " [1]";
    for (const auto& n : speeds) dat << ", " << n << " [Hz]";
    dat << "\n";
    const size_t stride = std::max<size_t>(1, r.num_rows() / 20000);
    std::vector<int> columns{0};
    for (const auto& n : eps) columns.push_back(r.index(n));
    for (const auto& n : speeds) columns.push_back(r.index(n));
    for (size_t row = 0; row < r.num_rows(); row += stride) {
      for (size_t j = 0; j < columns.size(); ++j) dat << (j ? " " : "") << r.value(row, columns[j]);
      dat << "\n";
    }
  }
  std::string eps_plot, speed_plot;
  for (size_t j = 0; j < eps.size(); ++j)
    eps_plot += fmt::format("{}'histories.dat' u 1:{} w l t {}", j ? ", " : "", j + 2, gnuplot_quote(eps[j]));
  for (size_t j = 0; j < speeds.size(); ++j)
    speed_plot += fmt::format("{}'histories.dat' u 1:{} w l lw 2 t {}", j ? ", " : "",
                              eps.size() + j + 2, gnuplot_quote(j ? speeds[j] : "shaft speed"));
  const std::string body = fmt::format(R"(set multiplot layout 2,1 title {}
set grid
set key outside right
set xlabel 'time [s]'
set ylabel 'eccentricity ratio [-]'
set yrange [0:1]
plot {}
set yrange [*:*]
set ylabel 'speed [Hz]'
plot {}
unset multiplot
)", gnuplot_quote(title + ": histories"), eps_plot.empty() ? "NaN notitle" : eps_plot, speed_plot);
  render_plot(dir, "histories", body, 1100, 800);
}

}  // namespace

void write_orbits_and_histories(const CommandContext& context, const Model& model,
                                const RunupResult& result, const std::vector<double>& speeds_hz,
                                int revolutions, const std::string& title) {
  const Recording& r = result.recording;
  if (model.bearings.empty() || r.num_rows() == 0) return;
  write_orbits(context, model, r, speeds_hz, revolutions, title);
  write_histories(context, r, title);
}

}  // namespace whirl::cli
