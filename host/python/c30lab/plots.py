"""PNG plots of a c30lab run folder (docs/experiments.md, "Outputs").

    python -m c30lab.plots RUN_DIR

Reads RUN_DIR/config.toml and RUN_DIR/<controller>/samples.csv for every
controller of the run and writes RUN_DIR/plots/*.png in the manner of the
paper's figures: position and velocity tracking per joint (Figs. 4-7, 10-17),
tracking error, torques, and the DSP cycles per sample against the budget.
Several controllers (e.g. adaptive and PID) are overlaid.
"""
from __future__ import annotations

import argparse
import json
import sys
import tomllib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

JOINT_UNITS = ["rad", "rad", "m", "rad"]
VELOCITY_UNITS = ["rad/s", "rad/s", "m/s", "rad/s"]
TORQUE_UNITS = ["N·m", "N·m", "N", "N·m"]
STYLES = {"adaptive": dict(color="tab:blue"), "pid": dict(color="tab:red")}


def load_samples(path: Path) -> np.ndarray:
    """The samples.csv of one controller as a structured array (named columns)."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size == 0 or data.dtype.names is None or "t" not in data.dtype.names:
        raise ValueError(f"{path}: no samples (expected a header starting with 't')")
    return np.atleast_1d(data)


def _figure(title: str):
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    fig.suptitle(title)
    return fig, axes


def _save(fig, out: Path, written: list[Path]) -> None:
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    written.append(out)


def plot_run(run_dir: Path) -> list[Path]:
    config = tomllib.loads((run_dir / "config.toml").read_text())
    exp = config["experiment"]
    runs = {c: load_samples(run_dir / c / "samples.csv") for c in exp["controllers"]}
    summary = run_dir / "summary.json"
    setup = json.loads(summary.read_text()).get("setup") if summary.exists() else None
    # c30lab's setup line names every setting off its default (preset, form, quantisation, ...)
    where = setup or (f"trajectory {exp['trajectory']}, payload {config['plant']['payload']:g} kg, "
                      f"link scale {config['plant']['link_scale']:g}")
    where = f"{exp['name']}\n{where}"
    out_dir = run_dir / "plots"
    out_dir.mkdir(exist_ok=True)
    written: list[Path] = []
    first = next(iter(runs.values()))
    # A short run draws its samples as dots too (a one-sample line is invisible).
    dots = {"marker": ".", "ms": 4} if len(first) < 50 else {}

    for kind, ref, act, units, label in (
        ("position", "qr", "q", JOINT_UNITS, "position"),
        ("velocity", "qrd", "qd", VELOCITY_UNITS, "velocity"),
    ):
        fig, axes = _figure(f"{label.capitalize()} tracking: {where}")
        for j, ax in enumerate(axes):
            ax.plot(first["t"], first[f"{ref}{j + 1}"], "k--", lw=1.2, label="reference", **dots)
            for name, d in runs.items():
                ax.plot(d["t"], d[f"{act}{j + 1}"], lw=1.0, label=name, **dots, **STYLES.get(name, {}))
            ax.set_ylabel(f"joint {j + 1} [{units[j]}]")
            ax.grid(alpha=0.3)
        axes[0].legend(loc="best", fontsize=8)
        axes[-1].set_xlabel("time [s]")
        _save(fig, out_dir / f"{kind}_tracking.png", written)

    for kind, col, units, title in (
        ("tracking_error", "e", JOINT_UNITS, "Tracking error q_r − q"),
        ("velocity_error", "ed", VELOCITY_UNITS, "Velocity error q_r' − q'"),
        ("torque", "tau", TORQUE_UNITS, "Applied torque"),
    ):
        fig, axes = _figure(f"{title}: {where}")
        for j, ax in enumerate(axes):
            for name, d in runs.items():
                scale, unit = (1e3, "mm" if j == 2 else "mrad") if col == "e" else (1.0, units[j])
                ax.plot(d["t"], d[f"{col}{j + 1}"] * scale, lw=1.0, label=name, **dots, **STYLES.get(name, {}))
            ax.set_ylabel(f"joint {j + 1} [{unit}]")
            ax.grid(alpha=0.3)
        axes[0].legend(loc="best", fontsize=8)
        axes[-1].set_xlabel("time [s]")
        _save(fig, out_dir / f"{kind}.png", written)

    if config["dsp"]["link"] == "emulator":
        fig, ax = plt.subplots(figsize=(8, 3.5))
        period = config["loop"]["sample_period"]
        budget = period * config["dsp"]["clkin_hz"] / 2.0
        for name, d in runs.items():
            ax.plot(d["t"], d["busy_cycles"], lw=1.0, label=name, **dots, **STYLES.get(name, {}))
            missed = d["missed"] > 0
            if missed.any():  # no reply by the next sample: where, and how many
                ax.plot(d["t"][missed], d["busy_cycles"][missed], "x", color="tab:red", ms=5,
                        label=f"{name}: deadline missed ({int(missed.sum())} samples)")
        ax.axhline(budget * config["dsp"]["budget_limit"], color="tab:orange", ls="--",
                   label=f"{config['dsp']['budget_limit']:.0%} of the sample period")
        top = max(float(d["busy_cycles"].max()) for d in runs.values())
        if top > 0.5 * budget or any((d["missed"] > 0).any() for d in runs.values()):
            ax.axhline(budget, color="tab:red", ls="-", lw=1.0, label="the sample period (deadline)")
            top = max(top, budget)
        ax.set_ylim(0, max(budget * config["dsp"]["budget_limit"], top) * 1.2)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("DSP cycles per sample")
        ax.set_title(f"{exp['name']}: controller cycles per {period * 1e3:g} ms sample ({budget:.0f} cycles)")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        _save(fig, out_dir / "dsp_cycles.png", written)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m c30lab.plots", description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path, help="a c30lab run folder")
    args = parser.parse_args(argv)
    try:
        written = plot_run(args.run_dir)
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError) as e:
        print(f"c30lab.plots: {args.run_dir}: {e}", file=sys.stderr)
        return 2
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
