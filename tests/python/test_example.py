"""examples/campbell_and_runup.py runs (matplotlib's Agg backend) and draws its figures."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_example_draws_its_figures(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    run = subprocess.run([sys.executable, str(SOURCE_DIR / "examples/campbell_and_runup.py"), "--out",
                          str(tmp_path), "--speeds", "16", "--duration", "0.5"],
                         capture_output=True, text=True, env=env, timeout=300)
    assert run.returncode == 0, run.stderr
    for name in ("python_campbell.png", "python_spectrogram.png"):
        assert (tmp_path / name).stat().st_size > 10000, name
    lines = [line for line in run.stdout.splitlines() if line.startswith("three lobes")]
    assert [line.split(",")[1].split(":")[0].strip() for line in lines] == \
        ["amplitude 0.00", "amplitude 0.10", "amplitude 0.20"]
