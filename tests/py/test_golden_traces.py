"""The golden traces of traces/ replayed against the firmware built from this tree.

Identical replies, bit for bit and at their recorded cycles, for every golden trace; and a deliberately changed
firmware (tests/traces/scara_perturbed_a_law.c: P_a(0) 1 % larger) is caught at the
right message: the TORQUE reply to sample 1, the first sample of trajectory A whose
q_r'' is not zero (q_r''(0) = 0 for the quintic).
"""
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TRACES = sorted((ROOT / "traces").glob("*.log"))


@pytest.fixture(scope="session")
def firmware(bin_dir):
    fw = bin_dir.parent / "firmware" / "scara.out"
    if not fw.is_file():
        pytest.fail(f"{fw} is missing: build first (make build)")
    return fw


def test_there_are_golden_traces_for_both_controllers():
    names = {p.name for p in TRACES}
    assert {"scara_adaptive_5kg_A.log", "scara_pid_5kg_A.log"} <= names
    for log in TRACES:
        assert log.with_suffix(".json").is_file(), f"{log.name} has no sidecar"
        assert log.stat().st_size <= 2 * 1024 * 1024


@pytest.mark.parametrize("trace", TRACES, ids=lambda p: p.name)
def test_golden_trace_replays_identically(run_tool, firmware, trace):
    # At the recorded cycles too: the traces pin the cycle model as well as the outputs.
    r = run_tool("c30replay", trace, "--firmware", firmware, "--strict-timing")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "result: identical" in r.stdout
    assert " 0 differing, 0 missing, 0 extra" in r.stdout
    assert " 0 differ" in r.stdout.split("reply cycles:")[1].splitlines()[0]


def test_a_changed_firmware_is_caught_at_the_first_affected_message(run_tool, bin_dir, tmp_path):
    changed = tmp_path / "perturbed.out"
    src = ROOT / "firmware"
    # Built like build/firmware/scara.out (-O2, SCARA_FIRMWARE_OPT) so that only the law
    # differs (a slower build only shifts the timing: the test below).
    r = subprocess.run([str(bin_dir / "c30cc"), "-O2", str(src / "scara/scara_main.c"),
                        str(ROOT / "tests/traces/scara_perturbed_a_law.c"), str(src / "controllers/pid.c"),
                        str(src / "controllers/scara_controller.c"), "-o", str(changed),
                        "-I", str(src / "controllers")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    r = run_tool("c30replay", ROOT / "traces/scara_adaptive_5kg_A.log", "--firmware", changed)
    assert r.returncode == 1, r.stdout + r.stderr
    # Replies 0-4 acknowledge the four CONFIGs and the RESET, 5 answers sample 0, 6 sample 1.
    assert "first divergence: message 13 (line 20), DSP->host TORQUE seq 6" in r.stdout
    assert "word 1 (tau0)" in r.stdout
    assert "result: DIVERGED" in r.stdout


def test_a_slower_build_of_the_same_firmware_replays_identically(run_tool, bin_dir, tmp_path):
    # -O1 code takes longer for each message. The host recorded each CONFIG the
    # moment the DSP idled after the last, so at its recorded cycle the next one
    # finds the previous unread: the replay waits for room instead of reporting
    # an overrun, and the words compare identical; only the cycles differ.
    slow = tmp_path / "scara_O1.out"
    src = ROOT / "firmware"
    r = subprocess.run([str(bin_dir / "c30cc"), "-O1", str(src / "scara/scara_main.c"),
                        *(str(src / "controllers" / c) for c in ("adaptive.c", "pid.c", "scara_controller.c")),
                        "-o", str(slow), "-I", str(src / "controllers")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    r = run_tool("c30replay", ROOT / "traces/scara_adaptive_5kg_A.log", "--firmware", slow)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "result: identical" in r.stdout
    assert "held until the inbound FIFO had room" in r.stdout
    assert " 0 as recorded," in r.stdout  # every reply came later than recorded
    # With --strict-timing that is a divergence, at the first late reply (the ACK of CONFIG 0).
    r = run_tool("c30replay", ROOT / "traces/scara_adaptive_5kg_A.log", "--firmware", slow, "--strict-timing")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "first divergence: message 1 " in r.stdout
