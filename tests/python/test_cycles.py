"""whirl.cycles equals `whirl cycles --json` on the Laval rotor with short films at two speeds
above the onset (as tests/cli/cli_cycles_test.cc, where the shooting converges), and its
typed results agree with the JSON and with the Floquet relations they carry."""
import json
import math

import numpy as np
import pytest

from conftest import case_path, cli_json

SHORT_FILMS = {f"bearings.{i}.film.{key}": value
               for i in (0, 1) for key, value in (("model", "short"), ("cavitation", "gumbel"))}
SPEEDS = [290, 300]


@pytest.fixture(scope="module")
def both(whirl):
    case = whirl.load_case(case_path("laval_circular.toml"), overrides=SHORT_FILMS)
    sets = [arg for key, value in SHORT_FILMS.items() for arg in ("--set", f"{key}={value}")]
    cli = cli_json("cycles", case_path("laval_circular.toml"), *sets, "--speeds", ",".join(map(str, SPEEDS)))
    return whirl.cycles(case, SPEEDS), cli


def test_cycles_equals_cli(both):
    result, cli = both
    assert json.loads(result.to_json()) == cli
    assert not result.interrupted and result.ok
    assert result.equilibrium_stable == [e["stable"] for e in cli["equilibrium"]]
    assert result.equilibrium_eps == [e["eps"] for e in cli["equilibrium"]]
    assert [h.speed_hz for h in result.hopf] == [h["speed_hz"] for h in cli["hopf"]]


def test_cycle_fields_equal_cli(both):
    result, cli = both
    assert len(result.cycles) == len(SPEEDS)
    for cycle, expected in zip(result.cycles, cli["cycles"]):
        assert cycle.speed_hz == expected["speed_hz"]
        assert cycle.status == expected["status"] == "converged"
        assert cycle.period_s == expected["period_s"]
        assert cycle.whirl_frequency_hz == expected["whirl_frequency_hz"]
        assert cycle.max_eps == expected["max_eps"] and set(cycle.max_eps) == {"left", "right"}
        assert cycle.stable == expected["stable"]
        mu = cycle.floquet_multipliers
        assert mu.dtype == np.complex128 and len(mu) == len(expected["floquet_multipliers"])
        np.testing.assert_allclose(np.abs(mu), [m["abs"] for m in expected["floquet_multipliers"]], rtol=1e-14)
        np.testing.assert_allclose(np.degrees(np.angle(mu)), [m["arg_deg"] for m in expected["floquet_multipliers"]],
                                   rtol=1e-14, atol=1e-12)
        np.testing.assert_array_equal(cycle.floquet_exponents_per_s, expected["floquet_exponents_per_s"])
        assert abs(cycle.trivial_multiplier) == pytest.approx(expected["trivial_multiplier"]["abs"], rel=1e-14)
        assert cycle.flow_direction_error == expected["flow_direction_error"]
        assert len(cycle.frequencies_hz) == 0 and "frequencies_hz" not in expected


def test_floquet_relations(both):
    # Exponent = ln|mu| / T; a limit cycle is stable when every non-trivial |mu| < 1; the
    # trivial multiplier (the phase direction) is 1.
    for cycle in both[0].cycles:
        assert cycle.whirl_frequency_hz == pytest.approx(1.0 / cycle.period_s, rel=1e-12)
        np.testing.assert_allclose(cycle.floquet_exponents_per_s,
                                   np.log(np.abs(cycle.floquet_multipliers)) / cycle.period_s, rtol=1e-10)
        assert cycle.stable == bool(np.all(np.abs(cycle.floquet_multipliers) < 1))
        assert abs(cycle.trivial_multiplier - 1) == pytest.approx(cycle.trivial_multiplier_distance, abs=1e-12)
        assert cycle.trivial_multiplier_distance < 1e-2


def test_cycles_refuses_bad_speeds(whirl):
    case = whirl.load_case(case_path("laval_circular.toml"))
    for speeds in ([], [300, 100], [0, 100], [math.nan]):
        with pytest.raises(whirl.InputError):
            whirl.cycles(case, speeds)
