#!/usr/bin/env python3
"""The Laval rotor from Python: a Campbell diagram with its damping map, a run-up
spectrogram, and a screen of three lobe amplitudes of a three-lobe bore.

Run from the source tree after building with -DWHIRL_PYTHON=ON:
    PYTHONPATH=build/python python3 examples/campbell_and_runup.py --out docs/images
The bearings use the closed-form short film (seconds for everything); --reynolds keeps the
case's finite-length Reynolds films (minutes).
"""
import argparse
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import mlab

import whirl

HERE = Path(__file__).resolve().parent
SHORT_FILMS = {f"bearings.{n}.film.{key}": value for n in (0, 1)
               for key, value in (("model", "short"), ("cavitation", "gumbel"))}


def campbell_figure(result, path):
    """Frequencies over speed (forward solid, backward dashed) above the damping ratios."""
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    speeds = result.speeds_hz
    for mode in result.modes:
        # A mode in the lowest set for under a fifth of the sweep: thin, grey, not in the key.
        major = 5 * np.count_nonzero(~np.isnan(mode.frequency_hz)) >= len(speeds)
        style = dict(lw=2) if major else dict(lw=1, color="0.7")
        backward = np.array(mode.whirl) == "backward"
        line, = top.plot(speeds, np.where(backward, np.nan, mode.frequency_hz), **style,
                         label=f"mode {mode.id} ({mode.label})" if major else None)
        style["color"] = line.get_color()
        top.plot(speeds, np.where(backward, mode.frequency_hz, np.nan), ls="--", **style)
        bottom.plot(speeds, mode.damping_ratio, **style)
    top.plot(speeds, speeds, color="gray", ls=":", label="1X")
    top.plot(speeds, 0.5 * speeds, color="gray", ls="-.", label="0.5X")
    top.set_ylim(0, 1.15 * np.nanmax([np.nanmax(m.frequency_hz) for m in result.modes]))
    bottom.axhline(0, color="black", lw=1)
    if result.onset:
        for axis in (top, bottom):
            axis.axvline(result.onset.speed_hz, color="red", ls=":", lw=2)
        top.annotate(f"onset {result.onset.speed_hz:.4g} Hz", (result.onset.speed_hz, result.onset.frequency_hz),
                     color="red", xytext=(8, 8), textcoords="offset points")
    top.set(ylabel="natural frequency [Hz]", title="Laval rotor: Campbell diagram (dashed: backward)")
    bottom.set(xlabel="running speed [Hz]", ylabel="damping ratio [-]", title="damping map (negative = unstable)")
    top.legend(loc="upper left", fontsize=8)
    for axis in (top, bottom):
        axis.grid(True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def spectrogram_figure(run, channel, path):
    """The channel's spectrum over time (viridis, log amplitude) with the 1X and 0.5X lines."""
    t, y = run.time_s, run.channels[channel]
    rate = 1.0 / (t[1] - t[0])
    window = min(len(t) // 4, int(0.11 * rate))
    spectrum, freqs, times = mlab.specgram(y - y.mean(), NFFT=window, Fs=rate, noverlap=int(0.8 * window),
                                           mode="magnitude")
    top = 1.1 * run.speed_hz.max()
    keep = freqs <= top
    fig, axis = plt.subplots(figsize=(8, 5))
    mesh = axis.pcolormesh(times + t[0], freqs[keep], np.log10(spectrum[keep] + 1e-30), shading="nearest",
                           cmap="viridis")
    axis.plot(t, run.speed_hz, color="white", ls="--", lw=1, label="1X (shaft speed)")
    axis.plot(t, 0.5 * run.speed_hz, color="lightgray", ls=":", lw=1, label="0.5X")
    for onset in run.onsets:
        axis.plot(onset.time_s, onset.frequency_hz, "o", color="red",
                  label=f"whirl onset at {onset.speed_hz:.4g} Hz shaft speed")
    fig.colorbar(mesh, label=f"log10 amplitude of {channel} [m]")
    axis.set(xlabel="time [s]", ylabel="frequency [Hz]", ylim=(0, top),
             title=f"run-up spectrogram, shaft {run.speed_hz[0]:.4g} to {run.speed_hz[-1]:.4g} Hz")
    axis.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def screen_lobes(case_file, base, amplitudes, speeds):
    """The onset of instability of a three-lobe bore in both bearings, per lobe amplitude."""
    rows = []
    for amplitude in amplitudes:
        profile = {f"bearings.{n}.film.profile": {"lobes": 3, "amplitude": amplitude, "phase_deg": 0.0} for n in (0, 1)}
        result = whirl.campbell(whirl.load_case(case_file, overrides={**base, **profile}), speeds_hz=speeds)
        rows.append((amplitude, result.onset.speed_hz if result.onset else None))
        print(f"three lobes, amplitude {amplitude:.2f}: onset "
              + (f"{rows[-1][1]:.5g} Hz" if rows[-1][1] else "none in the speed range"))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="directory of the PNG figures")
    parser.add_argument("--case", default=str(HERE.parent / "cases/laval_circular.toml"))
    parser.add_argument("--speeds", type=int, default=60, help="Campbell speeds from 50 to 800 Hz")
    parser.add_argument("--duration", type=float, default=4.2, help="run-up duration, s")
    parser.add_argument("--reynolds", action="store_true", help="the case's finite-length Reynolds films")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    base = {} if args.reynolds else dict(SHORT_FILMS)
    speeds = np.linspace(50, 800, args.speeds)

    case = whirl.load_case(args.case, overrides=base)
    diagram = whirl.campbell(case, speeds_hz=speeds)
    campbell_figure(diagram, out / "python_campbell.png")
    print(f"{case.name}: linear onset "
          + (f"{diagram.onset.speed_hz:.5g} Hz" if diagram.onset else "none in the speed range"))

    run = whirl.runup(whirl.load_case(args.case, overrides={**base, "runup.duration": args.duration}))
    spectrogram_figure(run, "journal_left.y", out / "python_spectrogram.png")
    print(f"run-up {run.status} at t = {run.end_time_s:.3g} s; onsets: "
          + (", ".join(f"{o.speed_hz:.5g} Hz" for o in run.onsets) or "none"))

    screen_lobes(args.case, base, [0.0, 0.1, 0.2], speeds)


if __name__ == "__main__":
    main()
