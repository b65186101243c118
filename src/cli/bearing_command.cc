// whirl bearing CASE --speeds LIST --load N: static equilibrium and the 8 coefficients of one
// film per speed, with CSV, JSON and plots (coefficients over speed, pressure field).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "command_context.h"
#include "commands.h"
#include "film/reynolds_film.h"
#include "io/input_error.h"
#include "list_option.h"
#include "plot.h"
#include "api/internal.h"

namespace whirl::cli {
namespace {

struct BearingOptions {
  CommonOptions common;
  std::string bearing;       // name; empty: the first fluid-film bearing
  std::string film;            // of a floating ring (empty: inner)
  std::string speeds;
  double load = 0.0;
  double field_speed = 0.0;  // Hz; 0: the middle speed
};

void write_coefficients(const CommandContext& context, const BearingAnalysisResult& result,
                        const std::string& title) {
  {
    std::ofstream csv(context.out() / "bearing.csv");
    csv << "speed [Hz],load [N],eccentricity ratio [-],attitude angle [deg],Sommerfeld number [-],"
           "max pressure [Pa],friction torque [N m],kyy [N/m],kyz [N/m],kzy [N/m],kzz [N/m],"
           "cyy [N s/m],cyz [N s/m],czy [N s/m],czz [N s/m]\n";
    for (const BearingPoint& p : result.points) {
      if (p.status != BearingPointStatus::kConverged) continue;
      csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", p.speed_hz, p.load_n,
                         p.eccentricity_ratio, p.attitude_angle_deg, p.sommerfeld_number,
                         p.max_pressure_pa, p.friction_torque_nm, p.stiffness(0, 0),
                         p.stiffness(0, 1), p.stiffness(1, 0), p.stiffness(1, 1), p.damping(0, 0),
                         p.damping(0, 1), p.damping(1, 0), p.damping(1, 1));
    }
  }
  const std::string body = fmt::format(R"(set datafile separator ','
set multiplot layout 1,2 title {}
set key top left
set grid
set xlabel 'speed [Hz]'
set ylabel 'stiffness [N/m]'
set title 'stiffness coefficients'
plot 'bearing.csv' u 1:8 w lp t 'k_{{yy}}', '' u 1:9 w lp t 'k_{{yz}}', '' u 1:10 w lp t 'k_{{zy}}', '' u 1:11 w lp t 'k_{{zz}}'
set ylabel 'damping [N s/m]'
set title 'damping coefficients'
plot 'bearing.csv' u 1:12 w lp t 'c_{{yy}}', '' u 1:13 w lp t 'c_{{yz}}', '' u 1:14 w lp t 'c_{{zy}}', '' u 1:15 w lp t 'c_{{zz}}'
unset multiplot
)", gnuplot_quote(title));
  render_plot(context.out(), "bearing_coefficients", body, 1400, 600);
}

// Column of a film's pressure field at angle t, linear between the field's columns phi
// (increasing over one period; on the gap grid they crowd where the film is thinnest, so the
// picture resamples them onto the uniform angles that `with image` needs).
Eigen::VectorXd pressure_column_at(const Eigen::MatrixXd& p, const Eigen::VectorXd& phi,
                                   double t) {
  const double period = 2.0 * std::numbers::pi;
  const long n = phi.size();
  t = phi[0] + std::fmod(std::fmod(t - phi[0], period) + period, period);
  const long hi = std::upper_bound(phi.data(), phi.data() + n, t) - phi.data();  // 1..n
  const long lo = hi - 1;
  const double right = hi < n ? phi[hi] : phi[0] + period;
  const double w = (t - phi[lo]) / (right - phi[lo]);
  return (1.0 - w) * p.row(lo).transpose() + w * p.row(hi % n).transpose();
}

// Pressure field of the Reynolds film at the equilibrium of one speed (heat map over phi x x,
// supply zones outlined, cavitated nodes dotted at their own angles).
void write_pressure_field(const CommandContext& context, const FilmModel& film,
                          const BearingPoint& point, const std::string& title) {
  const FilmSpec& spec = film.spec();
  auto ws = film.make_workspace();
  FilmKinematics k;
  k.eccentricity = point.eccentricity;
  k.omega_inner = 2.0 * std::numbers::pi * point.speed_hz;
  film.compute(k, *ws);
  const Eigen::MatrixXd& p = reynolds_pressure(*ws);
  const Eigen::VectorXd& field_phi = reynolds_field_phi(*ws);
  const Eigen::VectorXd phi = reynolds_phi_nodes(spec), x = reynolds_x_nodes(spec);
  const auto degrees_in_period = [](double a) {
    const double d = std::fmod(a * 180.0 / std::numbers::pi, 360.0);
    return d < 0 ? d + 360.0 : d;
  };
  {
    std::ofstream field(context.out() / "pressure_field.dat");
    std::ofstream cavitated(context.out() / "pressure_cavitated.dat");
    field << "# phi [deg]  x [mm]  p [bar] (absolute)\n";
    for (int j = 0; j <= phi.size(); ++j) {  // repeat the first column to close the period
      const Eigen::VectorXd column = pressure_column_at(p, field_phi, phi[j % phi.size()]);
      const double phi_deg = (j == phi.size() ? 360.0 : phi[j] * 180.0 / std::numbers::pi);
      for (int i = 0; i < x.size(); ++i)
        field << phi_deg << " " << x[i] * 1e3 << " " << column[i] * 1e-5 << "\n";
      field << "\n";
    }
    for (int j = 0; j < field_phi.size(); ++j)
      for (int i = 0; i < x.size(); ++i)
        if (p(j, i) <= spec.cavitation_pressure * (1 + 1e-12) + 1e-9)
          cavitated << degrees_in_period(field_phi[j]) << " " << x[i] * 1e3 << "\n";
    cavitated << "# nodes at the cavitation pressure\n";
  }
  std::string zones;
  // Each zone drawn twice, shifted by a period, so that one crossing phi = 0 shows whole.
  for (const SupplyZoneSpec& z : spec.supply)
    for (const double shift : {0.0, 360.0})
      zones += fmt::format(
          "set object rect from {},{} to {},{} front clip fs empty border lc rgb 'white' lw 2\n",
          z.phi_from * 180 / std::numbers::pi + shift, z.x_from * 1e3,
          z.phi_to * 180 / std::numbers::pi + shift, z.x_to * 1e3);
  const std::string body = fmt::format(R"(set title {}
set xlabel 'film angle {{/Symbol f}} [deg] (from +y toward +z)'
set ylabel 'axial position x [mm]'
set cblabel 'pressure [bar, absolute]'
set view map
set xrange [0:360]
set xtics 45
{}
set key below
{}plot 'pressure_field.dat' u 1:2:3 w image t '', 'pressure_cavitated.dat' u 1:2 w p pt 7 ps 0.4 lc rgb 'black' t 'cavitated (p = p_{{cav}})'
)", gnuplot_quote(title), kPalette, zones);
  render_plot(context.out(), "pressure_field", body, 1100, 500);
}

int run_bearing(const BearingOptions& o) {
  const CommandContext context(o.common);
  const Case c = case_of(context.read_case());
  BearingRequest request{o.bearing, o.film, parse_number_list("--speeds", o.speeds), o.load};
  for (double s : request.speeds_hz)
    if (!(s > 0)) throw InputError(fmt::format("--speeds = '{}'; expected speeds > 0 Hz", o.speeds));
  const BearingSweep sweep = bearing(c, request);
  const BearingAnalysisResult& result = sweep.data().result;
  for (const BearingPoint& p : result.points)
    if (p.status != BearingPointStatus::kConverged)
      context.warn(fmt::format("whirl: at {} Hz: {}", p.speed_hz, p.message));
  if (!o.common.json) {
    fmt::print("{:>10} {:>8} {:>9} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "speed[Hz]", "eps",
               "att[deg]", "S", "kyy[N/m]", "kzz[N/m]", "cyy[Ns/m]", "czz[Ns/m]");
    for (const BearingPoint& p : result.points)
      if (p.status == BearingPointStatus::kConverged)
        fmt::print("{:>10.5g} {:>8.4f} {:>9.3f} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g}\n",
                   p.speed_hz, p.eccentricity_ratio, p.attitude_angle_deg, p.sommerfeld_number,
                   p.stiffness(0, 0), p.stiffness(1, 1), p.damping(0, 0), p.damping(1, 1));
  }
  if (context.has_out()) {
    const std::string title =
        fmt::format("{}: film of bearing {}, load {} N", c.name(), sweep.film_name(), o.load);
    write_coefficients(context, result, title);
    if (sweep.data().spec.model == FilmModelKind::kReynolds) {
      const BearingPoint* chosen = nullptr;
      const double target = o.field_speed > 0 ? o.field_speed
                                              : request.speeds_hz[request.speeds_hz.size() / 2];
      for (const BearingPoint& p : result.points)
        if (p.status == BearingPointStatus::kConverged &&
            (!chosen || std::abs(p.speed_hz - target) < std::abs(chosen->speed_hz - target)))
          chosen = &p;
      if (chosen)
        write_pressure_field(context, *sweep.data().film, *chosen,
                             fmt::format("{}: pressure at {:.5g} Hz, eccentricity ratio {:.3f}",
                                         c.name(), chosen->speed_hz, chosen->eccentricity_ratio));
    } else {
      context.say("whirl: pressure-field plot only for model = reynolds");
    }
  }
  context.finish("bearing", nlohmann::json::parse(sweep.to_json()));
  return result.all_converged() ? kSuccess : kNumericalFailure;
}

}  // namespace

void add_bearing_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "bearing", "static equilibrium and stiffness/damping coefficients of one film per speed");
  auto o = std::make_shared<BearingOptions>();
  add_common_options(*command, o->common);
  command->add_option("--bearing", o->bearing, "bearing name (default: the first film bearing)");
  command->add_option("--film", o->film, "film of a floating ring: inner (default) or outer; not for a journal bearing");
  command->add_option("--speeds", o->speeds, "journal speeds in Hz: a,b,c or FROM:TO:COUNT")
      ->required();
  command->add_option("--load", o->load, "static load on the journal, N (along gravity)")
      ->required();
  command->add_option("--field-speed", o->field_speed,
                      "speed (Hz) of the pressure-field plot (default: the middle speed)");
  command->callback([&action, o] { action = [o] { return run_bearing(*o); }; });
}

}  // namespace whirl::cli
