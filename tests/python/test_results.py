"""The Python results equal the CLI's JSON on the shipped cases (cheap speed lists, short
run-ups), as numpy arrays and through to_json()."""
import json
import math

import numpy as np
import pytest

from conftest import case_path, cli_json

# (case, speeds): a few speeds around each case's onset keep every sweep under a few seconds.
CAMPBELL_CASES = [
    ("laval_circular.toml", [100, 150, 200, 250, 300, 350, 400]),
    ("laval_3lobe.toml", [100, 200, 300, 400]),
    ("jeffcott_cross_coupled.toml", [10, 20, 40, 80]),
    ("two_disk_timoshenko_linear.toml", [10, 50, 100]),
    ("turbocharger_frb_circular.toml", [500, 1000]),
    ("turbocharger_frb_6lobe.toml", [500, 1000]),
]


def as_floats(values):
    return np.array([math.nan if v is None else v for v in values], dtype=np.float64)


@pytest.mark.parametrize("name,speeds", CAMPBELL_CASES)
def test_campbell_equals_cli(whirl, name, speeds):
    result = whirl.campbell(whirl.load_case(case_path(name)), speeds_hz=speeds)
    cli = cli_json("campbell", case_path(name), "--speeds", ",".join(map(str, speeds)))
    assert json.loads(result.to_json()) == cli
    assert result.speeds_hz.dtype == np.float64
    np.testing.assert_array_equal(result.speeds_hz, cli["speeds_hz"])
    assert len(result.modes) == len(cli["modes"])
    for mode, expected in zip(result.modes, cli["modes"]):
        assert mode.label == expected["label"]
        for key in ("frequency_hz", "real_part", "damping_ratio", "log_decrement"):
            mine, theirs = getattr(mode, key), as_floats(expected[key])
            # JSON has null where the number is not finite: absent (NaN), overdamped (inf).
            assert np.array_equal(~np.isfinite(mine), np.isnan(theirs)), key
            np.testing.assert_array_equal(mine[np.isfinite(mine)], theirs[~np.isnan(theirs)])
    if cli["onset"] is None:
        assert result.onset is None
    else:
        assert result.onset.speed_hz == cli["onset"]["speed_hz"]
        assert result.onset.frequency_hz == cli["onset"]["frequency_hz"]
        assert result.onset.label == cli["onset"]["label"]
        assert result.onset.refined_on == cli["onset"]["refined_on"]
    assert result.near_contact == cli["near_contact"]


def test_campbell_threads_and_case_speeds(whirl):
    case = whirl.load_case(case_path("laval_circular.toml"),
                           overrides={"campbell.speeds": {"from": 100, "to": 400, "count": 7}})
    one = whirl.campbell(case)
    two = whirl.campbell(case, threads=2)
    np.testing.assert_array_equal(one.speeds_hz, np.linspace(100, 400, 7))
    assert one.onset is not None and two.onset is not None
    # Threads change only the warm starts of the equilibria (docs/numerics.md).
    assert two.onset.speed_hz == pytest.approx(one.onset.speed_hz, rel=1e-6)


def test_bearing_equals_cli(whirl):
    case = whirl.load_case(case_path("laval_circular.toml"))
    result = whirl.bearing(case, [100, 400, 1600], 12.26)
    cli = cli_json("bearing", case_path("laval_circular.toml"), "--speeds", "100,400,1600", "--load", "12.26")
    assert json.loads(result.to_json()) == cli
    for point, expected in zip(result.points, cli["points"]):
        assert point.eccentricity_ratio == expected["eccentricity_ratio"]
        np.testing.assert_array_equal(point.stiffness, expected["stiffness"])
        np.testing.assert_array_equal(point.damping, expected["damping"])


def test_contact_limit_and_coarse_refinement(whirl):
    # 3000 kg on the rigid rotor's journal at 1 Hz runs at eps 0.998 (tests/cli, ContactLimitIsFlagged).
    heavy = whirl.load_case(case_path("rigid_rotor_short_bearing.toml"), overrides={"rotor.nodes.0.mass": 3000})
    assert len(whirl.modes(heavy, 1.0).near_contact) == 1
    flagged = whirl.campbell(heavy, speeds_hz=[1, 2])
    assert len(flagged.near_contact) == 2 and flagged.near_contact[0].startswith("speed 1 Hz: ")
    # A 6-speed grid over 50-600 Hz pairs no mode across the Laval onset's bracket.
    coarse = whirl.campbell(whirl.load_case(case_path("laval_circular.toml")), speeds_hz=[50, 160, 270, 380, 490, 600])
    assert coarse.onset.refined_on == "spectral_abscissa"
    assert coarse.onset.speed_hz == pytest.approx(207.18, rel=1e-4)


def test_modes_equals_cli(whirl):
    case = whirl.load_case(case_path("laval_circular.toml"))
    result = whirl.modes(case, 300.0)
    assert json.loads(result.to_json()) == cli_json("modes", case_path("laval_circular.toml"), "--speed", "300")


def without_timing(summary):
    summary = dict(summary)
    summary.pop("wall_time_s")
    return summary


def test_runup_equals_cli(whirl):
    case = whirl.load_case(case_path("laval_circular.toml"), overrides={"runup.duration": 0.3})
    result = whirl.runup(case)
    cli = cli_json("runup", case_path("laval_circular.toml"), "--set", "runup.duration=0.3")
    assert without_timing(json.loads(result.to_json())) == without_timing(cli)
    assert result.status == "completed" and result.end_time_s == pytest.approx(0.3)
    # 0.3 s at 10 kHz from t = 0; the speed holds 100 Hz until 2 s.
    assert result.time_s.dtype == np.float64 and len(result.time_s) == 3001
    np.testing.assert_allclose(result.time_s, np.linspace(0, 0.3, 3001), rtol=0, atol=1e-12)
    np.testing.assert_allclose(result.speed_hz, 100.0)
    assert "journal_left.y" in result.channels and len(result.channels["journal_left.y"]) == 3001
    assert result.units["journal_left.y"] == "m"
    assert [e.speed_hz for e in result.onsets] == [e["speed_hz"] for e in cli["onsets"]]


def test_verify_equals_cli(whirl):
    sets = {"runup.duration": 0.3, "campbell.speeds": {"from": 100, "to": 400, "count": 4}}
    result = whirl.verify(whirl.load_case(case_path("laval_circular.toml"), overrides=sets))
    cli = cli_json("verify", case_path("laval_circular.toml"), "--set", "runup.duration=0.3",
                   "--set", "campbell.speeds={from = 100, to = 400, count = 4}")
    mine = json.loads(result.to_json())
    mine["runup"], cli["runup"] = without_timing(mine["runup"]), without_timing(cli["runup"])
    assert mine == cli
    assert result.linear_onset_speed_hz == cli["linear_onset_speed_hz"]
    assert result.agree == cli["agree"]
    assert result.message == cli["message"]
    assert result.linear_growth_efolds == cli["linear_growth_efolds"]
    assert result.campbell.onset.speed_hz == cli["campbell"]["onset"]["speed_hz"]
