// The result classes of the Python module: numbers as float64 numpy arrays, to_json() the
// CLI's JSON document.
#include <whirl/whirl.h>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"

namespace py = pybind11;

namespace whirl::python {
namespace {

py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

void bind_case_and_campbell(py::module_& m) {
  py::class_<Case>(m, "Case", "A case read and validated by load_case(); its model is built on first use.")
      .def_property_readonly("name", &Case::name, "The case's [case].name.")
      .def_property_readonly("file", &Case::file, "The file it was read from.")
      .def_property_readonly("notes", &Case::notes, "What the reader noted without refusing.")
      .def("__repr__", [](const Case& c) { return "<whirl.Case '" + c.name() + "' from " + c.file() + ">"; });
  py::class_<ModeCurve>(m, "Mode", "One tracked mode across the sweep; NaN where it is absent.")
      .def_readonly("id", &ModeCurve::id, "The mode's tracking id.")
      .def_readonly("label", &ModeCurve::label, "Its prevailing label ('conical', ...; 'none').")
      .def_property_readonly("frequency_hz", [](const ModeCurve& c) { return array(c.frequency_hz); }, "Hz, per speed.")
      .def_property_readonly("real_part", [](const ModeCurve& c) { return array(c.real_part); }, "1/s, per speed.")
      .def_property_readonly("damping_ratio", [](const ModeCurve& c) { return array(c.damping_ratio); },
                             "-Re/|lambda| per speed (negative: unstable).")
      .def_property_readonly("log_decrement", [](const ModeCurve& c) { return array(c.log_decrement); },
                             "Per speed (+-inf: overdamped; NaN: absent).")
      .def_readonly("whirl", &ModeCurve::whirl, "'forward', 'backward', 'mixed' or 'none' per speed.")
      .def_readonly("labels", &ModeCurve::labels, "The label per speed.");
  py::class_<CrossingPoint>(m, "Crossing", "A mode's damping crossing zero (the onset: to 'unstable').")
      .def_readonly("speed_hz", &CrossingPoint::speed_hz, "Running speed, Hz.")
      .def_readonly("frequency_hz", &CrossingPoint::frequency_hz, "The mode's frequency there, Hz.")
      .def_readonly("mode_id", &CrossingPoint::mode_id, "The crossing mode's id.")
      .def_readonly("label", &CrossingPoint::label, "The crossing mode's label.")
      .def_readonly("to", &CrossingPoint::to, "'unstable' or 'stable'.")
      .def_readonly("refined", &CrossingPoint::refined, "False: the bisection stopped early.")
      .def_readonly("refined_on", &CrossingPoint::refined_on,
                    "'mode' (the tracked mode's damping) or 'spectral_abscissa' (the largest Re).");
  py::class_<CampbellDiagram>(m, "Campbell", "A Campbell diagram and damping map (whirl.campbell).")
      .def_property_readonly("speeds_hz", [](const CampbellDiagram& d) { return array(d.speeds_hz()); },
                             "The running speeds, Hz (float64).")
      .def_property_readonly("modes", &CampbellDiagram::modes, "The tracked modes.")
      .def_property_readonly("onset", &CampbellDiagram::onset, "The onset of instability, or None.")
      .def_property_readonly("onset_below_range", &CampbellDiagram::onset_below_range,
                             "Unstable already at the first speed.")
      .def_property_readonly("crossings", &CampbellDiagram::crossings, "Every crossing, by speed.")
      .def_property_readonly("failures", &CampbellDiagram::failures, "A message per failed speed.")
      .def_property_readonly("near_contact", &CampbellDiagram::near_contact,
                             "'speed S Hz: <film>' per film at the contact limit (a warning).")
      .def_property_readonly("ok", &CampbellDiagram::ok, "Every speed solved, every crossing refined.")
      .def("to_json", &CampbellDiagram::to_json, py::arg("indent") = 2, "The JSON of `whirl campbell --json`.");
}

void bind_bearing_and_modes(py::module_& m) {
  py::class_<BearingPointValue>(m, "BearingPoint", "A film's equilibrium and coefficients at one speed.")
      .def_readonly("speed_hz", &BearingPointValue::speed_hz, "Journal speed, Hz.")
      .def_readonly("load_n", &BearingPointValue::load_n, "Static load, N.")
      .def_readonly("status", &BearingPointValue::status, "'converged', 'eccentricity_limit' or 'not_converged'.")
      .def_readonly("message", &BearingPointValue::message, "Why it failed ('' converged).")
      .def_readonly("eccentricity_ratio", &BearingPointValue::eccentricity_ratio, "e / c.")
      .def_readonly("attitude_angle_deg", &BearingPointValue::attitude_angle_deg, "From the load, degrees.")
      .def_readonly("sommerfeld_number", &BearingPointValue::sommerfeld_number, "(eta N L D / W)(R/c)^2.")
      .def_readonly("max_pressure_pa", &BearingPointValue::max_pressure_pa, "Absolute, Pa.")
      .def_readonly("friction_torque_nm", &BearingPointValue::friction_torque_nm, "About +x, N m.")
      .def_property_readonly("stiffness", [](const BearingPointValue& p) {
        return py::array_t<double>({2, 2}, p.stiffness.data()); }, "[[kyy, kyz], [kzy, kzz]], N/m.")
      .def_property_readonly("damping", [](const BearingPointValue& p) {
        return py::array_t<double>({2, 2}, p.damping.data()); }, "[[cyy, cyz], [czy, czz]], N s/m.");
  py::class_<BearingSweep>(m, "Bearing", "One film's equilibria and coefficients (whirl.bearing).")
      .def_property_readonly("film", &BearingSweep::film_name, "'BEARING' or 'BEARING.inner|outer'.")
      .def_property_readonly("points", &BearingSweep::points, "One BearingPoint per speed.")
      .def_property_readonly("all_converged", &BearingSweep::all_converged, "Every speed converged.")
      .def("to_json", &BearingSweep::to_json, py::arg("indent") = 2, "The JSON of `whirl bearing --json`.");
  py::class_<ModeValue>(m, "ModeValue", "One eigenvalue at one speed.")
      .def_readonly("frequency_hz", &ModeValue::frequency_hz, "Hz.")
      .def_readonly("real_part", &ModeValue::real_part, "1/s.")
      .def_readonly("damping_ratio", &ModeValue::damping_ratio, "-Re/|lambda|.")
      .def_readonly("log_decrement", &ModeValue::log_decrement, "+-inf: overdamped.")
      .def_readonly("whirl", &ModeValue::whirl, "'forward', 'backward', 'mixed' or 'none'.")
      .def_readonly("label", &ModeValue::label, "'conical', ... or 'none'.");
  py::class_<ModesAtSpeed>(m, "Modes", "The eigenvalues at one speed (whirl.modes).")
      .def_readonly("speed_hz", &ModesAtSpeed::speed_hz, "Running speed, Hz.")
      .def_readonly("modes", &ModesAtSpeed::modes, "The lowest modes by frequency.")
      .def_readonly("stable", &ModesAtSpeed::stable, "No mode with Re > 0.")
      .def_readonly("ok", &ModesAtSpeed::ok, "The eigen-solution converged.")
      .def_readonly("message", &ModesAtSpeed::message, "Why not ('' ok).")
      .def_readonly("near_contact", &ModesAtSpeed::near_contact,
                    "A line per film at the contact limit (the verdict is outside the film's validity).")
      .def("to_json", &ModesAtSpeed::to_json, py::arg("indent") = 2, "The JSON of `whirl modes --json`.");
}

void bind_runup_and_verify(py::module_& m) {
  py::class_<WhirlEventValue>(m, "WhirlEvent", "A whirl event found in the run-up's spectrogram.")
      .def_readonly("kind", &WhirlEventValue::kind, "'onset', 'frequency_change' or 'vanish'.")
      .def_readonly("speed_hz", &WhirlEventValue::speed_hz, "Shaft speed, Hz.")
      .def_readonly("time_s", &WhirlEventValue::time_s, "Time, s.")
      .def_readonly("frequency_hz", &WhirlEventValue::frequency_hz, "Whirl frequency, Hz.")
      .def_readonly("amplitude", &WhirlEventValue::amplitude, "Spectral amplitude.")
      .def_readonly("channel", &WhirlEventValue::channel, "The channel analysed.");
  py::class_<RunupRecord>(m, "Runup", "A run-up's recording, spectrogram events and status (whirl.runup).")
      .def_property_readonly("status", &RunupRecord::status,
                             "'completed', 'interrupted', 'film_closed' or 'solver_failure'.")
      .def_property_readonly("message", &RunupRecord::message, "What happened, where ('' completed).")
      .def_property_readonly("end_time_s", &RunupRecord::end_time_s, "The last time reached, s.")
      .def_property_readonly("time_s", [](const RunupRecord& r) { return array(r.column("time")); }, "Sample times, s.")
      .def_property_readonly("speed_hz", [](const RunupRecord& r) { return array(r.column("speed")); },
                             "Shaft speed per sample, Hz.")
      .def_property_readonly("channels", [](const RunupRecord& r) {
        py::dict channels;
        for (const std::string& name : r.channel_names()) channels[py::str(name)] = array(r.column(name));
        return channels; }, "{channel name: samples}, e.g. 'journal_left.y' (m), 'left.eps'.")
      .def_property_readonly("units", [](const RunupRecord& r) {
        py::dict units;
        const auto names = r.channel_names(), u = r.channel_units();
        for (std::size_t i = 0; i < names.size(); ++i) units[py::str(names[i])] = u[i];
        return units; }, "{channel name: unit}.")
      .def_property_readonly("events", &RunupRecord::events, "Every whirl event.")
      .def_property_readonly("onsets", &RunupRecord::onsets, "The whirl onsets.")
      .def("to_json", &RunupRecord::to_json, py::arg("indent") = 2, "The JSON of `whirl runup --json`.");
  py::class_<Verification>(m, "Verification", "Linear onset against run-up onset (whirl.verify).")
      .def_readonly("status", &Verification::status, "'agree', 'disagree', 'inconclusive', 'runup_interrupted', ...")
      .def_readonly("message", &Verification::message, "Why inconclusive or what failed; '' when they agree.")
      .def_readonly("agree", &Verification::agree, "Both onsets within the tolerance, or neither found.")
      .def_readonly("linear_onset_speed_hz", &Verification::linear_onset_speed_hz, "Hz or None.")
      .def_readonly("runup_onset_speed_hz", &Verification::runup_onset_speed_hz,
                    "Where the run-up's whirl passes the detection threshold, Hz or None.")
      .def_readonly("runup_growth_onset_speed_hz", &Verification::runup_growth_onset_speed_hz,
                    "Where the run-up's measured growth rate crosses zero (lag-free), Hz or None.")
      .def_property_readonly(
          "growth_rates",
          [](const Verification& v) {
            py::list rows;
            for (const GrowthRateValue& g : v.growth_rates)
              rows.append(py::dict(py::arg("speed_hz") = g.speed_hz, py::arg("measured_per_s") = g.measured_per_s,
                                   py::arg("linear_per_s") = g.linear_per_s));
            return rows;
          },
          "Measured growth rates d ln A/dt against Re lambda: a list of dicts speed_hz, measured_per_s, linear_per_s.")
      .def_readonly("linear_frequency_hz", &Verification::linear_frequency_hz, "Hz or None.")
      .def_readonly("runup_frequency_hz", &Verification::runup_frequency_hz, "Hz or None.")
      .def_readonly("relative_difference", &Verification::relative_difference, "|runup - linear| / linear of the onset [verify].onset compares, or None.")
      .def_readonly("tolerance", &Verification::tolerance, "[verify].tolerance.")
      .def_readonly("linear_growth_efolds", &Verification::linear_growth_efolds,
                    "e-folds of growth the linear analysis predicts over the run-up, or None.")
      .def_readonly("campbell", &Verification::campbell, "The Campbell sweep.")
      .def_readonly("runup", &Verification::runup, "The run-up.")
      .def("to_json", &Verification::to_json, "The JSON of `whirl verify --json`.");
  py::class_<ScreenDesignValue>(m, "ScreenDesign", "One screened design.")
      .def_readonly("overrides", &ScreenDesignValue::overrides, "Its 'KEY=VALUE' overrides.")
      .def_readonly("status", &ScreenDesignValue::status, "'ok', 'failed' or 'invalid'.")
      .def_readonly("message", &ScreenDesignValue::message, "Why it failed.")
      .def_readonly("stable", &ScreenDesignValue::stable, "No onset in the speed range.")
      .def_readonly("onset_speed_hz", &ScreenDesignValue::onset_speed_hz, "Hz or None.")
      .def_readonly("min_damping_ratio", &ScreenDesignValue::min_damping_ratio, "Over modes and speeds, or None.")
      .def_readonly("min_damping_speed_hz", &ScreenDesignValue::min_damping_speed_hz, "Hz or None.");
  py::class_<ScreenReport>(m, "Screen", "Screened designs (whirl.screen).")
      .def_readonly("designs", &ScreenReport::designs, "In the order given.")
      .def_readonly("ranking", &ScreenReport::ranking, "Design indices, best first.")
      .def("to_json", &ScreenReport::to_json, "designs with the CLI's design keys, and the ranking.");
}

py::array_t<std::complex<double>> complex_array(const std::vector<std::complex<double>>& v) {
  return py::array_t<std::complex<double>>(v.size(), v.data());
}

void bind_cycles(py::module_& m) {
  py::class_<CycleValue>(m, "Cycle", "A whirl limit cycle at one speed; its numbers are None unless converged.")
      .def_readonly("speed_hz", &CycleValue::speed_hz, "Shaft speed, Hz.")
      .def_readonly("status", &CycleValue::status, "'converged', 'none' (the equilibrium), 'failed' or 'quasi-periodic'.")
      .def_readonly("message", &CycleValue::message, "Why not converged ('' converged).")
      .def_readonly("period_s", &CycleValue::period_s, "The cycle's period, s, or None.")
      .def_readonly("whirl_frequency_hz", &CycleValue::whirl_frequency_hz, "1 / period, Hz, or None.")
      .def_readonly("max_eps", &CycleValue::max_eps, "{film: largest eccentricity ratio over the cycle}.")
      .def_property_readonly("floquet_multipliers", [](const CycleValue& c) { return complex_array(c.floquet_multipliers); },
                             "The non-trivial Floquet multipliers (complex128), largest |mu| first.")
      .def_property_readonly("floquet_exponents_per_s", [](const CycleValue& c) { return array(c.floquet_exponents_per_s); },
                             "ln|mu| / period of each, 1/s (float64).")
      .def_readonly("trivial_multiplier", &CycleValue::trivial_multiplier, "The multiplier ~1 along the orbit, or None.")
      .def_readonly("trivial_multiplier_distance", &CycleValue::trivial_multiplier_distance,
                    "Its distance from 1 (a check of the shooting), or None.")
      .def_readonly("stable", &CycleValue::stable, "Every non-trivial |mu| < 1, or None.")
      .def_readonly("newton_iterations", &CycleValue::newton_iterations, "Of the shooting, or None.")
      .def_readonly("flow_direction_error", &CycleValue::flow_direction_error,
                    "How far the flow direction is from the monodromy's trivial eigenvector, or None.")
      .def_property_readonly("frequencies_hz", [](const CycleValue& c) { return array(c.frequencies_hz); },
                             "A quasi-periodic motion's frequencies, Hz (float64; empty otherwise).");
  py::class_<HopfValue>(m, "Hopf", "The Hopf point at a linear onset and the cycle branch from it.")
      .def_readonly("speed_hz", &HopfValue::speed_hz, "The linear onset (Campbell crossing), Hz.")
      .def_readonly("frequency_hz", &HopfValue::frequency_hz, "The critical mode's frequency there, Hz.")
      .def_readonly("type", &HopfValue::type, "'subcritical', 'supercritical' or 'undetermined'.")
      .def_readonly("fold_speed_hz", &HopfValue::fold_speed_hz, "A subcritical branch's turning point, Hz, or None.")
      .def_readonly("branch_speed_hz", &HopfValue::branch_speed_hz,
                    "Where the branch starts, extrapolated from its smallest orbits, Hz, or None.")
      .def_readonly("branch", &HopfValue::branch, "The branch's cycles by increasing amplitude.")
      .def_readonly("message", &HopfValue::message, "Why the branch ended.");
  py::class_<CycleAnalysis>(m, "Cycles", "Whirl limit cycles without unbalance and the Hopf branches (whirl.cycles).")
      .def_property_readonly("cycles", &CycleAnalysis::cycles, "One Cycle per requested speed.")
      .def_property_readonly("hopf", &CycleAnalysis::hopf, "One Hopf per linear onset in the range.")
      .def_property_readonly("equilibrium_stable", &CycleAnalysis::equilibrium_stable,
                             "Per requested speed: the equilibrium is stable (None where its analysis failed).")
      .def_property_readonly("equilibrium_eps", &CycleAnalysis::equilibrium_eps,
                             "Per requested speed: {film: the equilibrium's eccentricity ratio} ({} where it failed).")
      .def_property_readonly("interrupted", &CycleAnalysis::interrupted, "Ended early by a stop (Ctrl-C).")
      .def_property_readonly("ok", &CycleAnalysis::ok, "No cycle failed, the linear sweep solved every speed.")
      .def("to_json", &CycleAnalysis::to_json, py::arg("indent") = 2, "The JSON of `whirl cycles --json`.");
}

}  // namespace

void bind_results(py::module_& m) {
  bind_case_and_campbell(m);
  bind_bearing_and_modes(m);
  bind_runup_and_verify(m);
  bind_cycles(m);
}

}  // namespace whirl::python
