"""Traces written from Python (docs/traces.md): mailbox events with exact cycles
to a candump log + sidecar that c30lab.trace and c30replay read; and a host
message list run on a Machine, recorded. Used by c30lab.bridge's capture and
by `c30trace map` (c30lab.mapping)."""
import hashlib
import json
import pathlib

import numpy as np

from . import trace as T


def _version():
    try:
        from . import _emu
        return _emu.version
    except ImportError:
        return "0.1.0"


def write_trace(path, events, clkin_hz, mode="cycle", firmware_path="", config_text=""):
    """events: (direction, rejected, type, words, sequence, cycle) in log order
    (cycles never going back). Writes PATH (.log or .log.gz) and its sidecar."""
    path = pathlib.Path(path)
    clk = int(round(clkin_hz))
    msgs = np.zeros(len(events), dtype=T.MESSAGE_DTYPE)
    for i, (d, rej, mtype, words, seq, cycle) in enumerate(events):
        e = msgs[i]
        e["direction"], e["rejected"], e["type"], e["nwords"] = d, rej, mtype, len(words)
        e["sequence"], e["cycle"], e["us"] = seq, cycle, T.cycle_to_us(cycle, clk)
        e["words"][: len(words)] = words
    T.write_candump(T.Trace(msgs, None, clk, "c30mbx", path), path)
    raw = path.read_bytes()
    if path.name.endswith(".gz"):
        import gzip
        raw = gzip.decompress(raw)
    fw = pathlib.Path(firmware_path) if firmware_path else None
    side = {
        "format": "c30lab-trace", "format_version": 1, "c30lab_version": _version(),
        "log": path.name, "log_sha256": hashlib.sha256(raw).hexdigest(), "channel": "c30mbx",
        "clock": {"clkin_hz": clk, "cycle_seconds": 2.0 / clk,
                  "timestamps": "emulated time since reset, cycle*2/clkin_hz s, rounded to 1 us (ties up)"},
        "machine": {"mode": mode, "inbound_depth": 1, "outbound_depth": 4, "interrupt_pin": 0},
        "firmware": {"path": str(fw or ""),
                     "sha256": hashlib.sha256(fw.read_bytes()).hexdigest() if fw and fw.is_file() else ""},
        "experiment": {"config": config_text},
        "messages": {"count": len(msgs), "cycle": [int(c) for c in msgs["cycle"]],
                     "sequence": [int(s) for s in msgs["sequence"]]},
    }
    T.sidecar_path(path).write_text(json.dumps(side, indent=1) + "\n")
    return path


class Recorder:
    """Takes a Machine's replies (and outbound overruns) as trace events."""

    def __init__(self, machine):
        self.machine, self.events, self._overruns_seen, self.next_in_sequence = machine, [], 0, 0

    def take(self):
        """Replies since the last call, in sequence order: (sequence, rejected, type, words, cycle)."""
        m = self.machine
        got = [(r.sequence, False, r.type, list(r.words), r.cycle) for r in m.take_replies()]
        overruns = m.overruns()
        got += [(seq, True, mtype, [], cycle) for d, cycle, mtype, seq in overruns[self._overruns_seen:]
                if d == "outbound"]
        self._overruns_seen = len(overruns)
        got.sort(key=lambda e: e[0])
        for seq, rej, mtype, words, cycle in got:
            self.events.append((1, rej, mtype, words, seq, cycle))
        return got

    def post(self, mtype, words):
        """machine.post, recorded; returns its result."""
        m = self.machine
        result = m.post(mtype, list(words))
        if result == "too_long":
            raise ValueError(f"a {len(words)}-word message is longer than the mailbox takes")
        self.events.append((0, result == "overrun", mtype, [int(w) for w in words], self.next_in_sequence, m.cycle))
        self.next_in_sequence += 1
        return result


def run_host_messages(machine, messages, tail_cycles=200_000):
    """Posts (type, words, cycle) host messages at their cycles into a loaded
    Machine, as c30replay does, and returns the recorded events."""
    rec = Recorder(machine)
    end = machine.run_until_idle(machine.cycle + 1_000_000)
    for mtype, words, cycle in messages:
        if end != "cycle_limit":
            break
        end = machine.run_until(max(int(cycle), machine.cycle))
        rec.take()
        if end == "cycle_limit":
            rec.post(mtype, words)
    if end == "cycle_limit":
        end = machine.run_until_idle(machine.cycle + tail_cycles)
    rec.take()
    if end != "cycle_limit":
        msg, pc, cycle = machine.fault
        raise RuntimeError(f"the DSP stopped: {end} at PC 0x{machine.pc:06X}, cycle {machine.cycle}" +
                           (f" ({msg})" if msg else ""))
    return rec.events
