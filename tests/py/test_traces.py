"""Traces as a user handles them: c30replay, the c30trace CLI, the c30lab
Python reader, the DBC (docs/traces.md)."""
import gzip
import hashlib
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "host" / "python"))

from c30lab import c30float, protocol  # noqa: E402
from c30lab import trace as T  # noqa: E402

FIRMWARE = ROOT / "tests" / "unit" / "trace" / "scale_echo.asm"


def c30trace(*args, bin_dir=None):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "host" / "python"))
    if bin_dir:
        env["C30_BIN"] = str(bin_dir)
    return subprocess.run([sys.executable, "-m", "c30lab.trace_cli", *map(str, args)], capture_output=True,
                          text=True, timeout=120, env=env)


@pytest.fixture(scope="module")
def lab(tmp_path_factory, bin_dir):
    """The echo firmware, a changed one (gain 2.5), and a golden trace recorded by c30replay --record."""
    d = tmp_path_factory.mktemp("traces")
    src = FIRMWARE.read_text()
    (d / "alt.asm").write_text(src[: src.rfind(".float 2.0")] + ".float 2.5\n")
    for name, path in (("echo.out", FIRMWARE), ("alt.out", d / "alt.asm")):
        p = subprocess.run([str(bin_dir / "c30as"), "-o", str(d / name), str(path)], capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
    # Host-only input: a CONFIG, then 8 samples every 2000 cycles; q_0 = 0 for samples 0-2.
    msgs = np.zeros(9, dtype=T.MESSAGE_DTYPE)
    msgs[0]["type"], msgs[0]["nwords"], msgs[0]["cycle"] = protocol.MSG_CONFIG, 6, 1000
    msgs[0]["words"][:6] = [0, protocol.CTRL_PID, 0, 0, 0, 0]
    for k in range(8):
        m = msgs[k + 1]
        m["type"], m["nwords"], m["sequence"], m["cycle"] = protocol.MSG_SAMPLE, 21, k + 1, 3000 + 2000 * k
        m["words"][0] = k
        q = np.zeros(20)
        q[0] = 0.5 * k if k >= 3 else 0.0
        m["words"][1:21] = c30float.from_float64(q)
    msgs["us"] = [T.cycle_to_us(c, 40_000_000) for c in msgs["cycle"]]
    T.write_candump(T.Trace(msgs, None, 40_000_000, "c30mbx", None), d / "input.log")
    p = subprocess.run([str(bin_dir / "c30replay"), str(d / "input.log"), "--firmware", str(d / "echo.out"),
                        "--record", str(d / "golden.log")], capture_output=True, text=True)
    # the input records no replies: the firmware's are recorded, counted, not compared
    assert p.returncode == 0 and "result: not compared" in p.stdout, p.stdout
    assert (d / "golden.json").is_file()
    return d


def test_protocol_constants_match_the_header():
    header = (ROOT / "firmware" / "include" / "scara_protocol.h").read_text()
    defs = {m[0]: int(m[1], 0) for m in re.findall(r"#define (SCARA_\w+)\s+(0x[0-9a-fA-F]+|\d+)u?\b", header)}
    assert defs["SCARA_MSG_SAMPLE"] == protocol.MSG_SAMPLE
    assert defs["SCARA_MSG_CONFIG"] == protocol.MSG_CONFIG
    assert defs["SCARA_MSG_RESET"] == protocol.MSG_RESET
    assert defs["SCARA_MSG_TORQUE"] == protocol.MSG_TORQUE
    assert defs["SCARA_MSG_ACK"] == protocol.MSG_ACK
    assert defs["SCARA_CTRL_PID"] == protocol.CTRL_PID
    assert defs["SCARA_CTRL_ADAPTIVE"] == protocol.CTRL_ADAPTIVE
    assert defs["SCARA_ADAPTIVE_PARAMS"] == protocol.ADAPTIVE_PARAMS
    assert defs["SCARA_PID_PARAMS"] == protocol.PID_PARAMS
    assert 1 + 4 * defs["SCARA_SAMPLE_STRIDE"] == protocol.SAMPLE_WORDS
    assert 2 + defs["SCARA_JOINTS"] == protocol.TORQUE_WORDS


def test_c30_float_decoding():
    words = np.array([0x00000000, 0xFF800000, 0xFC4CCCCD, 0x80000000, 0x08080000, 0x00C00000], dtype=np.uint32)
    v = c30float.to_float64(words)
    assert list(v[[0, 1, 3, 4, 5]]) == [1.0, -1.0, 0.0, 272.0, -1.5]
    assert v[2] == pytest.approx(0.1, rel=1e-7)
    assert np.array_equal(c30float.from_float64(v), words)


def test_replay_identical_and_a_changed_gain_caught_at_the_right_message(lab, run_tool):
    p = run_tool("c30replay", lab / "golden.log", "--firmware", lab / "echo.out", "--strict-timing")
    assert p.returncode == 0, p.stdout + p.stderr
    assert "result: identical" in p.stdout
    assert "replies: 9 recorded, 9 compared, 9 identical" in p.stdout
    p = run_tool("c30replay", lab / "golden.log", "--firmware", lab / "alt.out")
    assert p.returncode == 1
    # CONFIG, ACK, then SAMPLE/TORQUE pairs: sample 3 (q_0 = 1.5) is message 8, its TORQUE message 9.
    first = p.stdout.split("first divergence: ", 1)[1].splitlines()
    assert first[0].startswith("message 9 (line 14), DSP->host TORQUE seq 4, t = 0.000")
    assert first[1] == "  word 1 (tau0): expected 0x01400000 (3), actual 0x01700000 (3.75)"
    p = run_tool("c30replay", lab / "golden.log", "--firmware", lab / "alt.out", "--tolerance", "2")
    assert p.returncode == 0, p.stdout
    assert re.search(r"^TORQUE\.tau0\s+8\s+\S+\s+1.75\s+\(17\)$", p.stdout, re.M)


def test_replay_bad_input_exits_2(lab, run_tool, tmp_path):
    bad = tmp_path / "bad.log"
    lines = (lab / "golden.log").read_text().splitlines(keepends=True)
    bad.write_text("".join(lines[:4]) + lines[4][:30] + "\n")
    p = run_tool("c30replay", bad, "--firmware", lab / "echo.out")
    assert p.returncode == 2
    assert re.search(r"bad\.log:5: ", p.stderr), p.stderr
    p = run_tool("c30replay", lab / "golden.log", "--firmware", tmp_path / "missing.out")
    assert p.returncode == 2
    p = run_tool("c30replay", "--help")
    assert p.returncode == 0 and "--tolerance" in p.stdout


def test_python_reader_matches_the_recording(lab):
    t = T.read_trace(lab / "golden.log", require_sidecar=True)
    assert t.has_sidecar and len(t.messages) == 18
    tq = t.signals("TORQUE")
    assert list(tq["index"]) == list(range(8))
    assert tq["tau0"][7] == 2.0 * 3.5
    assert tq["tau1"][0] == 0.0
    assert np.all(np.diff(tq["time"]) > 0)
    assert t.messages["cycle"][0] == 1000
    # an unknown kind says which there are (a bare KeyError: 'FOO' did not)
    with pytest.raises(KeyError, match=r"no mailbox message 'FOO' \(one of: .*TORQUE"):
        t.signals("FOO")
    with pytest.raises(ValueError, match="no mailbox message 'FOO'"):
        t.select("FOO")


def test_python_reader_errors_name_the_line(lab, tmp_path):
    text = (lab / "golden.log").read_text()
    lines = text.splitlines(keepends=True)

    def err(body, sidecar=None):
        p = tmp_path / "x.log"
        p.write_text(body)
        side = tmp_path / "x.json"
        if sidecar is None:
            side.unlink(missing_ok=True)
        else:
            side.write_text(sidecar)
        with pytest.raises(T.TraceError) as e:
            T.read_trace(p)
        return str(e.value)

    assert err(text[:-1]).endswith("x.log:26: truncated line (the file ends without an end of line)")
    # spaces in the data: named, as the C++ reader names them (bytes.fromhex had skipped them)
    space = "a space in the data (candump writes the data bytes as one run of hex digits)"
    first = lines[0].rstrip("\n")
    for damaged in (first + " ", first[:-6] + " " + first[-6:], first[:-2] + " " + first[-2:] + "0"):
        assert err(damaged + "\n" + "".join(lines[1:])).endswith("x.log:1: " + space), damaged
    assert err("".join(lines[:3])).endswith("x.log:3: truncated: the message lacks frame 1 of 2 at the end of the file")
    assert re.search(r"x\.log:2: unknown ID 123", err(lines[0] + "(0000000000.000100) c30mbx 123##0\n"))
    assert "x.log:2: out-of-order timestamp 0.000050 (the line before has 0.000057)" in err(lines[1] + lines[0])
    assert "x.log:2: empty line" in err(lines[0] + "\n" + "".join(lines[1:]))
    side = (lab / "golden.json").read_text()
    changed = text.replace("c30mbx 11083000##011000000", "c30mbx 11083000##012000000", 1)
    assert changed != text
    assert "log_sha256 does not match" in err(changed, side)
    assert "sidecar has 18 messages, " in err("".join(lines[:-1]), side)


def test_exports_round_trip_with_the_sidecar(lab, tmp_path):
    ref = T.read_trace(lab / "golden.log")
    for name in ("copy.asc", "copy.blf", "copy.log.gz"):
        p = c30trace("export", lab / "golden.log", "-o", tmp_path / name)
        assert p.returncode == 0, p.stderr
        t = T.read_trace(tmp_path / name, require_sidecar=True)
        for field in ("direction", "type", "nwords", "sequence", "cycle", "words"):
            assert np.array_equal(t.messages[field], ref.messages[field]), (name, field)
        side = json.loads(T.sidecar_path(tmp_path / name).read_text())
        assert side["log"] == name  # the file written, not the one exported from
        if name.endswith(".log.gz"):  # its hash checks the new log (decompressed)
            assert side["log_sha256"] == hashlib.sha256(gzip.decompress((tmp_path / name).read_bytes())).hexdigest()
        else:
            assert "log_sha256" not in side
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / "t.csv", "--message", "TORQUE")
    assert p.returncode == 0, p.stderr
    rows = (tmp_path / "t.csv").read_text().splitlines()
    assert rows[0] == "time,cycle,sequence,index,tau0,tau1,tau2,tau3,status"
    assert len(rows) == 9
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / "t.parquet", "--message", "TORQUE")
    assert p.returncode == 0, p.stderr
    import pyarrow.parquet as pq

    assert pq.read_table(tmp_path / "t.parquet").num_rows == 8


def test_dbc_is_generated_and_decodes_the_bus_view(lab, tmp_path):
    import can
    import cantools

    from c30lab import dbc

    path = ROOT / "host" / "trace" / "c30lab_mailbox.dbc"
    assert path.read_bytes().decode() == dbc.dbc_text(), "regenerate: python -m c30lab.dbc > host/trace/c30lab_mailbox.dbc"
    db = cantools.database.load_file(str(path))
    torque = db.get_message_by_name("TORQUE")
    assert torque.is_fd and torque.is_extended_frame and torque.frame_id == 0x11006000
    assert torque.get_signal_by_name("tau0").unit == "N*m"
    assert db.get_message_by_name("SAMPLE_F0").get_signal_by_name("q0").unit == "rad"
    # The third joint (index 2) is the prismatic one (docs/experiments.md §1): metres and newtons.
    assert db.get_message_by_name("SAMPLE_F0").get_signal_by_name("q2").unit == "m"
    assert db.get_message_by_name("SAMPLE_F0").get_signal_by_name("qd2").unit == "m/s"
    assert db.get_message_by_name("SAMPLE_F1").get_signal_by_name("q3").unit == "rad"
    assert torque.get_signal_by_name("tau2").unit == "N" and torque.get_signal_by_name("tau3").unit == "N*m"
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / "bus.blf", "--bus-view")
    assert p.returncode == 0, p.stderr
    decoded = []
    for msg in can.BLFReader(str(tmp_path / "bus.blf")):
        if msg.arbitration_id == torque.frame_id:
            decoded.append(db.decode_message(msg.arbitration_id, msg.data))
    ref = T.read_trace(lab / "golden.log").signals("TORQUE")
    assert len(decoded) == len(ref)
    for row, d in zip(ref, decoded):
        assert d["index"] == row["index"]
        for j in range(4):
            assert d[f"tau{j}"] == pytest.approx(row[f"tau{j}"], rel=1e-7)
    # The bus view is for CAN tools: read back as a trace it is refused, not decoded as garbage.
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / "bus.log", "--bus-view")
    assert p.returncode == 0, p.stderr
    for args in (("info",), ("export", "-o", tmp_path / "bus.csv")):
        p = c30trace(args[0], tmp_path / "bus.log", *args[1:])
        assert p.returncode == 2
        assert "again right after the previous" in p.stderr and "--bus-view export is for CAN tools" in p.stderr


def test_info_counts_and_deadline_misses(lab, tmp_path):
    p = c30trace("info", lab / "golden.log")
    assert p.returncode == 0, p.stderr
    assert "host->DSP SAMPLE: 8" in p.stdout and "DSP->host TORQUE: 8" in p.stdout
    assert "deadline misses: 0 of 8 samples" in p.stdout
    assert "sample gaps: mean 100.000 us" in p.stdout
    lines = (lab / "golden.log").read_text().splitlines(keepends=True)
    drop = [i for i, l in enumerate(lines) if " 11006004##" in l]  # the TORQUE answering sample 3
    (tmp_path / "m.log").write_text("".join(l for i, l in enumerate(lines) if i not in drop))
    p = c30trace("info", tmp_path / "m.log")
    assert p.returncode == 0, p.stderr
    assert "deadline misses: 1 of 8 samples (first: sample at line 12)" in p.stdout
    p = c30trace("info", tmp_path / "absent.log")
    assert p.returncode == 2 and "cannot read the file" in p.stderr
    (tmp_path / "empty.log").write_text("")
    p = c30trace("info", tmp_path / "empty.log")  # shown, and warned about: c30replay refuses it
    assert p.returncode == 0 and "messages: 0" in p.stdout and "the trace holds no messages" in p.stderr
    p = c30trace("plot", tmp_path / "empty.log", "-o", tmp_path / "e.png", "TORQUE.tau0")
    assert p.returncode == 2 and "holds no TORQUE message: nothing to plot" in p.stderr
    assert not (tmp_path / "e.png").exists()


def test_diff_plot_and_replay_subcommands(lab, tmp_path, bin_dir):
    p = c30trace("diff", lab / "golden.log", lab / "golden.log")
    assert p.returncode == 0, p.stdout
    p = subprocess.run([str(bin_dir / "c30replay"), str(lab / "golden.log"), "--firmware", str(lab / "alt.out"),
                        "--record", str(tmp_path / "alt.log")], capture_output=True, text=True)
    assert p.returncode == 1
    p = c30trace("diff", lab / "golden.log", tmp_path / "alt.log")
    assert p.returncode == 1
    assert p.stdout.startswith("first difference: message 9 ")
    assert "word 1 (tau0): 0x01400000 vs 0x01700000" in p.stdout
    p = c30trace("plot", lab / "golden.log", "-o", tmp_path / "p.png", "TORQUE.tau0", "SAMPLE.q0", "SAMPLE.qr0")
    assert p.returncode == 0, p.stderr
    assert "3 signals on 2 axes (one per unit)" in p.stdout  # N*m and rad never share an axis
    assert (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"
    p = c30trace("plot", lab / "golden.log", "-o", tmp_path / "p.png", "TORQUE.nope")
    assert p.returncode == 2 and "has no field 'nope'" in p.stderr
    p = c30trace("replay", lab / "golden.log", "--firmware", lab / "alt.out", "-q", bin_dir=bin_dir)
    assert p.returncode == 1 and "first divergence: message 9" in p.stdout
    script = subprocess.run([str(ROOT / "host" / "python" / "c30trace"), "--help"], capture_output=True, text=True)
    assert script.returncode == 0 and "info" in script.stdout


def test_scara_trace_round_trips_through_asc_with_its_empty_reset_frame(tmp_path):
    # RESET has no words: one CAN FD frame without data, which python-can's ASC
    # reader reports as a remote frame (CAN FD has none).
    golden = ROOT / "traces" / "scara_adaptive_5kg_A.log"
    ref = T.read_trace(golden)
    assert any(int(m["nwords"]) == 0 for m in ref.messages)
    p = c30trace("export", golden, "-o", tmp_path / "copy.asc")
    assert p.returncode == 0, p.stderr
    t = T.read_trace(tmp_path / "copy.asc", require_sidecar=True)
    for field in ("direction", "type", "nwords", "sequence", "cycle", "words"):
        assert np.array_equal(t.messages[field], ref.messages[field]), field


def test_diff_names_a_difference_of_sequence_numbers_alone(lab, tmp_path):
    from c30lab import capture
    t = T.read_trace(lab / "golden.log")
    d4 = int(t.messages[4]["direction"])
    events = []
    for i, m in enumerate(t.messages):
        raised = 1 if i >= 4 and int(m["direction"]) == d4 else 0  # one direction's sequence from message 4 on
        n = int(m["nwords"])
        events.append((int(m["direction"]), bool(m["rejected"]), int(m["type"]), [int(w) for w in m["words"][:n]],
                       (int(m["sequence"]) + raised) % 1024, int(m["cycle"])))
    capture.write_trace(tmp_path / "seq.log", events, t.clkin_hz)
    p = c30trace("diff", lab / "golden.log", tmp_path / "seq.log")
    assert p.returncode == 1, p.stdout
    s4 = int(t.messages[4]["sequence"])
    assert p.stdout.startswith("first difference: message 4 ")
    assert f"  sequence: {s4} vs {s4 + 1}\n" in p.stdout, p.stdout  # it named the message and no field


def test_diff_reports_timing_apart_from_content(lab, tmp_path):
    from c30lab import capture
    t = T.read_trace(lab / "golden.log")
    events = []
    for i, m in enumerate(t.messages):
        shift = 3 if i >= 4 else 0  # messages 4 on arrive 3 cycles later
        n = int(m["nwords"])
        events.append((int(m["direction"]), bool(m["rejected"]), int(m["type"]), [int(w) for w in m["words"][:n]],
                       int(m["sequence"]), int(m["cycle"]) + shift))
    capture.write_trace(tmp_path / "late.log", events, t.clkin_hz)
    p = c30trace("diff", lab / "golden.log", tmp_path / "late.log")
    assert p.returncode == 0, p.stdout  # as c30replay: timing alone is no difference
    assert re.search(r"first cycle difference: message 4 .*: cycle (\d+) vs (\d+) \(\+3\)", p.stdout), p.stdout
    assert "0 of" in p.stdout and "result: identical (cycles differ" in p.stdout
    p = c30trace("diff", lab / "golden.log", tmp_path / "late.log", "--strict-timing")
    assert p.returncode == 1 and "result: different (timing)" in p.stdout
    assert "clocks differ" not in p.stdout
    # the same cycles at another clock are other times: said, not hidden
    capture.write_trace(tmp_path / "slow.log", events, t.clkin_hz // 2)
    p = c30trace("diff", lab / "golden.log", tmp_path / "slow.log")
    assert "note: the clocks differ (40 vs 20 MHz CLKIN): cycles are compared as numbers, not as times" in p.stdout


def test_replay_refuses_an_empty_trace_and_a_negative_tail(tmp_path, bin_dir, lab):
    (tmp_path / "e.log").write_text("")
    p = subprocess.run([str(bin_dir / "c30replay"), str(tmp_path / "e.log"), "--firmware", str(lab / "echo.out")],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "holds no messages" in p.stderr
    p = subprocess.run([str(bin_dir / "c30replay"), str(lab / "golden.log"), "--firmware", str(lab / "echo.out"),
                        "--tail-cycles", "-5"], capture_output=True, text=True)
    assert p.returncode == 2 and "expected a whole number of cycles from 0 to 1000000000000, got '-5'" in p.stderr
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / "x.csv", "--bus-view")
    assert p.returncode == 2 and "--bus-view applies to frame formats" in p.stderr


def test_replay_options_are_checked_and_record_never_overwrites_its_input(tmp_path, bin_dir, lab):
    def replay(*args):
        return subprocess.run([str(bin_dir / "c30replay"), *map(str, args)], capture_output=True, text=True)

    for opt, value, said in (("--tolerance", "nan", "expected a finite number >= 0, got 'nan'"),
                             ("--tolerance", "-1", "expected a finite number >= 0, got '-1'"),
                             ("--tolerance", "", "expected a finite number >= 0, got ''"),
                             ("--wait-cycles", "-1", "expected a whole number of cycles from 0 to 1000000000000"),
                             ("--clock-mhz", "-5", "from 1 MHz to 100 MHz, as c30run, c30lab and Machine, got '-5'"),
                             ("--clock-mhz", "0", "from 1 MHz to 100 MHz, as c30run, c30lab and Machine, got '0'"),
                             ("--clock-mhz", "500", "got '500'")):
        p = replay(lab / "golden.log", "--firmware", lab / "echo.out", "--no-sidecar", opt, value)
        assert p.returncode == 2 and said in p.stderr, (opt, value, p.stderr)
    p = replay(lab / "golden.log", "--firmware", lab / "alt.out", "--tolerance", "-0")  # is 0, and printed so
    assert p.returncode == 1 and "> tolerance 0\n" in p.stdout and "-0" not in p.stdout, p.stdout
    p = replay(lab / "golden.log", "--firmware", lab / "echo.out", "--clock-mhz", "33", "-q")
    assert p.returncode == 0 and "--clock-mhz is ignored: the sidecar gives the clock (40 MHz)" in p.stderr
    # --record onto the trace itself (or onto its sidecar) would replace the recording being compared.
    log, side = tmp_path / "g.log", tmp_path / "g.json"
    log.write_bytes((lab / "golden.log").read_bytes())
    side.write_bytes((lab / "golden.json").read_bytes())
    for target in (log, tmp_path / "sub" / ".." / "g.log"):
        p = replay(log, "--firmware", lab / "alt.out", "--record", target)
        assert p.returncode == 2 and "would overwrite the trace being replayed" in p.stderr, p.stderr
    assert log.read_bytes() == (lab / "golden.log").read_bytes() and side.read_bytes() == (lab / "golden.json").read_bytes()
    # a --record it cannot write is refused before anything is printed or replayed
    for target, said in ((tmp_path / "nodir" / "r.log", "cannot write"), (tmp_path / "r.log.gz", "writes candump .log files")):
        p = replay(log, "--firmware", lab / "alt.out", "--record", target)
        assert p.returncode == 2 and said in p.stderr and p.stdout == "", (target, p.stdout, p.stderr)
    # -q: only the result line when nothing diverges
    p = replay(log, "--firmware", lab / "echo.out", "-q")
    assert p.stdout.splitlines()[-1].startswith("result: ") and "firmware:" not in p.stdout


def test_python_reader_checks_the_machine_like_the_cpp_one(lab, tmp_path):
    import json as _json
    for key, value, said in (("mode", "turbo", "machine.mode is neither cycle nor functional"),
                             ("inbound_depth", 0, "machine.inbound_depth is 0 (at least 1)"),
                             ("interrupt_pin", 4, "machine.interrupt_pin over 3")):
        (tmp_path / "m.log").write_bytes((lab / "golden.log").read_bytes())
        j = _json.loads((lab / "golden.json").read_text())
        j["machine"][key] = value
        (tmp_path / "m.json").write_text(_json.dumps(j))
        with pytest.raises(T.TraceError, match=re.escape(said)):
            T.read_trace(tmp_path / "m.log")


def test_export_that_writes_no_sidecar_refuses_to_leave_another_beside_it(lab, tmp_path):
    # An old g.json beside a new sidecar-less g.log made the export unreadable (exit 0 all the same).
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / "g.log")
    assert p.returncode == 0 and (tmp_path / "g.json").exists()
    before = (tmp_path / "g.log").read_bytes()
    for args in (("--no-sidecar", "export", lab / "golden.log", "-o", tmp_path / "g.log"),
                 ("export", lab / "golden.log", "--bus-view", "-o", tmp_path / "g.asc")):
        p = c30trace(*args)
        assert p.returncode == 2 and "g.json: is in the way" in p.stderr and "no sidecar" in p.stderr, p.stderr
    assert (tmp_path / "g.log").read_bytes() == before and not (tmp_path / "g.asc").exists()  # nothing written
    T.read_trace(tmp_path / "g.log", require_sidecar=True)  # still a trace with its sidecar
    # next to its input an export shares the input's sidecar, and says so
    p = c30trace("export", tmp_path / "g.log", "-o", tmp_path / "g.asc")
    assert p.returncode == 0 and "sidecar " + str(tmp_path / "g.json") + " (the input's, unchanged" in p.stdout


def test_sidecar_options_after_the_subcommand_and_missing_output_folders(lab, tmp_path):
    p = c30trace("info", lab / "golden.log", "--no-sidecar")
    assert p.returncode == 0 and "sidecar: no" in p.stdout
    p = c30trace("--no-sidecar", "info", lab / "golden.log")
    assert p.returncode == 0 and "sidecar: no" in p.stdout
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / "absent" / "x.asc")
    assert p.returncode == 2 and p.stderr == f"c30trace: error: {tmp_path / 'absent' / 'x.asc'}: No such file or directory\n"


def test_diff_of_messages_of_different_lengths_says_so():
    p = c30trace("diff", ROOT / "traces" / "scara_adaptive_5kg_A.log", ROOT / "traces" / "scara_pid_5kg_A.log")
    assert p.returncode == 1
    assert "nwords: 32 vs 6" in p.stdout
    assert "word 6: 0x03200000 vs absent" in p.stdout
    assert "w1_p" not in p.stdout  # no adaptive field names on a PID message


# ---- c30trace replay: which c30replay it runs (docs/traces.md, Replay) ----

def _fake_c30replay(path, says):
    """A stand-in c30replay that prints who it is and what it was given."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f'#!/bin/sh\necho "{says} $*"\n')
    path.chmod(0o755)
    return path


def _installed_copy(tmp_path):
    """The package where pip puts it (venv/lib/pythonX.Y/site-packages/c30lab): three levels
    above trace_cli.py is venv/lib, no checkout, and build/bin is not next to it."""
    site = tmp_path / "venv" / "lib" / f"python{sys.version_info[0]}.{sys.version_info[1]}" / "site-packages"
    shutil.copytree(ROOT / "host" / "python" / "c30lab", site / "c30lab",
                    ignore=shutil.ignore_patterns("__pycache__"))
    return site


def _replay(cwd, pythonpath, *args, path_dirs=(), **env_extra):
    env = {k: v for k, v in os.environ.items() if k not in ("C30_BIN", "PYTHONPATH")}
    env.update(PYTHONPATH=str(pythonpath), PATH=os.pathsep.join([*map(str, path_dirs), "/usr/bin", "/bin"]),
               **env_extra)
    return subprocess.run([sys.executable, "-m", "c30lab.trace_cli", "replay", "t.log", "--firmware", "f.out",
                           *map(str, args)], cwd=cwd, env=env, capture_output=True, text=True, timeout=60)


def test_installed_c30trace_replay_finds_build_bin_of_the_checkout_it_runs_in(tmp_path):
    # The review's case: `.venv/bin/c30trace replay ...` in the checkout said "c30replay: not
    # found" (it looked three levels above the installed file, in .venv/lib).
    site = _installed_copy(tmp_path)
    checkout = tmp_path / "checkout"
    _fake_c30replay(checkout / "build" / "bin" / "c30replay", "checkout")
    (checkout / "traces").mkdir()
    for cwd in (checkout, checkout / "traces"):  # in the checkout, or somewhere below it
        p = _replay(cwd, site, "-q")
        assert p.returncode == 0, p.stderr
        assert p.stdout == "checkout t.log --firmware f.out -q\n"


def test_replay_takes_c30replay_option_then_c30_bin_then_path_then_the_checkout(tmp_path):
    site = _installed_copy(tmp_path)
    explicit = _fake_c30replay(tmp_path / "mine" / "my-c30replay", "explicit")
    env_bin = _fake_c30replay(tmp_path / "envbin" / "c30replay", "c30_bin").parent
    path_bin = _fake_c30replay(tmp_path / "pathbin" / "c30replay", "path").parent
    checkout = tmp_path / "checkout"
    _fake_c30replay(checkout / "build" / "bin" / "c30replay", "checkout")

    def who(*args, **kw):
        p = _replay(checkout, site, *args, **kw)
        assert p.returncode == 0, p.stderr
        return p.stdout.split()[0]

    assert who("--c30replay", explicit, path_dirs=[path_bin], C30_BIN=str(env_bin)) == "explicit"
    assert who(path_dirs=[path_bin], C30_BIN=str(env_bin)) == "c30_bin"
    assert who(path_dirs=[path_bin]) == "path"
    assert who(path_dirs=[path_bin], C30_BIN=str(tmp_path / "nothing-here")) == "path"  # C30_BIN without one
    assert who() == "checkout"


def test_replay_c30replay_option_must_name_a_program(tmp_path):
    (tmp_path / "plain").write_text("not a program")
    for given, said in ((tmp_path / "nope", "no such file"), (tmp_path / "plain", "not an executable file")):
        p = _replay(tmp_path, ROOT / "host" / "python", "--c30replay", given)
        assert p.returncode == 2
        assert p.stderr == f"c30trace: error: c30replay: --c30replay {given}: {said}\n"


def test_replay_not_found_says_where_it_looked_and_how_to_point_at_it(tmp_path, monkeypatch, capsys):
    from c30lab import trace_cli

    monkeypatch.setattr(trace_cli, "_source_checkouts", lambda: [tmp_path / "src"])
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    monkeypatch.setenv("C30_BIN", str(tmp_path / "tools"))
    assert trace_cli.main(["replay", "t.log", "--firmware", "f.out"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("c30trace: error: c30replay: not found; looked in ")
    for place in (f"{tmp_path / 'tools' / 'c30replay'} ($C30_BIN)", "PATH",
                  f"build/bin/c30replay in {tmp_path} and each directory above it",
                  str(tmp_path / "src" / "build" / "bin" / "c30replay"),
                  "ninja -C build c30replay", "--c30replay PATH", "C30_BIN=DIR"):
        assert place in err, (place, err)


def test_replay_passes_no_sidecar_on_and_checks_require_sidecar(tmp_path):
    # The shared parser took both options, and replay dropped them: --no-sidecar replayed with
    # the sidecar (another verdict than c30replay's), --require-sidecar ran without one.
    fake = _fake_c30replay(tmp_path / "bin" / "c30replay", "ran")
    (tmp_path / "t.log").write_text("")
    for args in (("--no-sidecar",), ("--no-sidecar", "-q")):
        p = _replay(tmp_path, ROOT / "host" / "python", "--c30replay", fake, *args)
        assert p.returncode == 0, p.stderr
        assert p.stdout.split()[:4] == ["ran", "t.log", "--firmware", "f.out"] and "--no-sidecar" in p.stdout.split()
    p = _replay(tmp_path, ROOT / "host" / "python", "--c30replay", fake, "--require-sidecar")
    assert p.returncode == 2 and p.stdout == ""
    assert p.stderr == "c30trace: error: t.json: the sidecar is missing\n"
    (tmp_path / "t.json").write_text("{}")
    p = _replay(tmp_path, ROOT / "host" / "python", "--c30replay", fake, "--require-sidecar")
    assert p.returncode == 0 and p.stdout == "ran t.log --firmware f.out\n"


def test_no_sidecar_and_require_sidecar_together_are_refused(lab):
    # It said "golden.json: the sidecar is missing" though the sidecar is there.
    for args in (("info", "--no-sidecar", "--require-sidecar", lab / "golden.log"),
                 ("--no-sidecar", "replay", lab / "golden.log", "--firmware", "f.out", "--require-sidecar")):
        p = c30trace(*args)
        assert p.returncode == 2 and p.stdout == ""
        assert "c30trace: error: --no-sidecar and --require-sidecar conflict" in p.stderr
        assert "missing" not in p.stderr


def _exported(lab, tmp_path, name):
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / name)
    assert p.returncode == 0, p.stderr
    return tmp_path / name


def _error(*args):
    p = c30trace(*args)
    assert p.returncode == 2 and p.stdout == "" and "Traceback" not in p.stderr, (args, p.stdout, p.stderr)
    assert p.stderr.startswith("c30trace: error: ") and p.stderr.count("\n") == 1, p.stderr
    return p.stderr


def test_bad_asc_blf_sidecar_and_image_name_are_errors_not_tracebacks(lab, tmp_path):
    asc = _exported(lab, tmp_path, "x.asc").read_text().splitlines(keepends=True)
    blf = _exported(lab, tmp_path, "x.blf").read_bytes()
    (tmp_path / "g.asc").write_text("".join(asc[:9] + [asc[9].replace("Rx", "Rx garbage")] + asc[10:]))
    assert "g.asc:10: python-can cannot read this ASC line: ValueError" in _error("--no-sidecar", "info", tmp_path / "g.asc")
    (tmp_path / "e.blf").write_bytes(b"")
    assert "e.blf: empty file: not a BLF log" in _error("info", tmp_path / "e.blf")
    (tmp_path / "a.blf").write_text("".join(asc))
    assert "a.blf: not a BLF log (it does not start with a 'LOGG' header" in _error("info", tmp_path / "a.blf")
    (tmp_path / "t.blf").write_bytes(blf[:10])  # it does start with LOGG: cut inside its header
    assert "t.blf: truncated: 10 bytes, less than a BLF file header" in _error("--no-sidecar", "info", tmp_path / "t.blf")
    (tmp_path / "b.asc").write_bytes(blf)
    assert "b.asc:1: non-ASCII byte (an ASC log is ASCII text" in _error("info", tmp_path / "b.asc")
    # A sidecar that is not UTF-8, or not a file at all (c30replay: "not valid JSON").
    (tmp_path / "n.log").write_bytes((lab / "golden.log").read_bytes())
    (tmp_path / "n.json").write_bytes(b"\xff\xfe{")
    assert "n.json:1: sidecar is not valid JSON: not UTF-8 text" in _error("info", tmp_path / "n.log")
    (tmp_path / "n.json").unlink()
    (tmp_path / "n.json").mkdir()
    assert "n.json: the sidecar is not a file" in _error("info", tmp_path / "n.log")
    err = _error("plot", lab / "golden.log", "-o", tmp_path / "p.xyz", "TORQUE.tau0")
    assert "p.xyz: unknown image format '.xyz' (supported: " in err and ".png" in err and ".pdf" in err
    assert not (tmp_path / "p.xyz").exists()


def test_asc_and_blf_are_read_strictly_nothing_skipped(lab, tmp_path):
    asc = _exported(lab, tmp_path, "x.asc").read_text().splitlines(keepends=True)
    blf = _exported(lab, tmp_path, "x.blf").read_bytes()
    (tmp_path / "x.json").unlink()
    # A candump log named .asc was "messages: 0" with exit 0, and its export wrote nothing.
    (tmp_path / "c.asc").write_bytes((lab / "golden.log").read_bytes())
    said = "c.asc:1: not a CAN frame python-can's ASC reader reads, nor an ASC header line"
    assert said in _error("info", tmp_path / "c.asc")
    assert said in _error("export", tmp_path / "c.asc", "-o", tmp_path / "c.csv")
    assert not list(tmp_path.glob("c*.csv"))
    (tmp_path / "j.asc").write_text("".join(asc[:12] + ["junk here\n"] + asc[12:]))
    assert "j.asc:13: not a CAN frame python-can's ASC reader reads, nor an ASC header line ('junk here')" \
        in _error("info", tmp_path / "j.asc")
    (tmp_path / "t.asc").write_text("".join(asc[:10]))  # cut at a line end
    assert "t.asc:10: truncated: the file ends without the 'End TriggerBlock'" in _error("info", tmp_path / "t.asc")
    (tmp_path / "u.asc").write_text("".join(asc)[:-5])  # cut inside a line
    assert "truncated line" in _error("info", tmp_path / "u.asc")
    (tmp_path / "e.asc").write_text("")
    assert "e.asc: empty file: not an ASC log" in _error("info", tmp_path / "e.asc")
    # A truncated BLF read 349 of 1010 messages, exit 0.
    (tmp_path / "t.blf").write_bytes(blf[: len(blf) // 2])
    assert f"t.blf: truncated: its header says {len(blf)} bytes, the file has {len(blf) // 2}" \
        in _error("info", tmp_path / "t.blf")
    # The same with the header's size made to agree: python-can's reader stops early, silently.
    from can.io.blf import FILE_HEADER_STRUCT

    fields = list(FILE_HEADER_STRUCT.unpack(blf[: FILE_HEADER_STRUCT.size]))
    cut = len(blf) // 2
    fields[10] = cut
    (tmp_path / "s.blf").write_bytes(FILE_HEADER_STRUCT.pack(*fields) + blf[FILE_HEADER_STRUCT.size: cut])
    err = _error("info", tmp_path / "s.blf")
    assert re.search(r"s\.blf:\d+: truncated: \d+ bytes after frame \d+ make no whole object|s\.blf: its header "
                     r"counts 26 objects, python-can read \d+ CAN frames", err), err
    # The files as written still read.
    for name in ("x.asc", "x.blf"):
        assert len(T.read_trace(tmp_path / name).messages) == 18


def test_export_never_overwrites_the_trace_it_reads(lab, tmp_path):
    log, side = tmp_path / "g.log", tmp_path / "g.json"
    log.write_bytes((lab / "golden.log").read_bytes())
    side.write_bytes((lab / "golden.json").read_bytes())
    for target, extra in ((log, ("--bus-view",)), (tmp_path / "sub" / ".." / "g.log", ()), (side, ())):
        err = _error("export", log, "-o", target, *extra)
        assert "would overwrite the trace being exported" in err, err
    assert log.read_bytes() == (lab / "golden.log").read_bytes()
    assert side.read_bytes() == (lab / "golden.json").read_bytes()
    # Another format beside it shares the sidecar, as the docs say: allowed.
    p = c30trace("export", log, "-o", tmp_path / "g.asc")
    assert p.returncode == 0, p.stderr
    assert side.read_bytes() == (lab / "golden.json").read_bytes()


def test_export_of_nothing_is_an_error_and_message_is_for_tables(lab, tmp_path):
    (tmp_path / "empty.log").write_text("")
    for out in ("e.csv", "e.parquet", "e.asc", "e.blf", "e.log"):
        assert "empty.log: the trace holds no messages: nothing to export" in \
            _error("export", tmp_path / "empty.log", "-o", tmp_path / out)
        assert not (tmp_path / out).exists()
    # As plot: a kind the trace does not hold is an error, not a header-only CSV.
    assert "golden.log: the trace holds no CONFIG_ADAPTIVE message: nothing to export" in \
        _error("export", lab / "golden.log", "-o", tmp_path / "c.csv", "--message", "CONFIG_ADAPTIVE")
    assert not (tmp_path / "c.csv").exists()
    err = _error("export", lab / "golden.log", "-o", tmp_path / "q.asc", "--message", "TORQUE")
    assert "q.asc: --message applies to tables (.csv, .parquet)" in err
    assert not (tmp_path / "q.asc").exists()
    p = c30trace("export", lab / "golden.log", "-o", tmp_path / "c.csv", "--message", "CONFIG_PID")
    assert p.returncode == 0 and "c.csv: 1 CONFIG_PID messages" in p.stdout, p.stdout + p.stderr


def test_python_reader_refuses_the_sidecars_c30replay_refuses(lab, tmp_path, bin_dir):
    import json as _json
    base = _json.loads((lab / "golden.json").read_text())
    # The bus settings a capture writes (docs/traces.md), the defaults c30replay builds.
    base["machine"].update(bus={"microcomputer_mode": False, "primary_memory": [[0, 8388607], [8429568, 16777215]],
                                "expansion_memory": [[8388608, 8396799]], "primary_ready_wait_states": 0,
                                "expansion_ready_wait_states": 0}, on_unmapped="warn", timer_match="next_increment")
    (tmp_path / "m.log").write_bytes((lab / "golden.log").read_bytes())
    (tmp_path / "m.json").write_text(_json.dumps(base))
    assert len(T.read_trace(tmp_path / "m.log", require_sidecar=True).messages) == 18

    def setter(path, value):
        def change(j):
            *keys, last = path.split(".")
            for k in keys:
                j = j[k]
            if value is KeyError:
                del j[last]
            else:
                j[last] = value
        return change

    cases = [("machine.bus.primary_memory", "x"), ("machine.bus.primary_memory", [[5, 3]]),
             ("machine.bus.expansion_memory", [[0, 0x1000000]]), ("machine.bus.expansion_memory", [[0, 1, 2]]),
             ("machine.bus.microcomputer_mode", 0), ("machine.bus.primary_ready_wait_states", 256),
             ("machine.bus.expansion_ready_wait_states", -1), ("machine.bus.expansion_ready_wait_states", KeyError),
             ("machine.bus", []), ("machine.on_unmapped", "explode"), ("machine.on_unmapped", KeyError),
             ("machine.timer_match", "sometimes"), ("machine.timer_match", 1), ("log_sha256", 5),
             ("messages.count", True), ("clock.clkin_hz", 4e7), ("clock.clkin_hz", 0), ("clock.clkin_hz", 2**64),
             ("clock.clkin_hz", 10**20), ("clock.clkin_hz", 10**9), ("clock.cycle_seconds", 1.0),
             ("clock.cycle_seconds", "5e-8"), ("clock.cycle_seconds", KeyError), ("messages.end_cycle", -1),
             ("messages.end_cycle", 5)]
    for path, value in cases:
        j = _json.loads(_json.dumps(base))
        setter(path, value)(j)
        (tmp_path / "m.log").write_bytes((lab / "golden.log").read_bytes())
        (tmp_path / "m.json").write_text(_json.dumps(j))
        r = subprocess.run([str(bin_dir / "c30replay"), str(tmp_path / "m.log"), "--firmware", str(lab / "echo.out")],
                           capture_output=True, text=True)
        assert r.returncode == 2, (path, value, r.stdout, r.stderr)
        with pytest.raises(T.TraceError) as e:
            T.read_trace(tmp_path / "m.log")
        said = r.stderr.strip().rsplit("m.json: ", 1)[-1]
        assert e.value.message == said, (path, value)


def test_info_and_plot_use_the_names_export_and_plot_take_and_help_says_the_exits(lab, tmp_path):
    p = c30trace("info", ROOT / "traces" / "scara_adaptive_5kg_A.log")
    assert p.returncode == 0 and "host->DSP CONFIG_ADAPTIVE: " in p.stdout and "CONFIG:" not in p.stdout
    p = c30trace("info", lab / "golden.log")
    assert "host->DSP CONFIG_PID: 1" in p.stdout
    err = _error("plot", lab / "golden.log", "-o", tmp_path / "p.png", "CONFIG.k1_p")
    assert "CONFIG.k1_p: unknown message name 'CONFIG' (one of: SAMPLE, CONFIG_PID, CONFIG_ADAPTIVE, RESET, TORQUE, ACK" \
        in err
    p = c30trace("--help")
    assert "1 diff found differences or replay diverged" in " ".join(p.stdout.split())
    p = c30trace("replay", "--help")
    assert p.returncode == 0 and "every option not listed here" in p.stdout and "go to c30replay" in " ".join(p.stdout.split())


def test_diff_counts_a_message_only_in_one_trace_and_compares_the_rest_with_their_own(lab, tmp_path):
    # One reply dropped from B: as c30replay, the rest are aligned again (not one place off).
    from c30lab import capture
    t = T.read_trace(lab / "golden.log")
    drop = next(i for i, m in enumerate(t.messages) if i > 4 and int(m["direction"]) == 1)
    events = []
    for i, m in enumerate(t.messages):
        if i == drop:
            continue
        n = int(m["nwords"])
        events.append((int(m["direction"]), bool(m["rejected"]), int(m["type"]), [int(w) for w in m["words"][:n]],
                       int(m["sequence"]), int(m["cycle"])))
    capture.write_trace(tmp_path / "fewer.log", events, t.clkin_hz)
    p = c30trace("diff", lab / "golden.log", tmp_path / "fewer.log")
    assert p.returncode == 1, p.stdout
    assert p.stdout.startswith(f"first difference: message {drop} "), p.stdout
    assert f": only in {lab / 'golden.log'}\n" in p.stdout
    n = len(t.messages)
    assert f"messages: {n} vs {n - 1}; 0 of {n - 1} compared differ; 1 only in {lab / 'golden.log'}, 0 only in " in p.stdout
    assert "; 0 at other cycles" in p.stdout
    p = c30trace("diff", tmp_path / "fewer.log", lab / "golden.log")  # the other way round: one only in B
    assert p.returncode == 1 and f"0 only in {tmp_path / 'fewer.log'}, 1 only in {lab / 'golden.log'}" in p.stdout
