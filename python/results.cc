// The result classes of the Python module: numbers as float64 numpy arrays, to_json() the
// CLI's JSON document.
#include <whirl/whirl.h>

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
      .def_readonly("refined", &CrossingPoint::refined, "False: the bisection stopped early.");
  py::class_<CampbellDiagram>(m, "Campbell", "A Campbell diagram and damping map (whirl.campbell).")
      .def_property_readonly("speeds_hz", [](const CampbellDiagram& d) { return array(d.speeds_hz()); },
                             "The running speeds, Hz (float64).")
      .def_property_readonly("modes", &CampbellDiagram::modes, "The tracked modes.")
      .def_property_readonly("onset", &CampbellDiagram::onset, "The onset of instability, or None.")
      .def_property_readonly("onset_below_range", &CampbellDiagram::onset_below_range,
                             "Unstable already at the first speed.")
      .def_property_readonly("crossings", &CampbellDiagram::crossings, "Every crossing, by speed.")
      .def_property_readonly("failures", &CampbellDiagram::failures, "A message per failed speed.")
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
      .def_readonly("status", &Verification::status, "'agree', 'disagree', 'runup_interrupted', ...")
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

}  // namespace

void bind_results(py::module_& m) {
  bind_case_and_campbell(m);
  bind_bearing_and_modes(m);
  bind_runup_and_verify(m);
}

}  // namespace whirl::python
