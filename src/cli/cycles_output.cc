// Writers of a cycles analysis; see cycles_output.h.
#include "cycles_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "plot.h"

namespace whirl::cli {
namespace {

double largest_eps(const WhirlCycle& c) {
  double e = 0.0;
  for (const FilmEccentricity& f : c.max_eps) e = std::max(e, f.value);
  return e;
}

// Converged cycles in speed order into runs of equal stability, each run's first point the
// last of the run before (so the curve is continuous); one block per run.
void write_runs(std::ofstream& stable, std::ofstream& unstable, const std::vector<const WhirlCycle*>& points) {
  const WhirlCycle* previous = nullptr;
  for (const WhirlCycle* c : points) {
    const auto row = [&](std::ofstream& out, const WhirlCycle& p) {
      out << p.speed_hz;
      for (const FilmEccentricity& e : p.max_eps) out << ' ' << e.value;
      out << '\n';
    };
    if (previous && previous->stable != c->stable) {
      (previous->stable ? stable : unstable) << "\n\n";
      row(c->stable ? stable : unstable, *previous);
    }
    row(c->stable ? stable : unstable, *c);
    previous = c;
  }
  stable << "\n\n";
  unstable << "\n\n";
}

std::vector<std::string> film_names(const CyclesResult& r) {
  for (const WhirlCycle& c : r.cycles)
    if (!c.max_eps.empty()) {
      std::vector<std::string> names;
      for (const FilmEccentricity& e : c.max_eps) names.push_back(e.film);
      return names;
    }
  for (const HopfPoint& h : r.hopf)
    if (!h.branch.empty()) {
      std::vector<std::string> names;
      for (const FilmEccentricity& e : h.branch.front().max_eps) names.push_back(e.film);
      return names;
    }
  for (const std::vector<FilmEccentricity>& eq : r.equilibrium_eps)
    if (!eq.empty()) {
      std::vector<std::string> names;
      for (const FilmEccentricity& e : eq) names.push_back(e.film);
      return names;
    }
  return {};
}

// bifurcation_equilibrium.dat: index 0 the speeds where the equilibrium is stable, index 1
// where unstable, each row the speed and the equilibrium's eps of each film.
void write_equilibrium(const std::filesystem::path& dir, const CyclesResult& r, const std::vector<std::string>& films) {
  std::ofstream eq(dir / "bifurcation_equilibrium.dat");
  eq << "# speed [Hz], the equilibrium's eps of each film:";
  for (const std::string& name : films) eq << ' ' << name;
  eq << "; index 0 where the equilibrium is stable, index 1 where unstable\n";
  for (const bool want_stable : {true, false}) {
    bool in_run = false;  // one blank line between runs (two would start a new index)
    for (std::size_t k = 0; k < r.campbell.speeds_hz.size(); ++k) {
      const bool s = r.campbell.status[k].ok && r.campbell.modal[k].stable();
      const bool drawn = s == want_stable && k < r.equilibrium_eps.size() && r.equilibrium_eps[k].size() == films.size();
      if (drawn) {
        eq << r.campbell.speeds_hz[k];
        for (const FilmEccentricity& e : r.equilibrium_eps[k]) eq << ' ' << e.value;
        eq << '\n';
      } else if (in_run) {
        eq << '\n';
      }
      in_run = drawn;
    }
    eq << "\n\n";
  }
}

// The gnuplot plot command: per film its cycles (solid stable, dashed unstable), the
// equilibrium (thick) and, when given, the run-up's envelope (thin, dotted), one colour a film.
std::string plot_command(const std::vector<std::string>& films, const RunupEnvelope* envelope) {
  std::string body = "plot ";
  for (std::size_t f = 0; f < films.size(); ++f)
    body += fmt::format(
        "'bifurcation_stable.dat' u 1:{0} w lp lc {1} dt 1 pt 7 ps 0.6 title {2}, "
        "'bifurcation_unstable.dat' u 1:{0} w lp lc {1} dt 2 pt 6 ps 0.6 notitle, "
        "'bifurcation_equilibrium.dat' index 0 u 1:{0} w l lc {1} lw 4 dt 1 title {3}, "
        "'' index 1 u 1:{0} w l lc {1} lw 4 dt 2 notitle, ",
        f + 2, f + 1, gnuplot_quote(films[f] + " cycles"), gnuplot_quote(films[f] + " equilibrium (thick)"));
  if (envelope)
    for (std::size_t f = 0; f < envelope->films.size(); ++f) {
      const auto same = std::find(films.begin(), films.end(), envelope->films[f]);
      const std::size_t colour = same != films.end() ? same - films.begin() + 1 : films.size() + f + 1;
      body += fmt::format("'runup_envelope.dat' u 1:{} w l lc {} lw 1 dt 3 title {}, ", f + 2, colour,
                          gnuplot_quote(envelope->films[f] + " run-up envelope"));
    }
  body.resize(body.size() - 2);  // the last ", "
  return body + "\n";
}

void write_csv(const std::filesystem::path& dir, const CyclesResult& r, const std::vector<std::string>& films) {
  std::ofstream csv(dir / "cycles.csv");
  csv << "speed [Hz],status,period [s],whirl frequency [Hz],stable,largest non-trivial |mu|,"
         "trivial multiplier distance";
  for (const std::string& f : films) csv << ",max eps " << f;
  csv << "\n";
  for (const WhirlCycle& c : r.cycles) {
    const bool ok = c.status == CycleStatus::kConverged;
    const double mu = ok && !c.floquet.nontrivial.empty() ? std::abs(c.floquet.nontrivial.front()) : NAN;
    csv << fmt::format("{},{},{},{},{},{},{}", c.speed_hz, to_string(c.status), ok ? fmt::format("{}", c.period_s) : "",
                       ok ? fmt::format("{}", c.whirl_frequency_hz) : "", ok ? (c.stable ? "1" : "0") : "",
                       std::isfinite(mu) ? fmt::format("{}", mu) : "", ok ? fmt::format("{}", c.floquet.trivial_distance) : "");
    for (std::size_t f = 0; f < films.size(); ++f) csv << ',' << (f < c.max_eps.size() ? fmt::format("{}", c.max_eps[f].value) : "");
    csv << "\n";
  }
  std::ofstream branches(dir / "hopf_branches.csv");
  branches << "onset [Hz],speed [Hz],period [s],stable";
  for (const std::string& f : films) branches << ",max eps " << f;
  branches << "\n";
  for (const HopfPoint& h : r.hopf)
    for (const WhirlCycle& c : h.branch) {
      branches << fmt::format("{},{},{},{}", h.speed_hz, c.speed_hz, c.period_s, c.stable ? 1 : 0);
      for (const FilmEccentricity& e : c.max_eps) branches << ',' << e.value;
      branches << "\n";
    }
}

}  // namespace

void write_cycles_artifacts(const CommandContext& context, const CyclesResult& r, const std::string& case_name,
                            const RunupEnvelope* envelope) {
  const auto& dir = context.out();
  const std::vector<std::string> films = film_names(r);
  write_csv(dir, r, films);
  {
    std::ofstream stable(dir / "bifurcation_stable.dat"), unstable(dir / "bifurcation_unstable.dat");
    for (std::ofstream* f : {&stable, &unstable}) {
      *f << "# speed [Hz], max eps of each film:";
      for (const std::string& name : films) *f << ' ' << name;
      *f << "; one block per run of the same stability (cycles at the speeds, then each Hopf branch)\n";
    }
    std::vector<const WhirlCycle*> points;
    for (const WhirlCycle& c : r.cycles)
      if (c.status == CycleStatus::kConverged) points.push_back(&c);
    write_runs(stable, unstable, points);
    for (const HopfPoint& h : r.hopf) {
      points.clear();
      for (const WhirlCycle& c : h.branch) points.push_back(&c);
      write_runs(stable, unstable, points);
    }
  }
  write_equilibrium(dir, r, films);
  if (envelope) write_runup_envelope(dir, *envelope);
  if (films.empty()) return;
  const std::string body = fmt::format(
      "set title {}\nset xlabel 'shaft speed [Hz]'\nset ylabel 'max eccentricity ratio [-]'\n"
      "set yrange [0:1.05]\nset key top left\nset grid\n{}",
      gnuplot_quote(case_name + ": whirl cycles (no unbalance); solid stable, dashed unstable"),
      plot_command(films, envelope));
  render_plot(dir, "bifurcation", body);
}

std::string describe_cycles(const CyclesResult& r) {
  std::string s = "cycles without unbalance (autonomous system):\n";
  for (const HopfPoint& h : r.hopf)
    s += fmt::format("  Hopf at {:.5g} Hz ({:.4g} Hz whirl): {}{}\n", h.speed_hz, h.frequency_hz, h.type,
                     h.fold_speed_hz ? fmt::format(", fold at {:.5g} Hz", *h.fold_speed_hz) : "");
  for (const WhirlCycle& c : r.cycles) {
    s += fmt::format("  {:8.5g} Hz: {}", c.speed_hz, to_string(c.status));
    if (c.status == CycleStatus::kConverged)
      s += fmt::format(", whirl {:.5g} Hz, max eps {:.4f}, {}", c.whirl_frequency_hz, largest_eps(c),
                       c.stable ? "stable" : "unstable");
    s += "\n";
  }
  return s;
}

}  // namespace whirl::cli
