"""c30lab as a user runs it: the run folder, plots, errors, every shipped experiment file."""
import csv
import json
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXPERIMENTS = sorted((ROOT / "host" / "experiments").glob("*.toml"))


def test_help_names_the_subcommands(run_tool):
    r = run_tool("c30lab", "--help")
    assert r.returncode == 0
    for sub in ("run", "budget", "params"):
        assert sub in r.stdout
    assert "runs/<experiment name>-budget" in r.stdout  # budget writes a folder too
    r = run_tool("c30lab", "run", "--help")
    assert r.returncode == 0 and "--set" in r.stdout and "--out" in r.stdout


def test_docs_name_every_kind_params_prints(run_tool):
    tools_md = (ROOT / "docs/tools.md").read_text()
    kinds = set()
    for setting in ("adaptive.form=decentral", "adaptive.form=central", "experiment.controllers=[pid]"):
        r = run_tool("c30lab", "params", "--set", setting)
        assert r.returncode == 0, r.stderr
        kinds |= {line.split(" kind ", 1)[1] for line in r.stdout.splitlines() if " kind " in line}
    assert kinds == {"1 (adaptive)", "3 (adaptive, central)", "2 (PID)"}
    for kind in kinds:
        assert f"`kind {kind}`" in tools_md, kind


@pytest.mark.parametrize("args, message", [
    ((), "c30lab: error: a subcommand is required: run, budget or params"),
    (("frob",), "c30lab: error: unknown subcommand 'frob' (expected a subcommand: run, budget or params"),
    (("--bogus",), "c30lab: error: unknown option '--bogus' (expected a subcommand: run, budget or params"),
    (("run", "a.toml", "b.toml"), "c30lab: error: The following argument was not expected: b.toml (see c30lab run --help)"),
    (("run", "--bogus"), "c30lab: error: The following argument was not expected: --bogus (see c30lab run --help)"),
    (("params", "--no-plots"), "c30lab: error: The following argument was not expected: --no-plots"),
])
def test_usage_errors_exit_2_with_one_error_line(run_tool, tmp_path, args, message):
    r = run_tool("c30lab", *args, cwd=tmp_path)
    assert r.returncode == 2, r.stderr  # not CLI11's 106/109: the same as every other tool
    assert r.stderr.startswith(message) and r.stderr.count("\n") == 1, r.stderr
    assert not (tmp_path / "runs").exists()


@pytest.mark.parametrize("path", EXPERIMENTS, ids=lambda p: p.name)
def test_every_shipped_experiment_file_is_valid(run_tool, path):
    r = run_tool("c30lab", "params", path)
    assert r.returncode == 0, r.stderr
    assert "joint 1 kind" in r.stdout


def test_default_experiment_writes_the_run_folder_with_plots(run_tool, tmp_path):
    out = tmp_path / "run"
    r = run_tool("c30lab", "run", ROOT / "host/experiments/scara_pid_vs_adaptive_5kg.toml",
                 "--set", "experiment.duration=0.5", "-o", out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "run folder:" in r.stdout
    for f in ("config.toml", "summary.json", "summary.txt", "adaptive/samples.csv", "adaptive/summary.json",
              "adaptive/budget.txt", "adaptive/budget.json", "adaptive/trace.json", "adaptive/stacks.folded",
              "pid/samples.csv", "plots/position_tracking.png", "plots/velocity_tracking.png",
              "plots/tracking_error.png", "plots/torque.png", "plots/dsp_cycles.png"):
        assert (out / f).is_file(), f
    assert (out / "plots/position_tracking.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((out / "summary.json").read_text())
    assert [run["controller"] for run in summary["runs"]] == ["adaptive", "pid"]
    adaptive = summary["runs"][0]
    assert adaptive["samples"] == 500
    assert adaptive["deadline_misses"] == 0 and adaptive["mailbox_overruns"] == 0
    assert 0 < adaptive["dsp"]["budget_used_max"] < 0.10
    with open(out / "adaptive/samples.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 500
    assert float(rows[0]["t"]) == 0.0 and float(rows[-1]["t"]) == pytest.approx(0.499)
    assert {"q1", "qr4", "e2", "tau3", "busy_cycles", "missed"} <= set(rows[0])
    trace = json.loads((out / "adaptive/trace.json").read_text())
    names = {e["name"] for e in trace["traceEvents"]}
    assert {"_host_isr", "_scara_compute", "_adaptive_step"} <= names
    assert trace["traceEvents"][0] == {"name": "process_name", "ph": "M", "pid": 1, "tid": 1,
                                       "args": {"name": "adaptive firmware (emulated C30)"}}
    budget = json.loads((out / "adaptive/budget.json").read_text())
    assert budget["cycles_per_sample_budget"] == 20000
    assert budget["functions"][0]["function"] == "_adaptive_step"
    # The resolved config reproduces the run: a second run gives the same samples, byte for byte.
    out2 = tmp_path / "again"
    r = run_tool("c30lab", "run", out / "config.toml", "-o", out2, "--no-plots", "-q")
    assert r.returncode == 0, r.stderr
    assert (out2 / "adaptive/samples.csv").read_bytes() == (out / "adaptive/samples.csv").read_bytes()
    first = (out / "config.toml").read_text().splitlines()[0]
    assert (out2 / "config.toml").read_text().splitlines()[0] == first
    assert first.startswith("# firmware used: ") and "scara.out (sha256 " in first


def test_budget_fails_as_run_does_and_says_what_its_figures_are(run_tool, tmp_path):
    # budget exited 0 on a run that missed every deadline (its table halving the real figures, unsaid)
    r = run_tool("c30lab", "budget", "--set", "experiment.duration=0.01", "--set", "dsp.clkin_hz=1e6",
                 "--set", "experiment.controllers=[\"adaptive\"]", "-o", tmp_path / "miss")
    assert r.returncode == 1, r.stdout
    assert "adaptive: 10 deadline misses" in r.stderr and "mailbox overruns" in r.stderr
    assert "10 of the 10 samples missed their deadline" in r.stdout and "lower bounds" in r.stdout
    r = run_tool("c30lab", "budget", "--set", "experiment.duration=0.005", "--set", "dsp.mode=\"functional\"",
                 "--set", "report.chrome_trace_samples=0", "--set", "experiment.controllers=[\"pid\"]",
                 "-o", tmp_path / "func")
    assert r.returncode == 0, r.stderr
    assert "functional mode: each instruction's base cycles only" in r.stdout and "interrupt entries per sample" not in r.stdout
    assert "no trace.json: report.chrome_trace_samples = 0" in r.stdout
    assert not (tmp_path / "func" / "pid" / "trace.json").exists()


def test_budget_prints_functions_and_stalls(run_tool, tmp_path):
    r = run_tool("c30lab", "budget", "--set", "experiment.duration=0.05", "-o", tmp_path / "b")
    assert r.returncode == 0, r.stderr
    assert "_adaptive_step" in r.stdout and "stalls per sample" in r.stdout and "headroom" in r.stdout
    # every cycle is accounted for: instructions + stalls + the interrupt entry from IDLE = the total
    rows = {m[0]: (float(m[1]), float(m[2]), float(m[3])) for m in
            re.findall(r"^  (_\w+) +([\d.]+) +[\d.]+% +([\d.]+) +([\d.]+)", r.stdout, re.M)}
    entry = float(re.search(r"interrupt entries per sample: ([\d.]+) cycles", r.stdout).group(1))
    total = float(re.search(r"^  total +([\d.]+)", r.stdout, re.M).group(1))
    assert entry > 0 and abs(sum(i + s for _, i, s in rows.values()) + entry - total) < 0.05


def test_bad_experiment_file_is_an_error_with_its_position(run_tool, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[plant]\npayload = \"heavy\"\n")
    r = run_tool("c30lab", "run", bad, "-o", tmp_path / "x")
    assert r.returncode == 2
    assert f"{bad}:2:11: plant.payload must be a number" in r.stderr
    r = run_tool("c30lab", "run", "--set", "plant.payload", "-o", tmp_path / "x")
    assert r.returncode == 2 and "expected section.key=value" in r.stderr
    r = run_tool("c30lab", "run", "--firmware", tmp_path / "missing.out", "-o", tmp_path / "x")
    assert r.returncode == 2 and "no such firmware image" in r.stderr
    r = run_tool("c30lab", "run", "--firmware", tmp_path, "-o", tmp_path / "x")
    assert r.returncode == 2 and f"{tmp_path}: is a directory, not a C30 COFF image" in r.stderr
    # an object file, a file where the run folder goes, an empty -o: each named, nothing run
    src = tmp_path / "p.asm"
    src.write_text("        .text\nstart:  br $\n")
    assert run_tool("c30as", "-c", "-o", tmp_path / "p.obj", src).returncode == 0
    r = run_tool("c30lab", "run", "--firmware", tmp_path / "p.obj", "-o", tmp_path / "x")
    assert r.returncode == 2 and f"{tmp_path / 'p.obj'}: not an executable but an object file" in r.stderr, r.stderr
    r = run_tool("c30lab", "run", "-o", src)
    assert r.returncode == 2 and f"c30lab: error: {src}: is a file, not a folder for the run" in r.stderr, r.stderr
    r = run_tool("c30lab", "run", "-o", "")
    assert r.returncode == 2 and "c30lab: error: -o: an empty folder name" in r.stderr, r.stderr
    period = tmp_path / "period.toml"
    period.write_text("[loop]\nsample_period = 0.00033333\n")
    r = run_tool("c30lab", "run", period, "-o", tmp_path / "x")
    assert r.returncode == 2
    assert f"{period}:2:17: loop.sample_period must be a whole number of loop.substep (0.0001 s and 0.00033333 s)" in r.stderr


@pytest.mark.parametrize("sub", ["run", "budget", "params"])
def test_a_directory_or_missing_file_is_no_experiment(run_tool, tmp_path, sub):
    # An ifstream reads a directory as empty: it must not run the defaults into runs/.
    quiet = ("-q",) if sub == "run" else ()
    r = run_tool("c30lab", sub, *quiet, tmp_path, cwd=tmp_path)
    assert r.returncode == 2
    assert f"c30lab: error: {tmp_path}: is a directory, not an experiment file (TOML)" in r.stderr
    assert not (tmp_path / "runs").exists()
    r = run_tool("c30lab", sub, tmp_path / "missing.toml", cwd=tmp_path)
    assert r.returncode == 2
    assert f"c30lab: error: {tmp_path / 'missing.toml'}: no such experiment file" in r.stderr


def test_a_duration_under_one_sample_period_is_bad_input(run_tool, tmp_path):
    # It would round to 0 samples and write all-zero summaries that pass as a clean run.
    r = run_tool("c30lab", "run", "--no-plots", "-q", "--set", "experiment.duration=0.0001", "-o", tmp_path / "z")
    assert r.returncode == 2
    assert "experiment.duration must be at least one loop.sample_period (0.0001 s < 0.001 s)" in r.stderr
    assert not (tmp_path / "z").exists()


@pytest.mark.parametrize("name", ["", "../escaped", "a/b", ".."])
def test_an_experiment_name_that_is_no_folder_inside_runs_is_bad_input(run_tool, tmp_path, name):
    (tmp_path / "work").mkdir()
    r = run_tool("c30lab", "run", "--no-plots", "-q", "--set", f"experiment.name={name}",
                 "--set", "experiment.duration=0.002", cwd=tmp_path / "work")
    assert r.returncode == 2
    assert "experiment.name" in r.stderr and ("must not be empty" in r.stderr or "one folder name" in r.stderr)
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["work"]  # nothing written, inside runs/ or out of it


def test_set_errors_name_the_set_and_numbers_are_toml_numbers(run_tool, tmp_path):
    r = run_tool("c30lab", "params", "--set", "plant.link_scale=0")
    assert r.returncode == 2
    assert "c30lab: error: --set plant.link_scale=0: plant.link_scale must be in [0.5, 2]" in r.stderr
    r = run_tool("c30lab", "params", "--set", "plant.payload=0x10")  # a TOML integer: 16 kg
    assert r.returncode == 0, r.stderr
    r = run_tool("c30lab", "params", "--set", "sensor.pulses_per_rev=1.5")
    assert r.returncode == 2
    assert "sensor.pulses_per_rev must be a whole number from 1 to 1e9 (1.5)" in r.stderr


def test_a_native_run_has_no_dsp_cycles_in_its_summary(run_tool, tmp_path):
    r = run_tool("c30lab", "run", "--no-plots", "-q", "--set", "dsp.link=native",
                 "--set", "experiment.duration=0.01", "-o", tmp_path / "n")
    assert r.returncode == 0, r.stderr
    dsp = json.loads((tmp_path / "n/summary.json").read_text())["runs"][0]["dsp"]
    assert dsp == dict.fromkeys(("cycles_per_sample_budget", "busy_cycles_min", "busy_cycles_mean", "busy_cycles_max",
                                 "reply_cycles_max", "budget_used_max", "instruction_clock_mhz"))  # all None
    assert "DSP: n/a (native link: no DSP, no cycles)" in (tmp_path / "n/summary.txt").read_text()


def test_a_missed_deadline_fails_the_run(run_tool, tmp_path):
    r = run_tool("c30lab", "run", "--set", "loop.sample_period=2.5e-5", "--set", "loop.substep=2.5e-5",
                 "--set", "experiment.duration=0.005", "--no-plots", "-o", tmp_path / "slow")
    assert r.returncode == 1
    summary = json.loads((tmp_path / "slow/adaptive/summary.json").read_text())
    assert summary["deadline_misses"] > 0
    assert summary["first_deadline_miss_s"] is not None
    incidents = (tmp_path / "slow/adaptive/incidents.csv").read_text()
    assert "deadline miss" in incidents


def test_a_rerun_into_the_same_folder_names_what_it_left_from_before(run_tool, tmp_path):
    common = ("--no-plots", "-q", "--set", "experiment.duration=0.02", "-o", tmp_path / "r")
    assert run_tool("c30lab", "run", *common).returncode == 0
    r = run_tool("c30lab", "run", *common, "--set", "experiment.controllers=[pid]")
    assert r.returncode == 0
    assert f"{tmp_path / 'r'}/adaptive/ is from an earlier run, not this one" in r.stderr


def test_a_rerun_names_files_an_earlier_run_left_in_its_folders(run_tool, tmp_path):
    # The first run captures the mailbox; the second does not, so adaptive/mailbox.log
    # is the first run's and must not pass for the second's without a word.
    common = ("--no-plots", "-q", "--set", "experiment.duration=0.02", "-o", tmp_path / "r")
    assert run_tool("c30lab", "run", *common).returncode == 0
    assert (tmp_path / "r/adaptive/mailbox.log").exists()
    r = run_tool("c30lab", "run", *common, "--no-capture")
    assert r.returncode == 0
    assert (f"{tmp_path / 'r'}/adaptive/ holds 2 files from an earlier run, not this one: "
            "mailbox.json, mailbox.log (left as they were)") in r.stderr
    r = run_tool("c30lab", "run", *common)  # captured again: nothing is stale
    assert r.returncode == 0 and "earlier run" not in r.stderr
    r = run_tool("c30lab", "params", "--help")
    assert "Exit status: 0 printed; 2 bad usage or bad input" in r.stdout and "deadline" not in r.stdout


def test_firmware_option_is_recorded_so_the_config_reruns(run_tool, bin_dir, tmp_path):
    # --firmware won over dsp.firmware but config.toml kept the key: a rerun failed (or took another image)
    image = tmp_path / "fw.out"
    image.write_bytes((bin_dir.parent / "firmware" / "scara.out").read_bytes())
    out = tmp_path / "first"
    r = run_tool("c30lab", "run", "--set", "dsp.firmware=/nonexistent.out", "--firmware", image,
                 "--set", "experiment.duration=0.01", "-o", out, "--no-plots", "-q")
    assert r.returncode == 0, r.stderr
    assert f"firmware = '{image}'" in (out / "config.toml").read_text()
    r = run_tool("c30lab", "run", out / "config.toml", "-o", tmp_path / "again", "--no-plots", "-q")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "again/adaptive/samples.csv").read_bytes() == (out / "adaptive/samples.csv").read_bytes()
    r = run_tool("c30lab", "params", "--firmware", image)
    assert r.returncode == 2 and "--firmware" in r.stderr  # params sends nothing to a firmware
    # A relative --firmware is recorded absolute: the run folder's config reruns from anywhere.
    r = run_tool("c30lab", "run", "--firmware", "fw.out", "--set", "experiment.duration=0.01", "-o", tmp_path / "rel",
                 "--no-plots", "-q", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert f"firmware = '{image}'" in (tmp_path / "rel" / "config.toml").read_text()
    r = run_tool("c30lab", "run", tmp_path / "rel" / "config.toml", "-o", tmp_path / "rel2", "--no-plots", "-q",
                 cwd=tmp_path / "first")
    assert r.returncode == 0, r.stderr


def test_variants_are_named_in_summary_and_plots(run_tool, tmp_path):
    # every variant's plots and summary said only "trajectory A, payload 5 kg, link scale 1"
    out = tmp_path / "variant"
    r = run_tool("c30lab", "run", "--set", "adaptive.form=central", "--set", "dsp.clkin_hz=8e6",
                 "--set", "adaptive.preset=han1996_literal", "--set", "experiment.duration=0.02", "-o", out, "-q")
    assert r.returncode == 1 and "deadline" in r.stderr  # 8 MHz is too slow for the central form
    setup = json.loads((out / "summary.json").read_text())["setup"]
    assert setup == "trajectory A, payload 5 kg, link scale 1, preset han1996_literal, central form, CLKIN 8 MHz"
    assert (out / "summary.txt").read_text().startswith(f"controller adaptive (emulator), {setup}, 20 samples\n")
    assert (out / "plots" / "dsp_cycles.png").stat().st_size > 10_000  # the misses and the deadline drawn
    one = tmp_path / "one"
    assert run_tool("c30lab", "run", "--set", "experiment.duration=0.001", "-o", one, "-q").returncode == 0
    assert ", 1 sample\n" in (one / "summary.txt").read_text().splitlines(keepends=True)[0]


# A firmware that answers the lab's protocol, but writes a reserved peripheral address
# (0x808100, between the timers and the serial ports) in every sample.
STRAY_WRITE_FIRMWARE = r"""
#include <c30.h>
#include <mailbox.h>
#include <scara_protocol.h>
__interrupt(C30_VECTOR_INT0) void host_isr(void) {
  while (mbox_in_ready()) {
    unsigned type = MBOX_IN_TYPE, k;
    if (type == SCARA_MSG_SAMPLE) {
      *(volatile unsigned *)0x808100 = 1;
      MBOX_OUT[0] = MBOX_IN[0];
      for (k = 1; k <= 4; k++) MBOX_OUT[k] = 0x80000000u; /* 0.0 */
      MBOX_OUT[5] = 0;
      mbox_send(SCARA_MSG_TORQUE, SCARA_TORQUE_WORDS);
    } else {
      MBOX_OUT[0] = type; MBOX_OUT[1] = 0; MBOX_OUT[2] = SCARA_ACK_OK;
      mbox_send(SCARA_MSG_ACK, SCARA_ACK_WORDS);
    }
    mbox_ack();
  }
}
int main(void) {
  *(volatile unsigned *)0x808060 = 0x0028u; /* expansion bus: the mailbox's wait states */
  MBOX_CONTROL = 0;
  c30_set_ie(C30_IE_INT0);
  for (;;) c30_idle();
  return 0;
}
"""


def build_firmware(run_tool, tmp_path, name, source):
    """A firmware image compiled from `source` as the SCARA firmware is (-O2)."""
    src = tmp_path / f"{name}.c"
    src.write_text(source)
    image = tmp_path / f"{name}.out"
    r = run_tool("c30cc", "-O2", src, "-o", image, "-I", ROOT / "firmware/include")
    assert r.returncode == 0, r.stderr
    return image


def test_unmapped_or_reserved_accesses_are_reported_by_the_lab_and_the_replay(run_tool, tmp_path):
    image = build_firmware(run_tool, tmp_path, "stray", STRAY_WRITE_FIRMWARE)
    r = run_tool("c30lab", "run", "--firmware", image, "--no-plots", "-q", "--set", "experiment.duration=0.02",
                 "--set", "experiment.controllers=[pid]", "-o", tmp_path / "r")
    assert r.returncode == 0, r.stderr  # a warning, as c30run's default --on-unmapped warn
    assert "pid: the firmware used 1 unmapped or reserved addresses (incidents.csv)" in r.stderr
    incidents = (tmp_path / "r/pid/incidents.csv").read_text()
    assert re.search(r'"bus: reserved address 0x808100 written at PC 0x[0-9A-F]{6}, cycle \d+"', incidents), incidents
    assert json.loads((tmp_path / "r/pid/summary.json").read_text())["bus_warnings"] == 1
    r = run_tool("c30replay", tmp_path / "r/pid/mailbox.log", "--firmware", image)
    assert r.returncode == 0 and "result: identical" in r.stdout
    assert re.search(r"c30replay: warning: reserved address 0x808100 written at PC 0x[0-9A-F]{6}, cycle \d+", r.stderr)


def test_a_doorbell_for_more_words_than_the_window_holds_is_an_unexpected_reply(run_tool, tmp_path):
    # It was cut to 64 words without a word; now no reply is sent and the lab says so (exit 1).
    image = build_firmware(run_tool, tmp_path, "ring65", STRAY_WRITE_FIRMWARE.replace(
        "mbox_send(SCARA_MSG_TORQUE, SCARA_TORQUE_WORDS);", "MBOX_OUT_TYPE = SCARA_MSG_TORQUE; MBOX_DOORBELL = 65;"))
    r = run_tool("c30lab", "run", "--firmware", image, "--no-plots", "-q", "--set", "experiment.duration=0.005",
                 "--set", "experiment.controllers=[pid]", "-o", tmp_path / "r")
    assert r.returncode == 1
    assert "pid: 5 unexpected replies from the firmware" in r.stderr
    incidents = (tmp_path / "r/pid/incidents.csv").read_text()
    assert "a doorbell for 65 words (type 0x20), more than the OUT window's 64: no reply was sent" in incidents


def test_a_dsp_that_stops_mid_run_keeps_the_samples_before_and_says_where(run_tool, tmp_path):
    # An illegal word at sample 3: the run ends there, exit 1, with its folder written
    # (it used to end as bad input with no samples, summary or incidents).
    image = build_firmware(run_tool, tmp_path, "stops", STRAY_WRITE_FIRMWARE.replace(
        "*(volatile unsigned *)0x808100 = 1;", 'if (MBOX_IN[0] == 3) __asm("\\t.word 0FFFFFFFFh");'))
    r = run_tool("c30lab", "run", "--firmware", image, "-q", "--set", "experiment.duration=0.01",
                 "--set", "experiment.controllers=[pid]", "-o", tmp_path / "r")
    assert r.returncode == 1, r.stderr
    said = re.search(r"pid: the DSP stopped during a sample: illegal instruction 0xFFFFFFFF at PC 0x[0-9A-F]{6}, "
                     r"cycle (\d+): no C30 instruction has this encoding, after 3 samples \(incidents.csv\)", r.stderr)
    assert said, r.stderr
    rows = list(csv.DictReader((tmp_path / "r/pid/samples.csv").open()))
    assert len(rows) == 3
    incidents = (tmp_path / "r/pid/incidents.csv").read_text()
    assert f"0.003000,3,{said.group(1)},\"the DSP stopped during a sample: illegal instruction" in incidents
    summary = json.loads((tmp_path / "r/pid/summary.json").read_text())
    assert summary["samples"] == 3 and "illegal instruction" in summary["dsp_stopped"]
    assert (tmp_path / "r/plots/position_tracking.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"  # the samples before
