"""The module's behaviour beyond the CLI's numbers: overrides, errors, the GIL, Ctrl-C."""
import os
import signal
import threading
import time

import pytest

from conftest import case_path

LAVAL = case_path("laval_circular.toml")


def test_version_and_docstrings(whirl):
    assert whirl.version().count(".") == 2
    for name in ("load_case", "campbell", "bearing", "modes", "runup", "verify", "version"):
        assert getattr(whirl, name).__doc__.strip(), name
    assert issubclass(whirl.InputError, ValueError)
    assert issubclass(whirl.NumericalError, RuntimeError)


def test_python_values_equal_set_strings(whirl):
    typed = whirl.load_case(LAVAL, overrides={"bearings.0.film.grid": [24, 8], "runup.duration": 1,
                                              "bearings.0.film.phi_grid": "uniform"})
    texts = whirl.load_case(LAVAL, overrides=["bearings.0.film.grid=[24,8]", "runup.duration=1",
                                              "bearings.0.film.phi_grid='uniform'"])
    speeds = [200, 300]
    assert whirl.campbell(typed, speeds).to_json() == whirl.campbell(texts, speeds).to_json()
    assert whirl.load_case(LAVAL, {"case.name": "renamed"}).name == "renamed"


def test_bad_case_names_file_line_column(whirl, tmp_path):
    text = open(LAVAL).read().replace("duration = 4.2", "duration = -4.2")
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    line = text.splitlines().index("duration = -4.2") + 1
    with pytest.raises(whirl.InputError, match=f"{bad}:{line}:") as error:
        whirl.load_case(str(bad))
    assert isinstance(error.value, ValueError)


def test_bad_arguments_are_input_errors(whirl):
    with pytest.raises(whirl.InputError, match="runup.duration"):
        whirl.load_case(LAVAL, overrides={"runup.duration": "soon"})
    case = whirl.load_case(LAVAL)
    with pytest.raises(whirl.InputError, match="increasing"):
        whirl.campbell(case, speeds_hz=[300, 200])
    with pytest.raises(whirl.InputError, match="speed_hz"):
        whirl.modes(case, -1.0)
    with pytest.raises(whirl.InputError, match="nonesuch"):
        whirl.bearing(case, [100], 10.0, bearing="nonesuch")


def test_long_calls_release_the_gil(whirl):
    case = whirl.load_case(LAVAL)  # its 100 speeds
    done = threading.Event()
    worker = threading.Thread(target=lambda: (whirl.campbell(case), done.set()))
    ticks = 0
    start = time.monotonic()
    worker.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    elapsed = time.monotonic() - start
    worker.join()
    # Holding the GIL, the sweep would stop this loop for all of its time (a tick or two).
    assert elapsed > 0.1
    assert ticks > 0.2 * elapsed / 0.001


def test_ctrl_c_stops_a_runup_keeping_what_was_computed(whirl):
    case = whirl.load_case(LAVAL)  # 4.2 s simulated: far longer than the timer
    timer = threading.Timer(1.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt) as stop:
        whirl.runup(case)
    timer.join()
    partial = stop.value.result
    assert partial.status == "interrupted"
    assert 0 < partial.end_time_s < 4.2
    assert len(partial.time_s) > 1 and partial.time_s[-1] == pytest.approx(partial.end_time_s, abs=1e-4)


def test_screen_equals_campbell_per_design(whirl):
    case = whirl.load_case(LAVAL, overrides={"campbell.speeds": [150, 200, 250, 300, 350, 400]})
    designs = [{"bearings.0.film.profile": {"lobes": 3, "amplitude": a}} for a in (0.0, 0.2)]
    report = whirl.screen(case, designs + [{"bearings.0.film.grid": [1, 1]}], threads=2)
    assert [d.status for d in report.designs] == ["ok", "ok", "invalid"]
    for design, overrides in zip(report.designs, designs):
        alone = whirl.campbell(whirl.load_case(LAVAL, overrides={**overrides, "campbell.speeds": [150, 200, 250, 300, 350, 400]}))
        assert design.onset_speed_hz == (alone.onset.speed_hz if alone.onset else None)
    assert report.ranking[-1] == 2
