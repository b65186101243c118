// The Python module `whirl`: load_case, campbell, bearing, modes, runup, verify, screen and
// cycles on the C++ API, the GIL released while they compute; errors as whirl.InputError (a
// ValueError) and whirl.NumericalError (a RuntimeError); Ctrl-C ends a run-up or a cycles
// sweep with what it computed.
#include <whirl/whirl.h>

#include <pybind11/stl.h>

#include <atomic>
#include <optional>

#include "bindings.h"

namespace py = pybind11;

namespace whirl::python {
namespace {

// A long call's stop flag set by Ctrl-C: the progress callback takes the GIL and runs
// Python's signal handlers; a KeyboardInterrupt (or any error they raise) stops the run, and
// after it interrupted() raises KeyboardInterrupt carrying the partial result in .result.
class SignalStop {
 public:
  void attach(RunupRequest& request) {
    request.stop = &stop_;
    request.progress_interval_s = 2e-3;  // simulated s: a Ctrl-C ends the run within ms
    request.progress = [this](const RunupProgressInfo&) { check_signals(); };
  }
  void attach(CyclesRequest& request) {  // checked before each cycle and branch orbit
    request.stop = &stop_;
    request.progress = [this](const CyclesProgressInfo&) { check_signals(); };
  }
  bool interrupted() const { return stop_.load(); }
  [[noreturn]] static void raise(const std::string& what, py::object partial) {
    py::object error = py::module_::import("builtins").attr("KeyboardInterrupt")(what);
    error.attr("result") = std::move(partial);
    PyErr_SetObject(PyExc_KeyboardInterrupt, error.ptr());
    throw py::error_already_set();
  }

 private:
  void check_signals() {
    const py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      stop_.store(true);
    }
  }
  std::atomic<bool> stop_{false};
};

std::vector<double> speed_list(const py::handle& speeds) {
  if (speeds.is_none()) return {};
  return speeds.cast<std::vector<double>>();
}

RunupRecord run_runup(const Case& c, const std::optional<std::string>& output_dir, int threads) {
  SignalStop stop;
  RunupRequest request;
  if (output_dir) request.output_dir = *output_dir;
  request.threads = threads;
  stop.attach(request);
  std::optional<RunupRecord> record;
  {
    const py::gil_scoped_release release;
    record.emplace(runup(c, request));
  }
  if (stop.interrupted())
    SignalStop::raise("run-up interrupted at t = " + std::to_string(record->end_time_s()) +
                          " s; the partial run is in .result", py::cast(*record));
  return *record;
}

Verification run_verify(const Case& c, const py::handle& speeds, int threads) {
  SignalStop stop;
  VerifyRequest request;
  request.campbell.speeds_hz = speed_list(speeds);
  request.campbell.threads = threads;
  request.runup.threads = threads;
  stop.attach(request.runup);
  std::optional<Verification> v;
  {
    const py::gil_scoped_release release;
    v.emplace(verify(c, request));
  }
  if (stop.interrupted()) SignalStop::raise("verify interrupted in the run-up; the partial result is in .result", py::cast(*v));
  return *v;
}

CycleAnalysis run_cycles(const Case& c, const py::handle& speeds, int threads) {
  SignalStop stop;
  CyclesRequest request;
  request.speeds_hz = speed_list(speeds);
  request.threads = threads;
  stop.attach(request);
  std::optional<CycleAnalysis> analysis;
  {
    const py::gil_scoped_release release;
    analysis.emplace(cycles(c, request));
  }
  if (stop.interrupted()) SignalStop::raise("cycles interrupted; the partial result is in .result", py::cast(*analysis));
  return *analysis;
}

}  // namespace
}  // namespace whirl::python

PYBIND11_MODULE(whirl, m) {
  using namespace whirl;
  using namespace whirl::python;
  m.doc() = "whirl: linear stability, Campbell diagrams and run-ups of rotors in hydrodynamic "
            "journal bearings. Results carry numpy arrays and to_json() gives the CLI's JSON.";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  m.attr("InputError").attr("__doc__") =
      "Bad input: case file, override or argument; the message names file:line:col, key, value and expectation.";
  m.attr("NumericalError").attr("__doc__") = "Numerical trouble: what failed and where (speed, time).";
  bind_results(m);

  m.def("version", &whirl::version, "The version of whirl, e.g. '0.1.0'.");
  m.def("load_case",
        [](const std::string& path, const py::handle& overrides) {
          const std::vector<std::string> texts = override_texts(overrides);
          const py::gil_scoped_release release;
          return load_case(path, texts);
        },
        py::arg("path"), py::arg("overrides") = py::none(),
        "Reads and validates a case file (TOML).\n\n"
        "overrides: {key: value} with dotted keys ('runup.duration', 'bearings.0.film.grid');\n"
        "values are Python values (bool, int, float, str, list, dict) or strings read like the\n"
        "CLI's --set ('80 um', '[48,12]'). Raises InputError listing every problem.");
  m.def("campbell",
        [](const Case& c, const py::handle& speeds_hz, int threads) {
          CampbellRequest request;
          request.speeds_hz = speed_list(speeds_hz);
          request.threads = threads;
          const py::gil_scoped_release release;
          return campbell(c, request);
        },
        py::arg("case"), py::arg("speeds_hz") = py::none(), py::arg("threads") = 1,
        "Campbell diagram and damping map over speeds_hz (increasing, > 0; None: the case's\n"
        "[campbell].speeds) on `threads` worker threads, with the onset of instability.");
  m.def("bearing",
        [](const Case& c, const py::handle& speeds_hz, double load_n, const std::string& bearing_name,
           const std::string& film) {
          const BearingRequest request{bearing_name, film, speed_list(speeds_hz), load_n};
          const py::gil_scoped_release release;
          return bearing(c, request);
        },
        py::arg("case"), py::arg("speeds_hz"), py::arg("load_n"), py::arg("bearing") = "",
        py::arg("film") = "",
        "Static equilibrium and the stiffness and damping coefficients of one film per speed\n"
        "under load_n along gravity (bearing: its name, default the first fluid-film one;\n"
        "film: 'inner' (the default) or 'outer' of a floating ring; none on a journal bearing).");
  m.def("modes",
        [](const Case& c, double speed_hz) {
          const py::gil_scoped_release release;
          return modes(c, speed_hz);
        },
        py::arg("case"), py::arg("speed_hz"), "Eigenvalues of the linearized system at one speed.");
  m.def("screen",
        [](const Case& c, const py::list& designs, int threads) {
          ScreenRequest request;
          for (const py::handle& d : designs) request.designs.push_back(override_texts(d));
          request.threads = threads;
          const py::gil_scoped_release release;
          return screen(c, request);
        },
        py::arg("case"), py::arg("designs"), py::arg("threads") = 1,
        "Screens designs, each overrides on the case ({key: value} or 'KEY=VALUE' strings), by\n"
        "the Campbell sweep of the case's speeds; .designs in order, .ranking best first.");
  m.def("runup", &run_runup, py::arg("case"), py::arg("output_dir") = py::none(), py::arg("threads") = 1,
        "The nonlinear run-up of the case's [runup] from the equilibrium at its start speed, its\n"
        "spectrogram and whirl onsets (output_dir: stream runup.csv there; threads: the bearings\n"
        "evaluated concurrently, the same results). Ctrl-C stops it and\n"
        "raises KeyboardInterrupt whose .result holds what was computed.");
  m.def("verify", &run_verify, py::arg("case"), py::arg("speeds_hz") = py::none(), py::arg("threads") = 1,
        "Campbell sweep and run-up of the case, their onsets compared within [verify].tolerance.\n"
        "Ctrl-C during the run-up raises KeyboardInterrupt with the partial result in .result.");
  m.def("cycles", &run_cycles, py::arg("case"), py::arg("speeds_hz"), py::arg("threads") = 1,
        "Whirl limit cycles of the case without unbalance (gravity and static loads kept) at\n"
        "speeds_hz (increasing, > 0), found by shooting from the previous speed's cycle or a settle\n"
        "from rest, with their Floquet multipliers; and the Hopf branch from each linear onset\n"
        "(its type and fold). threads: of the equilibrium's Campbell sweep. .cycles per speed,\n"
        ".hopf per onset, .equilibrium_stable per speed. Ctrl-C stops after the current orbit and\n"
        "raises KeyboardInterrupt whose .result holds what was computed.");
}
