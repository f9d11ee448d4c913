"""The installed c30lab package (pip install ., docs/python.md): the compiled
c30lab._emu (Machine, mailbox, experiment runner), trace reading from the
package, and the python-can bridge, in-process (virtual) and across processes
(udp_multicast inside a network namespace the test makes)."""
import csv
import os
import pathlib
import re
import select
import shutil
import signal
import subprocess
import sys
import threading
import time
import uuid

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "host" / "python"))

import c30lab  # noqa: E402
from c30lab import c30float, protocol  # noqa: E402

if not c30lab.have_emulator():
    pytest.fail("c30lab._emu is not installed: run `bash .ci/setup.sh` (it does `pip install .`)",
                pytrace=False)

from c30lab import _emu, bridge, bus_host  # noqa: E402
from c30lab import lab as L  # noqa: E402

PY = sys.executable
ENV = dict(os.environ, PYTHONPATH=str(ROOT / "host" / "python"))


@pytest.fixture(scope="module")
def firmware(bin_dir):
    fw = bin_dir.parent / "firmware" / "scara.out"
    if not fw.is_file():
        pytest.fail(f"{fw} is missing: build first (make build)")
    return fw


@pytest.fixture(scope="module")
def echo(bin_dir, tmp_path_factory):
    d = tmp_path_factory.mktemp("echo")
    out = d / "echo.out"
    p = subprocess.run([str(bin_dir / "c30as"), "-o", str(out), str(ROOT / "tests/unit/trace/scale_echo.asm")],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return out


PROGRAM = """\
        .global start, result
        .text
start:  ldp   a
        ldf   @a, r0
        addf  @b, r0
        stf   r0, @result
        ldi   7, ar3
        addi  1, ar3
        br    $
        .data
a:      .float 1.5
b:      .float 2.25
result: .word 0
"""


def test_machine_step_runs_the_instruction_at_a_breakpoint(bin_dir, tmp_path):
    # step() executes one instruction, also the one a breakpoint sits on: stepping onto a
    # breakpoint and stepping again moves on (it had reported the breakpoint, running nothing).
    (tmp_path / "p.asm").write_text(PROGRAM)
    assert subprocess.run([str(bin_dir / "c30as"), "-o", str(tmp_path / "p.out"), str(tmp_path / "p.asm")]).returncode == 0
    m = c30lab.Machine(mode="functional")
    m.load(str(tmp_path / "p.out"))
    start = m.pc
    m.add_breakpoint(start + 1)
    assert m.step() == "stepped" and m.pc == start + 1
    assert m.step() == "stepped" and m.pc == start + 2 and m.instructions == 2
    m.reset()
    assert m.run_until(10_000) == "breakpoint" and m.pc == start + 1 and m.instructions == 1
    assert m.step() == "stepped" and m.pc == start + 2


def test_machine_runs_a_program_and_shows_registers_and_memory(bin_dir, tmp_path):
    (tmp_path / "p.asm").write_text(PROGRAM)
    p = subprocess.run([str(bin_dir / "c30as"), "-o", str(tmp_path / "p.out"), str(tmp_path / "p.asm")],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    m = c30lab.Machine(mode="functional")
    m.load(str(tmp_path / "p.out"))
    start, result = m.symbol("start"), m.symbol("result")
    assert m.pc == start and m.cycle == 0 and "result" in m.symbols()
    assert m.step() == "stepped" and m.pc != start and m.cycle > 0 and m.instructions == 1
    assert m.run_until(10_000) == "halted"
    assert m.get_float(0) == 3.75 and m.get("R0") == m.get_extended(0)[1]
    assert m.get("ar3") == 8 and m.registers()["AR3"] == 8 and set(_emu.REGISTER_NAMES) == set(m.registers())
    assert c30float.to_float64(m.read(result, 1))[0] == 3.75
    assert m.read(result, 1).dtype == np.uint32
    m.write(result, [0x12345678])
    assert int(m.read(result)[0]) == 0x12345678
    m.set_float(5, -0.1)
    assert abs(m.get_float(5) + 0.1) < 1e-10
    m.set_extended(6, 1, 0x40000000)
    assert m.get_float(6) == 3.0  # 1.5 * 2^1
    m.set("AR0", 0xABC)
    assert m.get("AR0") == 0xABC
    m.reset()
    assert m.pc == start and m.cycle == 0
    with pytest.raises(KeyError):
        m.get("R9")
    with pytest.raises(IndexError):
        m.get_float(8)
    with pytest.raises(ValueError):
        m.write(0x804000, [1])  # the mailbox: a device, not memory
    with pytest.raises(RuntimeError, match="no-such.out"):
        m.load(str(tmp_path / "no-such.out"))
    src = tmp_path / "obj.asm"  # an unlinked object: its first word would be the reset vector
    src.write_text("        .text\nstart:  ldi 1, r0\n        br $\n")
    subprocess.run([str(bin_dir / "c30as"), "-c", "-o", str(tmp_path / "p.obj"), str(src)], check=True)
    with pytest.raises(RuntimeError, match="not an executable but an object file"):
        m.load(str(tmp_path / "p.obj"))
    with pytest.raises(ValueError):
        c30lab.Machine(mode="fast")


def test_machine_addresses_are_24_bit_and_never_wrap():
    # The review's cases: each had wrapped silently to address 0 (or truncated the PC).
    m = c30lab.Machine(mode="functional")
    ram = 0x809800
    m.write(ram, [0x11111111])
    word0 = int(m.read(0)[0])
    for call, said in (
            (lambda: m.read(0xFFFFFF, 0x43), "67 words from address 0xffffff run past the end of the 24-bit "
                                             "address space (its last address is 0xffffff); only 1 fit from there"),
            (lambda: m.read(0x1000004, 1), "address 0x1000004 is outside the 24-bit address space (0x000000-0xffffff)"),
            (lambda: m.read(-1), "address -0x1 is outside the 24-bit address space"),
            (lambda: m.read(2**70), "address 0x400000000000000000 is outside"),
            (lambda: m.read(ram, -1), "count must be 0 or more, got -1"),
            (lambda: m.write(0xFFFFFF, [1, 2]), "2 words from address 0xffffff run past the end"),
            (lambda: m.write(0x1000000, []), "address 0x1000000 is outside"),
            (lambda: m.add_breakpoint(0x1000000), "address 0x1000000 is outside"),
    ):
        with pytest.raises(ValueError) as e:
            call()
        assert said in str(e.value)
    assert int(m.read(0)[0]) == word0 and int(m.read(ram)[0]) == 0x11111111  # nothing was written
    # The last word and an empty read at the end are fine; numpy integers are integers.
    assert m.read(0xFFFFFF, 1).shape == (1,) and m.read(0xFFFFFF, 0).shape == (0,)
    assert int(m.read(np.uint32(ram), np.int64(1))[0]) == 0x11111111
    with pytest.raises(TypeError, match="address must be an integer, not float"):
        m.read(1.5)


def test_machine_register_values_are_checked_against_the_register():
    m = c30lab.Machine(mode="functional")
    for name, value, said in (
            ("PC", 0x1234567, "PC holds a 24-bit address, 0x000000-0xffffff; got 0x1234567"),
            ("pc", 0x1000000, "PC holds a 24-bit address"),
            ("AR0", 2**32, "AR0 holds a 32-bit word, 0x00000000-0xffffffff; got 0x100000000"),
            ("R3", -1, "R3 holds a 32-bit word, 0x00000000-0xffffffff; got -0x1 (write a negative as its two's "
                       "complement, v & 0xffffffff)"),
    ):
        with pytest.raises(ValueError) as e:
            m.set(name, value)
        assert said in str(e.value)
    with pytest.raises(ValueError, match="PC holds a 24-bit address"):
        m.pc = 0x1000000
    m.set("PC", 0xFFFFFF)
    m.set("RC", 0xFFFFFFFF)
    assert m.pc == 0xFFFFFF and m.get("RC") == 0xFFFFFFFF
    m.pc = 0x40
    assert m.get("PC") == 0x40


def test_mailbox_words_cycles_and_floats_out_of_range_are_value_errors():
    # These raised nanobind's TypeError with a signature dump, or stored NaN as 0.
    m = c30lab.Machine(mode="functional")
    for call, said in ((lambda: m.post(-1, []), "type is a 32-bit word, 0x00000000-0xffffffff; got -0x1"),
                       (lambda: m.post(0x10, [1, 2**32]), "a message word is a 32-bit word, 0x00000000-0xffffffff; "
                                                          "got 0x100000000"),
                       (lambda: m.run_until(-5), "cycle must be 0 or more; got -5"),
                       (lambda: m.run_until_idle(-1), "limit must be 0 or more; got -1"),
                       (lambda: m.set_float(0, float("nan")), "no NaN or infinity"),
                       (lambda: m.set_float(0, float("-inf")), "no NaN or infinity")):
        with pytest.raises(ValueError) as e:
            call()
        assert said in str(e.value)
    with pytest.raises(TypeError, match="type must be an integer"):
        m.post("x", [])
    assert m.post(0xFFFFFFFF, [0, 0xFFFFFFFF]) == "accepted"
    m.set_float(1, 1e300)  # saturates, as the chip's arithmetic does
    assert m.get_extended(1) == (127, 0x7FFFFFFF)


@pytest.mark.parametrize("hz", [1e12, 0.5e6, 100e6 + 1, 0, -40e6, float("nan"), float("inf")])
def test_machine_clock_is_1_to_100_mhz_as_c30run_says(hz):
    with pytest.raises(ValueError, match="CLKIN must be from 1 MHz to 100 MHz"):
        c30lab.Machine(clkin_hz=hz)


def test_machine_clock_limits_are_accepted():
    assert c30lab.Machine(clkin_hz=1e6).clkin_hz == 1e6
    assert c30lab.Machine(clkin_hz=100e6).clkin_hz == 100e6


def test_installed_c30trace_replays_in_a_checkout_and_from_anywhere(firmware, bin_dir, tmp_path):
    # The installed entry point (.venv/bin/c30trace), as the review ran it: in a checkout
    # whose build/bin holds c30replay it finds that one; elsewhere the package's own checkout's.
    script = pathlib.Path(sys.executable).parent / "c30trace"
    if not script.is_file():
        pytest.fail(f"{script} is missing: run `bash .ci/setup.sh` (it does `pip install .`)", pytrace=False)
    checkout = tmp_path / "checkout"
    (checkout / "build" / "bin").mkdir(parents=True)
    (checkout / "build" / "bin" / "c30replay").symlink_to(bin_dir / "c30replay")
    env = {k: v for k, v in os.environ.items() if k not in ("C30_BIN", "PYTHONPATH")}
    env["PATH"] = "/usr/bin:/bin"
    trace = ROOT / "traces" / "scara_pid_5kg_A.log"
    p = subprocess.run([str(script), "replay", str(trace), "--firmware", str(firmware), "-q"], cwd=checkout,
                       env=env, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    own = pathlib.Path(_emu.source_dir) / "build" / "bin" / "c30replay"
    (tmp_path / "elsewhere").mkdir()
    p = subprocess.run([str(script), "replay", str(trace), "--firmware", str(firmware), "-q"],
                       cwd=tmp_path / "elsewhere", env=env, capture_output=True, text=True, timeout=120)
    if own.is_file():
        assert p.returncode == 0, p.stderr
    else:
        assert p.returncode == 2 and str(own) in p.stderr and "--c30replay PATH" in p.stderr


def test_mailbox_host_api_posts_and_takes_replies_with_cycles(echo):
    m = c30lab.Machine()
    m.load(str(echo))
    assert m.run_until_idle(100_000) == "cycle_limit" and m.sleeping
    assert m.run_until(5000) == "cycle_limit" and m.cycle == 5000  # IDLE fast-forward lands on the cycle
    q = np.zeros(20)
    q[0], q[15] = 0.75, -2.0
    words = np.concatenate([[7], c30float.from_float64(q)]).astype(np.uint32)
    assert m.post(protocol.MSG_SAMPLE, words) == "accepted"
    assert m.post(protocol.MSG_SAMPLE, words) == "overrun"  # inbound depth 1, the DSP has not run
    assert m.overruns() == [("inbound", 5000, protocol.MSG_SAMPLE, 1)]
    assert m.post(1, list(range(65))) == "too_long"
    m.run_until_idle(m.cycle + 100_000)
    (r,) = m.take_replies()
    assert (r.type, r.sequence, len(r.words), r.words[0]) == (protocol.MSG_TORQUE, 0, 6, 7)
    assert 5000 < r.cycle <= m.cycle
    assert list(c30float.to_float64(np.array(r.words[1:5], dtype=np.uint32))) == [1.5, 0.0, 0.0, -4.0]
    assert m.take_replies() == []


def test_run_experiment_gives_numpy_rows_equal_to_the_run_folder(firmware, tmp_path):
    cfg = ROOT / "host" / "experiments" / "scara_adaptive_5kg.toml"
    sets = ["experiment.duration=0.05", "report.plots=false", "report.profile=false", "report.capture=false"]
    ex = c30lab.run_experiment(cfg, overrides=sets, out_dir=tmp_path / "run", firmware=firmware)
    run = ex.runs["adaptive"]
    s = run.samples
    assert s.dtype == L.SAMPLE_DTYPE and len(s) == 50 and s["q"].shape == (50, 4)
    assert run.summary["samples"] == 50 and run.cycles_per_sample == 20000 and not run.diverged
    assert "duration = 0.05" in ex.config and "samples.csv" in " ".join(ex.files)
    with open(tmp_path / "run" / "adaptive" / "samples.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 50
    assert np.allclose([float(r["t"]) for r in rows], s["t"], rtol=0, atol=1e-15)
    tau_col = next(k for k in rows[0] if k.startswith("tau"))
    assert np.allclose([float(r[tau_col]) for r in rows], s["tau"][:, 0], rtol=1e-15, atol=0)
    # No folder: the same numbers (the loop is deterministic).
    again = L.run_experiment(cfg, overrides=sets, firmware=firmware).runs["adaptive"].samples
    assert np.array_equal(again, s)


def test_run_experiment_takes_a_dict_and_reports_bad_configs(tmp_path):
    cfg = {"experiment": {"duration": 0.02, "controllers": ["pid"]}, "dsp": {"link": "native"},
           "report": {"plots": False, "profile": False}}
    ex = L.run_experiment(cfg)
    assert list(ex.runs) == ["pid"] and ex.runs["pid"].link == "native" and len(ex.runs["pid"].samples) == 20
    assert 'link = "native"' in L.resolve_config(cfg) or "link = 'native'" in L.resolve_config(cfg)
    # a dict has no lines: its errors name the key, not a position in its TOML rendering
    with pytest.raises(RuntimeError, match=r"^<dict>: unknown key 'duraton' in \[experiment\]$"):
        L.run_experiment({"experiment": {"duraton": 1.0}})
    with pytest.raises(RuntimeError, match=r"^<dict>: plant.payload must be a number$"):
        L.resolve_config({"plant": {"payload": "x"}})
    # a path with '=' in it is still a path; one override may be a string; an empty config is refused
    (tmp_path / "payload=2.toml").write_text("[plant]\npayload = 2.0\n")
    assert "payload = 2" in L.resolve_config(str(tmp_path / "payload=2.toml"))
    assert "payload = 3" in L.resolve_config(str(tmp_path / "payload=2.toml"), overrides="plant.payload=3")
    with pytest.raises(ValueError, match="config is empty"):
        L.resolve_config("")
    with pytest.raises(RuntimeError, match="no such firmware"):
        L.run_experiment({"experiment": {"duration": 0.01}}, firmware=tmp_path / "none.out")


def test_traces_read_into_structured_arrays_from_the_package():
    t = c30lab.read_trace(ROOT / "traces" / "scara_pid_5kg_A.log")
    assert t.has_sidecar and t.messages.dtype.names[:3] == ("direction", "rejected", "type")
    torque = t.signals("TORQUE")
    assert len(torque) == 3000 and torque["tau0"].dtype == np.float64
    assert isinstance(t, c30lab.Trace)


# ---- the bridge ----

class Served:
    """A Bridge on a virtual bus, served by a thread for the test's host."""

    def __init__(self, firmware, channel, **kw):
        self.machine = c30lab.Machine()
        self.machine.load(str(firmware))
        self.dsp_bus = bridge.open_bus("virtual", channel)
        self.host_bus = bridge.open_bus("virtual", channel)
        self.bridge = bridge.Bridge(self.machine, self.dsp_bus, firmware_path=str(firmware), **kw)
        self._stop = False
        self.error = None
        self._thread = threading.Thread(target=self._serve, daemon=True)
        self._thread.start()

    def _serve(self):
        try:
            while not self._stop:
                msg = self.dsp_bus.recv(0.05)
                if msg is not None:
                    self.bridge.handle(msg)
        except Exception as e:  # reported by close()
            self.error = e

    def close(self):
        self._stop = True
        self._thread.join(10)
        self.dsp_bus.shutdown()
        self.host_bus.shutdown()
        if self.error:
            raise self.error


def test_bridge_a_python_plant_closes_the_loop_over_a_virtual_bus(firmware, tmp_path, bin_dir):
    s = Served(firmware, f"c30-{uuid.uuid4().hex[:8]}", period_cycles=20000)
    try:
        r = bus_host.run_plant(bus_host.BusHost(s.host_bus, timeout=10), samples=300)
    finally:
        s.close()
    assert r["status"].max() == 0 and np.all(r["rms_error"] < [0.02, 0.05, 0.005, 0.1])  # index 2: the prismatic joint, in m
    # The DSP's torques are the PID law on the posted values (C30 single precision).
    sums = np.cumsum(r["qr"] - r["q"], axis=0)
    kp, kit, kd = r["gains"].T
    expect = kp * (r["qr"] - r["q"]) + kit * sums + kd * (r["qrd"] - r["qd"])
    assert np.allclose(r["tau"], expect, rtol=1e-4, atol=1e-3)
    # Its capture is a c30lab trace with exact cycles, which replays identically.
    cap = s.bridge.write_capture(tmp_path / "bridge.log")
    t = c30lab.read_trace(cap, require_sidecar=True)
    samples = t.signals("SAMPLE")
    assert len(samples) == 300 and np.all(np.diff(samples["cycle"].astype(np.int64)) == 20000)
    p = subprocess.run([str(bin_dir / "c30replay"), str(cap), "--firmware", str(firmware)], capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 0 and "result: identical" in p.stdout, p.stdout + p.stderr


def test_bridge_fed_recorded_scara_samples_answers_the_recorded_torques(firmware):
    t = c30lab.read_trace(ROOT / "traces" / "scara_adaptive_5kg_A.log")
    m = t.messages
    h2d = m[m["direction"] == protocol.H2D][:200]
    recorded = [w["words"][:6] for w in m[(m["direction"] == protocol.D2H) & (m["type"] == protocol.MSG_TORQUE)]]
    s = Served(firmware, f"c30-{uuid.uuid4().hex[:8]}", period_cycles=20000)
    try:
        host = bus_host.BusHost(s.host_bus, timeout=10)
        got = []
        for msg in h2d:
            reply = protocol.MSG_TORQUE if msg["type"] == protocol.MSG_SAMPLE else protocol.MSG_ACK
            got.append((reply, host.request(int(msg["type"]), msg["words"][: msg["nwords"]], reply)))
    finally:
        s.close()
    torques = [w for kind, w in got if kind == protocol.MSG_TORQUE]
    assert len(torques) > 150
    for k, w in enumerate(torques):
        assert np.array_equal(w, recorded[k]), f"TORQUE {k} differs"
    assert s.bridge.rejected_posts == 0


def test_bridge_realtime_paces_emulated_time_to_the_wall_clock(firmware):
    period = 100_000  # 5 ms of emulated time; an unpaced RESET round trip took 0.1-1 ms here, under load too
    s = Served(firmware, f"c30-{uuid.uuid4().hex[:8]}", period_cycles=period, realtime=True)
    try:
        host = bus_host.BusHost(s.host_bus, timeout=10)
        answered = []
        for k in range(40):
            host.request(protocol.MSG_RESET, [], protocol.MSG_ACK)
            answered.append(time.monotonic())
    finally:
        s.close()
    # The bridge paces from the end of its construction (pacing_origin). Post k is k periods of emulated
    # time after the first, so it is made no earlier than k periods after that, and answered
    # later still (1 us for rounding). A clock the test read after the construction started
    # late whenever the test thread was descheduled there (by up to 34 ms under load) and failed.
    step, wall0 = period * s.machine.cycle_seconds, s.bridge.pacing_origin
    early = [(k, round((t - wall0) * 1e3, 3)) for k, t in enumerate(answered) if t < wall0 + k * step - 1e-6]
    assert s.bridge.posts == 40 and not early, f"answered before its time (post, ms since the start): {early[:5]}"


def test_bridge_reports_host_messages_lost_on_the_bus(firmware, capfd):
    # Sequences 0, 1, then 4: two messages never arrived (a UDP buffer that overflowed, say).
    def fed(sequences):
        m = c30lab.Machine()
        m.load(str(firmware))
        bus = bridge.open_bus("virtual", f"c30-{uuid.uuid4().hex[:8]}")
        try:
            b = bridge.Bridge(m, bus, period_cycles=20000)
            for seq in sequences:
                for f in bridge.frames_for(protocol.H2D, False, protocol.MSG_RESET, [], seq):
                    b.handle(f)
        finally:
            bus.shutdown()
        return b

    b = fed((0, 1, 4, 5))
    assert b.posts == 4 and b.lost_messages == 2
    assert [(e, r) for _, e, r in b.sequence_gaps] == [(2, 4)]
    assert "2 host message(s) lost before cycle" in capfd.readouterr().err
    b = fed((1022, 1023, 1024, 1025))  # across the wrap at 1024 nothing is lost
    assert b.lost_messages == 0 and not b.sequence_gaps
    b = fed((0, 0, 0))  # a host that does not number (sequence bits 0): told once, nothing counted
    assert b.lost_messages == 0 and "does not number its messages" in capfd.readouterr().err


def test_bridge_frame_mapping_and_bad_frames():
    import can

    frames = bridge.frames_for(protocol.H2D, False, protocol.MSG_SAMPLE, np.arange(21, dtype=np.uint32), 1029)
    assert [f.arbitration_id for f in frames] == [0x00815000 + 5, 0x00815400 + 5]
    assert [len(f.data) for f in frames] == [64, 20] and all(f.is_fd and f.is_extended_id for f in frames)
    a = bridge.Assembler(protocol.H2D)
    assert a.feed(frames[0]) is None
    rej, mtype, words, seq = a.feed(frames[1])
    assert (rej, mtype, seq) == (False, protocol.MSG_SAMPLE, 5) and list(words) == list(range(21))
    with pytest.raises(bridge.BridgeError, match="continue"):
        bridge.Assembler(protocol.H2D).feed(frames[1])
    bad = can.Message(arbitration_id=0x00815000, is_extended_id=True, is_fd=True, data=bytes(12))
    with pytest.raises(bridge.BridgeError, match="data bytes"):
        bridge.Assembler(protocol.H2D).feed(bad)
    with pytest.raises(bridge.BridgeError, match="extended"):
        bridge.Assembler(protocol.H2D).feed(can.Message(arbitration_id=0x10, is_extended_id=False))
    assert bridge.Assembler(protocol.H2D).feed(bridge.frames_for(protocol.D2H, False, 0x20, [1] * 6, 0)[0]) is None


def test_bridge_cli_help_and_bad_firmware(tmp_path):
    p = subprocess.run([PY, "-m", "c30lab.bridge", "--help"], capture_output=True, text=True, env=ENV, timeout=60)
    assert p.returncode == 0 and "--interface" in p.stdout and "--realtime" in p.stdout
    (tmp_path / "x.out").write_bytes(b"not coff")
    p = subprocess.run([PY, "-m", "c30lab.bridge", "--firmware", str(tmp_path / "x.out")], capture_output=True,
                       text=True, env=ENV, timeout=60)
    assert p.returncode == 2 and "c30bridge: error:" in p.stderr


@pytest.mark.parametrize("args, said", [
    (["--interface", "nosuch"], "cannot open the nosuch bus"),
    (["--clkin", "0"], "--clkin 0.0: expected a CLKIN from 1 MHz to 100 MHz"),
    (["--clkin", "1e12"], "--clkin 1000000000000.0: expected a CLKIN from 1 MHz to 100 MHz"),
    (["--period", "-1"], "--period -1.0: expected 0 or more seconds"),
    (["--period", "nan"], "--period nan: expected 0 or more seconds"),
    (["--max-messages", "0"], "--max-messages 0: expected at least 1"),
])
def test_bridge_cli_bad_options_exit_2_with_a_message(firmware, args, said):
    p = subprocess.run([PY, "-m", "c30lab.bridge", "--firmware", str(firmware), *args], capture_output=True,
                       text=True, env=ENV, timeout=60)
    assert p.returncode == 2 and said in p.stderr and "Traceback" not in p.stderr, p.stderr


@pytest.mark.parametrize("capture, said", [
    ("victim.out", "expected a trace name ending in .log or .log.gz"),
    ("nosuch/x.log", "no folder nosuch"),
    ("fw.log", "is the firmware: refusing to overwrite it"),
    ("fw.json.log", None),  # its sidecar fw.json.json is not the firmware: accepted (it fails on the bus instead)
])
def test_bridge_refuses_a_capture_it_could_not_write_before_serving(firmware, tmp_path, capture, said):
    # The firmware copied under names a capture could take: nothing may be written over it,
    # and a capture that cannot be written is refused before the session, not lost after it.
    import shutil
    shutil.copy(firmware, tmp_path / "victim.out")
    shutil.copy(firmware, tmp_path / "fw.log")
    fw = tmp_path / ("fw.log" if capture == "fw.log" else "victim.out")
    before = fw.read_bytes()
    p = subprocess.run([PY, "-m", "c30lab.bridge", "--firmware", str(fw), "--interface", "nosuch",
                        "--capture", capture], capture_output=True, text=True, env=ENV, timeout=60, cwd=tmp_path)
    assert p.returncode == 2 and "Traceback" not in p.stderr, p.stderr
    assert (said or "cannot open the nosuch bus") in p.stderr
    assert fw.read_bytes() == before


@pytest.mark.parametrize("how", ["SIGTERM", "SIGINT while ignored at start"])
def test_the_bridge_stops_on_a_signal_and_still_writes_its_capture(firmware, tmp_path, how):
    # `kill PID` ends it like its limits do; so does SIGINT for a background job, which
    # starts with SIGINT ignored. Either way the capture is written and the exit is 0.
    import signal

    ignore_int = how.startswith("SIGINT")
    cap = tmp_path / "cap.log"
    p = subprocess.Popen([PY, "-m", "c30lab.bridge", "--firmware", str(firmware), "--interface", "virtual",
                          "--capture", str(cap)], stderr=subprocess.PIPE, text=True, env=ENV,
                         preexec_fn=(lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)) if ignore_int else None)
    try:
        line = p.stderr.readline()  # "c30bridge: ... DSP asleep at cycle N": serving
        assert "DSP asleep" in line, line
        p.send_signal(signal.SIGINT if ignore_int else signal.SIGTERM)
        _, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    assert "0 messages posted" in err
    assert cap.exists() and cap.with_suffix(".json").exists()


# ---- across processes: udp_multicast in a private network namespace ----

@pytest.fixture
def netns():
    if shutil.which("ip") is None:
        pytest.skip("no `ip` command (iproute2) to make a network namespace")
    name = f"c30lab-{os.getpid()}-{uuid.uuid4().hex[:6]}"
    p = subprocess.run(["ip", "netns", "add", name], capture_output=True, text=True)
    if p.returncode != 0:
        pytest.skip(f"`ip netns add` is not permitted here ({p.stderr.strip()}): the cross-process bridge test "
                    "needs a private network namespace")
    try:
        for cmd in (["ip", "link", "set", "lo", "up"], ["ip", "link", "set", "lo", "multicast", "on"],
                    ["ip", "route", "add", "224.0.0.0/4", "dev", "lo"]):
            subprocess.run(["ip", "netns", "exec", name, *cmd], check=True, capture_output=True)
        yield name
    finally:
        subprocess.run(["ip", "netns", "del", name], capture_output=True)


def _wait_for(proc, stream, pattern, timeout):
    """Reads the pipe `stream` of `proc` until its output matches `pattern`. Fails after
    `timeout` seconds, or when the process closes the pipe (exits) first; never blocks longer."""
    fd, seen, end = stream.fileno(), b"", time.monotonic() + timeout
    while not re.search(pattern.encode(), seen):
        left = end - time.monotonic()
        if left <= 0 or not select.select([fd], [], [], left)[0]:
            raise AssertionError(f"no '{pattern}' within {timeout} s: {seen.decode(errors='replace')}")
        chunk = os.read(fd, 4096)
        if not chunk:
            raise AssertionError(f"exited ({proc.wait(10)}) before '{pattern}': {seen.decode(errors='replace')}")
        seen += chunk
    return seen.decode(errors="replace")


def _popen_interruptible(cmd, **kwargs):
    """Popen whose child starts with SIGINT at its default action, so that Python in it makes
    SIGINT a KeyboardInterrupt: the bridge then writes its capture and can.logger its log. An
    ignored signal stays ignored across fork and exec (a handled one is reset to the default):
    a pytest started in the background by a non-interactive shell ignores SIGINT, and so did its
    children, which the test could then not stop."""
    if signal.getsignal(signal.SIGINT) != signal.SIG_IGN:
        return subprocess.Popen(cmd, **kwargs)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        return subprocess.Popen(cmd, **kwargs)
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def _stop(proc, name, timeout):
    """SIGINT; the process must then end by itself, with status 0, within `timeout` seconds.
    Killing it would lose what it has not written yet, so that fails the test instead."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        code = proc.wait(timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        raise AssertionError(f"{name} did not stop within {timeout} s of SIGINT (killed; its output is "
                             "incomplete)") from None
    assert code == 0, f"{name} exited with status {code}"


def _udp_socket(pid):
    """(bytes queued, datagrams dropped) of the UDP socket of process `pid`, from /proc/PID/net/udp
    (the table of the process's own network namespace) and the socket's inode."""
    inodes = set()
    for fd in pathlib.Path(f"/proc/{pid}/fd").iterdir():
        try:
            target = os.readlink(fd)
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(target[len("socket:["):-1])
    for line in pathlib.Path(f"/proc/{pid}/net/udp").read_text().splitlines()[1:]:
        f = line.split()  # sl local rem st tx_queue:rx_queue tr:when retrnsmt uid timeout inode ref pointer drops
        if f[9] in inodes:
            return int(f[4].split(":")[1], 16), int(f[12])
    raise AssertionError(f"process {pid} has no UDP socket")


def _wait_drained(pid, timeout):
    """Waits until process `pid` has read every datagram queued on its socket and sleeps waiting
    for more (queue empty, process asleep, three times in a row 20 ms apart). Returns the
    datagrams the kernel dropped for it because its receive buffer was full."""
    end, idle = time.monotonic() + timeout, 0
    while idle < 3:
        if time.monotonic() > end:
            raise AssertionError(f"process {pid} did not read its queued datagrams within {timeout} s")
        time.sleep(0.02)
        queued, drops = _udp_socket(pid)
        state = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        idle = idle + 1 if queued == 0 and state == "S" else 0
    return drops


def _frames(log):
    """The frames of a candump -L log as {direction: sorted [(id, data hex)]} (the watcher
    marks FD frames with the BRS flag and appends R; the capture does not)."""
    out = {protocol.H2D: [], protocol.D2H: []}
    for can_id, data in re.findall(r"^\(\S+\) \S+ ([0-9A-F]{8})##[0-9A-F]([0-9A-F]*)", log.read_text(), re.M):
        out[int(can_id, 16) >> 28 & 1].append((can_id, data))
    return {d: sorted(v) for d, v in out.items()}


def test_bridge_across_processes_over_udp_multicast(netns, firmware, tmp_path):
    inns = ["ip", "netns", "exec", netns]
    procs = []
    try:
        # The watcher first: can.logger prints "Can Logger" once its bus is open (socket bound,
        # group joined). The bridge only answers, so the bus is silent until the host starts.
        watch = _popen_interruptible([*inns, PY, "-m", "can.logger", "-i", "udp_multicast", "-c", "239.74.163.2",
                                      "--fd", "-f", str(tmp_path / "watch.log")], stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, env=dict(ENV, PYTHONUNBUFFERED="1"))
        procs.append(watch)
        _wait_for(watch, watch.stdout, "Can Logger", 60)
        assert _udp_socket(watch.pid) == (0, 0)
        bridge_p = _popen_interruptible([*inns, PY, "-m", "c30lab.bridge", "--firmware", str(firmware),
                                         "--interface", "udp_multicast", "--period", "1e-3", "--idle-timeout", "20",
                                         "--duration", "90", "--capture", str(tmp_path / "udp.log")],
                                        stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, env=ENV)
        procs.append(bridge_p)
        _wait_for(bridge_p, bridge_p.stderr, "DSP asleep", 60)
        host = subprocess.run([*inns, PY, "-m", "c30lab.bus_host", "--interface", "udp_multicast", "--samples",
                               "150"], capture_output=True, text=True, env=ENV, timeout=120)
        assert host.returncode == 0, host.stderr
        assert '"status_bits": 0' in host.stdout
        _stop(bridge_p, "the bridge", 30)
        # can.logger stops reading at SIGINT: it gets it only once every datagram is read.
        drops = _wait_drained(watch.pid, 30)
        _stop(watch, "can.logger", 30)
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
            for stream in (p.stdout, p.stderr):
                if stream is not None:
                    stream.close()
    t = c30lab.read_trace(tmp_path / "udp.log", require_sidecar=True)
    assert len(t.signals("SAMPLE")) == 150 and len(t.signals("TORQUE")) == 150
    assert drops == 0, f"the kernel dropped {drops} datagrams for can.logger: its receive buffer was full"
    # can.logger saw every frame of the bridge's capture, with its data, and nothing else:
    # 5 CONFIG/RESET + 150 SAMPLE (2 frames each), and the 155 replies.
    sent, seen = _frames(tmp_path / "udp.log"), _frames(tmp_path / "watch.log")
    assert [len(sent[protocol.H2D]), len(sent[protocol.D2H])] == [305, 155]
    for d in (protocol.H2D, protocol.D2H):
        missing = [i for i, _ in sorted(set(sent[d]) - set(seen[d]))]
        extra = [i for i, _ in sorted(set(seen[d]) - set(sent[d]))]
        assert seen[d] == sent[d], (f"direction {d}: can.logger saw {len(seen[d])} frames, the capture has "
                                    f"{len(sent[d])}; missing {missing[:10]}, not in the capture {extra[:10]}")


# ---- a foreign CAN log through a mapping file (c30trace map) ----

DRIVE_DBC = """VERSION ""

NS_ :

BS_:

BU_: DRIVE

BO_ 257 JointState: 8 DRIVE
 SG_ pos1 : 0|16@1- (0.001,0) [-32|32] "rad" Vector__XXX
 SG_ pos2 : 16|16@1- (0.001,0) [-32|32] "rad" Vector__XXX
 SG_ pos3 : 32|16@1- (0.0001,0) [-3|3] "m" Vector__XXX
 SG_ pos4 : 48|16@1- (0.001,0) [-32|32] "rad" Vector__XXX

BO_ 258 JointVel: 8 DRIVE
 SG_ vel1 : 0|16@1- (0.01,0) [-300|300] "rad/s" Vector__XXX
 SG_ vel2 : 16|16@1- (0.01,0) [-300|300] "rad/s" Vector__XXX
 SG_ vel3 : 32|16@1- (0.001,0) [-30|30] "m/s" Vector__XXX
 SG_ vel4 : 48|16@1- (0.01,0) [-300|300] "rad/s" Vector__XXX
"""

GAINS = (100.0, 0.25, 10.0)


def _mapping_text():
    words = "\n".join(f'q{j} = "JointState.pos{j + 1}"\nqd{j} = {{ signal = "JointVel.vel{j + 1}", scale = 1.0 }}'
                      for j in range(4))
    prelude = "".join(f"""
[[prelude]]
message = "CONFIG_PID"
words = {{ joint = {j}, kind = 2, Kp = {GAINS[0]}, KiT = {GAINS[1]}, Kd = {GAINS[2]}, clamp = 0.0 }}
""" for j in range(4))
    return f'dbc = "drive.dbc"\nmessage = "SAMPLE"\ntrigger = "JointState"\n[words]\n{words}\nqr0 = 0.0\n' + \
        prelude + '\n[[prelude]]\nmessage = "RESET"\n'


@pytest.fixture
def drive_log(tmp_path):
    (tmp_path / "drive.dbc").write_text(DRIVE_DBC)
    (tmp_path / "map.toml").write_text(_mapping_text())
    rng = np.random.default_rng(7)
    pos = rng.integers(-2000, 2000, size=(40, 4))
    vel = rng.integers(-500, 500, size=(40, 4))
    lines = []
    for k in range(40):
        t = 1_765_000_000_000_000 + k * 1000
        def put(us, can_id, vals):
            lines.append(f"({us // 10**6}.{us % 10**6:06d}) can0 {can_id}#"
                         f"{np.asarray(vals, dtype='<i2').tobytes().hex().upper()}")
        put(t, "102", vel[k])
        if k % 10 == 3:
            lines.append(f"({(t + 50) // 10**6}.{(t + 50) % 10**6:06d}) can0 7FF#0102")  # not in the DBC
        put(t + 100, "101", pos[k])
    (tmp_path / "drive.log").write_text("\n".join(lines) + "\n")
    q = pos * np.array([1e-3, 1e-3, 1e-4, 1e-3])  # the third joint is prismatic (m, m/s)
    qd = vel * np.array([1e-2, 1e-2, 1e-3, 1e-2])
    return tmp_path, q, qd


def c30trace(*args):
    return subprocess.run([PY, "-m", "c30lab.trace_cli", *map(str, args)], capture_output=True, text=True,
                          env=ENV, timeout=120)


def test_map_turns_a_foreign_candump_log_into_samples_the_firmware_answers(drive_log, firmware, bin_dir):
    d, q, qd = drive_log
    p = c30trace("map", d / "drive.log", "--mapping", d / "map.toml", "-o", d / "run.log", "--firmware", firmware)
    assert p.returncode == 0, p.stderr
    assert "4 with IDs not in drive.dbc" in p.stdout and "SAMPLE: 40 written" in p.stdout
    t = c30lab.read_trace(d / "run.log", require_sidecar=True)
    s, tq = t.signals("SAMPLE"), t.signals("TORQUE")
    assert len(s) == 40 and len(tq) == 40 and len(t.signals("ACK")) == 5
    assert list(s["index"]) == list(range(40)) and np.all(np.diff(s["cycle"].astype(np.int64)) == 20000)
    assert np.allclose(s["q0"], q[:, 0], atol=1e-6) and np.allclose(s["qd3"], qd[:, 3], atol=1e-6)
    kp, kit, kd = GAINS
    expect = -kp * q - kit * np.cumsum(q, axis=0) - kd * qd
    got = np.stack([tq[f"tau{j}"] for j in range(4)], axis=1)
    assert np.allclose(got, expect, rtol=1e-5, atol=1e-5) and np.all(tq["status"] == 0)
    # The recorded run replays identically; the host-only conversion gives the same host messages.
    r = subprocess.run([str(bin_dir / "c30replay"), str(d / "run.log"), "--firmware", str(firmware)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    p = c30trace("map", d / "drive.log", "--mapping", d / "map.toml", "-o", d / "host.log")
    assert p.returncode == 0, p.stderr
    assert f"wrote {d / 'host.log'} and {d / 'host.json'}" in p.stdout  # the sidecar with its folder
    h = c30lab.read_trace(d / "host.log").messages
    full = t.messages[t.messages["direction"] == 0]
    assert np.array_equal(h["words"], full["words"]) and np.array_equal(h["cycle"], full["cycle"])


def test_map_reports_bad_input_with_lines_and_keys(drive_log):
    d, _, _ = drive_log
    p = c30trace("map", d / "drive.log", "--mapping", d / "map.toml", "-o", d / "x.log", "--strict")
    assert p.returncode == 2 and "drive.log:" in p.stderr and "0x7FF is not in drive.dbc" in p.stderr
    text = (d / "drive.log").read_text().splitlines()
    text[5] = "(1765000000.000000) can0 101#00"
    (d / "bad.log").write_text("\n".join(text) + "\n")
    p = c30trace("map", d / "bad.log", "--mapping", d / "map.toml", "-o", d / "x.log")
    assert p.returncode == 2 and re.search(r"bad\.log:6: timestamp before", p.stderr), p.stderr
    text[5] = "garbage"
    (d / "bad.log").write_text("\n".join(text) + "\n")
    p = c30trace("map", d / "bad.log", "--mapping", d / "map.toml", "-o", d / "x.log")
    assert p.returncode == 2 and "bad.log:6: not a candump line" in p.stderr
    (d / "m2.toml").write_text(_mapping_text().replace("q0 =", "q9 ="))
    p = c30trace("map", d / "drive.log", "--mapping", d / "m2.toml", "-o", d / "x.log")
    assert p.returncode == 2 and "words.q9: SAMPLE has no word 'q9'" in p.stderr
    (d / "m3.toml").write_text(_mapping_text().replace("JointState.pos2", "JointState.pos7"))
    p = c30trace("map", d / "drive.log", "--mapping", d / "m3.toml", "-o", d / "x.log")
    assert p.returncode == 2 and "has no signal 'pos7'" in p.stderr


def test_map_writes_only_a_trace_and_never_over_its_inputs(drive_log):
    d, _, _ = drive_log
    before = (d / "drive.log").read_bytes()
    for out, said in ((d / "drive.log", "would overwrite the input"), (d / "map.log", None),
                      (d / "o.asc", "name it X.log or X.log.gz"), (d / "o.csv", "name it X.log or X.log.gz"),
                      (d / "o", "name it X.log or X.log.gz")):
        p = c30trace("map", d / "drive.log", "--mapping", d / "map.toml", "-o", out)
        if said is None:  # map.log's sidecar would be map.json, not map.toml: fine
            assert p.returncode == 0, p.stderr
            continue
        assert p.returncode == 2 and said in p.stderr and "Traceback" not in p.stderr, (out, p.stderr)
        assert not out.exists() or out == d / "drive.log"
    assert (d / "drive.log").read_bytes() == before
    (d / "foreign.log").write_bytes(before)
    p = c30trace("map", d / "foreign.log", "--mapping", d / "map.toml", "-o", d / "sub" / ".." / "foreign.log")
    assert p.returncode == 2 and "would overwrite the input" in p.stderr
    assert (d / "foreign.log").read_bytes() == before


def test_map_mode_is_recorded_with_or_without_firmware(drive_log):
    d, _, _ = drive_log
    p = c30trace("map", d / "drive.log", "--mapping", d / "map.toml", "-o", d / "f.log", "--mode", "functional")
    assert p.returncode == 0, p.stderr
    assert c30lab.read_trace(d / "f.log", require_sidecar=True).sidecar["machine"]["mode"] == "functional"
    p = c30trace("map", "--help")
    assert p.returncode == 0 and "the emulator mode the sidecar records" in p.stdout


def test_map_reads_the_foreign_log_as_strictly_as_a_trace(drive_log):
    d, _, _ = drive_log
    text = (d / "drive.log").read_text()
    lines = text.splitlines(keepends=True)

    def mapped(body, *more):
        (d / "in.log").write_bytes(body.encode() if isinstance(body, str) else body)
        return c30trace("map", d / "in.log", "--mapping", d / "map.toml", "-o", d / "o.log", *more)

    for body, said in ((text[:-1], f"in.log:{len(lines)}: truncated line"),
                       (text.replace("\n", "\r\n", 1), "in.log:1: carriage return"),
                       ("".join(lines[:3]) + "\n" + "".join(lines[3:]), "in.log:4: empty line"),
                       (" " + text, "in.log:1: not a candump line"),
                       ("", "in.log: empty log: no frames to map"),
                       (lines[0] + "(1765000000.000500) can0 101##1R\n", "in.log:2: a remote frame with CAN FD flags"),
                       (lines[0] + "(1765000000.000500) can0 3FFFFFFF#00\n", "in.log:2: unknown ID 3FFFFFFF"),
                       (lines[0] + "(1765000000.000500) can0 101#" + "00" * 9 + "\n", "in.log:2: 9 data bytes"),
                       (lines[0].encode() + b"\xe9\n", "in.log:2: non-ASCII byte")):
        p = mapped(body)
        assert p.returncode == 2 and said in p.stderr and "Traceback" not in p.stderr, (body[:80], p.stderr)
    # Remote frames carry no signals: counted and said (an error with --strict), not skipped silently.
    body = lines[0] + "(1765000000.000050) can0 101#R\n" + "".join(lines[1:])
    p = mapped(body)
    assert p.returncode == 0 and "1 remote frames (no signals; skipped, counted)" in p.stdout, p.stdout + p.stderr
    p = mapped(body, "--strict")
    assert p.returncode == 2 and "in.log:2: remote frame (ID 0x101)" in p.stderr
    # Frames, but no trigger after every signal: the trace is the prelude only, and that is said.
    p = mapped("".join(l for l in lines if " 101#" not in l))
    assert p.returncode == 0 and "the trace holds the prelude only" in p.stderr


def test_map_checks_numbers_and_says_when_the_firmware_refused_a_message(firmware, tmp_path):
    d = ROOT / "traces" / "foreign"
    shipped = (d / "drive_map.toml").read_text()
    (tmp_path / "drive.dbc").write_bytes((d / "drive.dbc").read_bytes())

    def mapped(text, *more):
        (tmp_path / "m.toml").write_text(text)
        return c30trace("map", d / "drive.log", "--mapping", tmp_path / "m.toml", "-o", tmp_path / "o.log", *more)

    for old, new, said in (("Kp = 100.0", 'Kp = "abc"', "prelude[0].Kp: 'abc' is not a finite number"),
                           ("qr0 = 0.0", "qr0 = 1e50", "words.qr0: 1e+50 is beyond the C30 single-precision range"),
                           ("qr0 = 0.0", "qr0 = nan", "words.qr0: nan is not a finite number"),
                           ("scale = 1.0", 'scale = "x"', "words.qd3.scale: 'x' is not a finite number"),
                           ('trigger = "JointState"', 'trigger = "JointState"\nclkin_hz = 0',
                            "clkin_hz: 0 is outside 1 MHz to 100 MHz (1000000 to 100000000)"),
                           ('trigger = "JointState"', 'trigger = "JointState"\nclkin_hz = 5e8',
                            "clkin_hz: 500000000 is outside 1 MHz to 100 MHz (1000000 to 100000000)"),
                           ('trigger = "JointState"', 'trigger = "JointState"\nclkin_hz = 40000000.5',
                            "clkin_hz: 40000000.5 is not a whole number >= 0"),
                           ("joint = 0,", "joint = 0.5,", "prelude[0].joint: 0.5 is not a whole number (the word is an "
                                                          "integer)"),
                           ('trigger = "JointState"', 'trigger = "JointState"\nclkin_hz = 1000',
                            "clkin_hz: 1000 is outside 1 MHz to 100 MHz (1000000 to 100000000)")):
        p = mapped(shipped.replace(old, new, 1))
        assert p.returncode == 2 and said in p.stderr and "Traceback" not in p.stderr, (new, p.stderr)
    # A whole clock written as a float is the same clock.
    p = mapped(shipped.replace('trigger = "JointState"', 'trigger = "JointState"\nclkin_hz = 40000000.0', 1))
    assert p.returncode == 0, p.stderr
    # A CONFIG for joint 7: the firmware answers BAD_JOINT; the trace is written, and that is said.
    p = mapped(shipped.replace("joint = 0,", "joint = 7,", 1), "--firmware", firmware)
    assert p.returncode == 0, p.stderr
    assert "1 ACK(s) with an error code; the first: BAD_JOINT answering CONFIG (0x11), joint 7" in p.stderr


def test_the_shipped_foreign_log_example_maps_and_replays(firmware, bin_dir, tmp_path):
    # traces/foreign/: the example traces/README.md documents, run as it says.
    d = ROOT / "traces" / "foreign"
    p = c30trace("map", d / "drive.log", "--mapping", d / "drive_map.toml", "-o", tmp_path / "run.log",
                 "--firmware", firmware)
    assert p.returncode == 0, p.stderr
    assert "frames: 400 read, 400 decoded" in p.stdout and "SAMPLE: 200 written" in p.stdout
    assert "205 replies, 0 rejected messages" in p.stdout
    r = subprocess.run([str(bin_dir / "c30replay"), str(tmp_path / "run.log"), "--firmware", str(firmware)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "result: identical" in r.stdout, r.stdout + r.stderr
