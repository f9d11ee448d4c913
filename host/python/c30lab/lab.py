"""The SCARA experiment runner from Python (docs/python.md): the same runs as
`c30lab run` (docs/experiments.md), with the per-sample rows as numpy
structured arrays.

    import c30lab.lab as lab
    ex = lab.run_experiment("host/experiments/scara_adaptive_5kg.toml",
                            overrides=["experiment.duration=0.2"])
    ex.runs["adaptive"].samples["q"][:, 0]      # joint 1 position per sample
"""
import json
import os
import pathlib
import re
import sys

import numpy as np

from . import _emu

JOINT_FIELDS = ("q", "qd", "qr", "qrd", "qrdd", "e", "ed", "tau", "q_meas", "qd_meas")
SAMPLE_DTYPE = np.dtype([("t", "f8")] + [(n, "f8", (4,)) for n in JOINT_FIELDS] +
                        [("busy_cycles", "u8"), ("reply_cycles", "u8"), ("missed", "?"), ("overrun", "?"),
                         ("status", "u4")])


def default_firmware():
    """$C30_FIRMWARE, else the firmware the CMake build makes (build/firmware/scara.out)."""
    env = os.environ.get("C30_FIRMWARE")
    if env:
        return env
    for root in (pathlib.Path(_emu.source_dir), pathlib.Path(__file__).resolve().parents[3]):
        p = root / "build" / "firmware" / "scara.out"
        if p.is_file():
            return str(p)
    return str(pathlib.Path(_emu.source_dir) / "build" / "firmware" / "scara.out")


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float, np.integer, np.floating)):
        return repr(float(v)) if isinstance(v, (float, np.floating)) else str(int(v))
    if isinstance(v, str):
        return json.dumps(v)  # a TOML basic string for what configs hold
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} into an experiment config")


def config_text(config):
    """TOML text of a config given as {section: {key: value}}."""
    lines = []
    for section, table in config.items():
        if not isinstance(table, dict):
            raise TypeError(f"config section '{section}' must be a dict of keys")
        lines.append(f"[{section}]")
        lines += [f"{k} = {_toml_value(v)}" for k, v in table.items()]
        lines.append("")
    return "\n".join(lines)


def _source(config):
    """(TOML text, origin) of a config given as a dict, a path or TOML text: a string
    is a path when it names a file, or is one line without '=' (TOML text has one)."""
    if isinstance(config, dict):
        return config_text(config), "<dict>"
    if isinstance(config, str) and not config.strip():
        raise ValueError("config is empty: give a TOML file's path, TOML text or a dict of sections")
    if isinstance(config, pathlib.Path) or (isinstance(config, str) and (
            ("\n" not in config and "=" not in config) or os.path.isfile(config))):
        p = pathlib.Path(config)
        return p.read_text(), str(p)
    return str(config), "<text>"


def _overrides(overrides):
    # One "section.key=value" string is one override, not a sequence of characters.
    return [overrides] if isinstance(overrides, str) else list(overrides)


def _run_config(call, config, *rest):
    text, origin = _source(config)
    try:
        return call(text, origin, *rest)
    except RuntimeError as e:
        if origin != "<dict>":
            raise
        # A dict has no lines: the position is in its TOML rendering, which no one wrote.
        raise RuntimeError(re.sub(r"^<dict>:\d+:\d+: ", "<dict>: ", str(e))) from None


class Run:
    """One controller's run: `samples` (SAMPLE_DTYPE, one row per sample, as
    samples.csv), `summary` (the summary.json dict), `incidents` ((t, sample,
    cycle, what) tuples), `diverged`, `cycles_per_sample`, `late_replies`,
    `unexpected_replies`."""

    def __init__(self, record):
        cols = record["columns"]
        n = len(cols["t"])
        self.samples = np.zeros(n, dtype=SAMPLE_DTYPE)
        for name in SAMPLE_DTYPE.names:
            self.samples[name] = cols[name]
        self.controller, self.link = record["controller"], record["link"]
        self.summary = json.loads(record["summary_json"])
        self.incidents = list(record["incidents"])
        self.diverged = record["diverged"]
        self.cycles_per_sample = record["cycles_per_sample"]
        self.late_replies = record["late_replies"]
        self.unexpected_replies = record["unexpected_replies"]
        self.wall_seconds = record["wall_seconds"]

    def __repr__(self):
        return f"Run({self.controller!r} over {self.link}, {len(self.samples)} samples)"


class Experiment:
    """What run_experiment returns: `config` (the resolved TOML), `runs` by
    controller name, and with a run folder `out_dir`, `files`, `plots_ok`."""

    def __init__(self, result, out_dir):
        self.config = result["config"]
        self.runs = {r["controller"]: Run(r) for r in result["runs"]}
        self.out_dir = pathlib.Path(out_dir) if out_dir else None
        self.files = list(result.get("files", []))
        self.plots_ok = result.get("plots_ok", True)
        self.plot_error = result.get("plot_error", "")

    def __repr__(self):
        return f"Experiment({list(self.runs)}, out_dir={self.out_dir})"


def run_experiment(config, overrides=(), out_dir=None, firmware=None):
    """Runs an experiment: `config` is a TOML file path, TOML text or a dict of
    sections; `overrides` are "section.key=value" strings as `c30lab run --set`
    takes. With `out_dir` the run folder is written as `c30lab run -o` writes it
    (plots with this interpreter). Bad configs raise RuntimeError naming
    file:line:column."""
    result = _run_config(_emu.run_experiment, config, _overrides(overrides), str(out_dir) if out_dir else "",
                         str(firmware or ""), sys.executable, default_firmware())
    return Experiment(result, out_dir)


def resolve_config(config, overrides=()):
    """The resolved config (every key) as TOML text."""
    return _run_config(_emu.resolve_config, config, _overrides(overrides))
