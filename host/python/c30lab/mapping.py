"""`c30trace map`: a CAN log that did not come from c30lab (say, candump of a
real drive's sensor frames) turned into host->DSP mailbox messages through a
mapping file, so a firmware runs against recorded real data (docs/python.md
"Mapping foreign logs").

A mapping file (TOML) names a DBC that decodes the log, the mailbox message to
build (a c30lab.protocol layout name such as SAMPLE), the DBC message whose
every frame emits one, and where each word comes from:

    dbc = "drive.dbc"                 # relative to this file
    message = "SAMPLE"
    trigger = "JointState"            # one SAMPLE per JointState frame
    [words]
    q0 = "JointState.pos1"            # MESSAGE.SIGNAL: its latest decoded (physical) value
    qd0 = { signal = "JointVel.vel1", scale = 0.001, offset = 0.0 }
    qr0 = 0.0                         # a constant
    [[prelude]]                       # messages posted before the first one (e.g. CONFIG, RESET)
    message = "CONFIG_PID"
    words = { joint = 0, kind = 2, Kp = 100.0, KiT = 0.5, Kd = 10.0, clamp = 0.0 }

Unmapped words are 0, except a layout's `index` word, which counts the emitted
messages (0, 1, ...). C30 float words get the C30 single nearest to the value.
"""
import math
import pathlib
import re
import tomllib

from . import c30float, protocol
from .trace import TraceError, read_log_text

_LINE = re.compile(r"\((\d{1,10})\.(\d{6})\) (\S+) ([0-9A-Fa-f]{3}|[0-9A-Fa-f]{8})#(#[0-9A-Fa-f])?([0-9A-Fa-f]*|R\d*)$")
_TOP_KEYS = {"dbc", "message", "trigger", "words", "prelude", "start_cycle", "prelude_gap_cycles", "clkin_hz"}


class Source:
    """Where a word comes from: a constant, or a DBC signal scaled."""

    def __init__(self, const=None, message=None, signal=None, scale=1.0, offset=0.0):
        self.const, self.message, self.signal, self.scale, self.offset = const, message, signal, scale, offset


# The largest C30 single, (2 - 2^-23) * 2^127: a value beyond it would saturate without a word said.
_C30_SINGLE_MAX = (2.0 - 2.0 ** -23) * 2.0 ** 127


def _number(value, where, file, line=0):
    """A finite int or float from the mapping or the log, else a TraceError naming it."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TraceError(file, line, f"{where}: {value!r} is not a finite number")
    return value


def _whole(doc, key, default, file, minimum):
    """A whole number (40000000, or 40000000.0 as TOML may spell it) >= minimum, else a TraceError naming the key."""
    v = doc.get(key, default)
    if isinstance(v, float) and math.isfinite(v) and v.is_integer():
        v = int(v)
    if isinstance(v, bool) or not isinstance(v, int) or v < minimum:
        raise TraceError(file, 0, f"{key}: {v!r} is not a whole number >= {minimum}")
    return v


def _word(kind, value, where, file, line=0):
    value = _number(value, where, file, line)
    if kind == "f":
        if abs(value) > _C30_SINGLE_MAX:
            raise TraceError(file, line, f"{where}: {value} is beyond the C30 single-precision range "
                                         f"(|x| <= {_C30_SINGLE_MAX:.7g})")
        return int(c30float.from_float64([float(value)])[0])
    if not float(value).is_integer():  # an integer word (a joint, a kind, an index): no silent rounding
        raise TraceError(file, line, f"{where}: {value} is not a whole number (the word is an integer)")
    v = int(value)
    if v < 0 or v > 0xFFFFFFFF:
        raise TraceError(file, line, f"{where}: {value} does not fit an unsigned 32-bit word")
    return v


def _layout(name, where, file):
    try:
        return protocol.layout(name)
    except KeyError:
        names = ", ".join(n for n, _ in protocol.LAYOUTS.values())
        raise TraceError(file, 0, f"{where}: no mailbox message '{name}' (one of {names})") from None


class Mapping:
    def __init__(self, path):
        import cantools

        self.path = pathlib.Path(path)
        f = str(self.path)
        try:
            doc = tomllib.loads(self.path.read_text())
        except tomllib.TOMLDecodeError as e:
            raise TraceError(f, 0, f"not valid TOML: {e}") from None
        except OSError as e:
            raise TraceError(f, 0, f"cannot read: {e.strerror}") from None
        unknown = set(doc) - _TOP_KEYS
        if unknown:
            raise TraceError(f, 0, f"unknown key(s) {', '.join(sorted(unknown))} (known: {', '.join(sorted(_TOP_KEYS))})")
        for key in ("dbc", "message", "trigger"):
            if not isinstance(doc.get(key), str):
                raise TraceError(f, 0, f"'{key}' (a string) is required")
        dbc_path = self.path.parent / doc["dbc"]
        try:
            self.db = cantools.database.load_file(str(dbc_path))
        except (OSError, cantools.database.UnsupportedDatabaseFormatError) as e:
            raise TraceError(str(dbc_path), 0, f"cannot load the DBC: {e}") from None
        self.dbc_path = dbc_path
        (self.direction, self.type, self.nwords), self.layout = _layout(doc["message"], "message", f)
        if self.direction != protocol.H2D:
            raise TraceError(f, 0, f"message: {doc['message']} is not a host->DSP message")
        self.message = doc["message"]
        self.trigger = self._dbc_message(doc["trigger"], "trigger")
        self.clkin_hz = _whole(doc, "clkin_hz", 40_000_000, f, 0)
        if not 1_000_000 <= self.clkin_hz <= 100_000_000:  # the clocks a Machine (and c30replay) runs
            raise TraceError(f, 0, f"clkin_hz: {self.clkin_hz} is outside 1 MHz to 100 MHz "
                                   "(1000000 to 100000000)")
        self.start_cycle = _whole(doc, "start_cycle", 10_000, f, 0)
        self.prelude_gap = _whole(doc, "prelude_gap_cycles", 200_000, f, 0)
        names = [n for n, _, _ in self.layout]
        self.sources = {}
        words = doc.get("words", {})
        if not isinstance(words, dict):
            raise TraceError(f, 0, "[words] must be a table")
        for name, spec in words.items():
            where = f"words.{name}"
            if name not in names:
                raise TraceError(f, 0, f"{where}: {self.message} has no word '{name}' (its words: {' '.join(names)})")
            if isinstance(spec, bool):
                raise TraceError(f, 0, f"{where}: a number, 'MESSAGE.SIGNAL' or {{signal = ...}} expected")
            if isinstance(spec, (int, float)):
                kind = next(k for n, k, _ in self.layout if n == name)
                _word(kind, spec, where, f)  # out of range or not finite: said now, not at the first frame
                self.sources[name] = Source(const=float(spec))
                continue
            if isinstance(spec, str):
                spec = {"signal": spec}
            if not isinstance(spec, dict) or not isinstance(spec.get("signal"), str) or \
                    set(spec) - {"signal", "scale", "offset"}:
                raise TraceError(f, 0, f"{where}: a number, 'MESSAGE.SIGNAL' or {{signal, scale, offset}} expected")
            msg_name, _, sig_name = spec["signal"].partition(".")
            msg = self._dbc_message(msg_name, where)
            if sig_name not in [s.name for s in msg.signals]:
                raise TraceError(f, 0, f"{where}: DBC message {msg.name} has no signal '{sig_name}'")
            self.sources[name] = Source(message=msg.name, signal=sig_name,
                                        scale=float(_number(spec.get("scale", 1.0), f"{where}.scale", f)),
                                        offset=float(_number(spec.get("offset", 0.0), f"{where}.offset", f)))
        self.prelude = []
        for i, entry in enumerate(doc.get("prelude", [])):
            where = f"prelude[{i}]"
            if not isinstance(entry, dict) or not isinstance(entry.get("message"), str):
                raise TraceError(f, 0, f"{where}: needs message = \"NAME\"")
            (d, mtype, nwords), sig = _layout(entry["message"], where, f)
            vals = entry.get("words", {})
            signames = [n for n, _, _ in sig]
            for k in vals:
                if k not in signames:
                    raise TraceError(f, 0, f"{where}: {entry['message']} has no word '{k}'")
            self.prelude.append((mtype, [_word(kind, vals.get(n, 0), f"{where}.{n}", f) for n, kind, _ in sig]))

    def _dbc_message(self, name, where):
        try:
            return self.db.get_message_by_name(name)
        except KeyError:
            raise TraceError(str(self.path), 0, f"{where}: no message '{name}' in {self.dbc_path.name}") from None


def read_candump(path):
    """(line, us, can_id, data) of every frame of a candump -L log (data None for a remote frame);
    as strict as the trace reader (c30lab.trace): every problem is a TraceError with its line."""
    p = pathlib.Path(path)
    name = str(p)
    if not p.is_file():
        raise TraceError(name, 0, "cannot read the file")
    _, text = read_log_text(p)
    if not text:
        raise TraceError(name, 0, "empty log: no frames to map")
    if not text.endswith("\n"):
        raise TraceError(name, text.count("\n") + 1, "truncated line (the file ends without an end of line)")
    frames, last = [], -1
    for n, line in enumerate(text.split("\n")[:-1], 1):
        if not line:
            raise TraceError(name, n, "empty line")
        if line.endswith("\r"):
            raise TraceError(name, n, "carriage return at the end of the line (candump logs end lines with LF)")
        m = _LINE.fullmatch(line)
        if not m:
            raise TraceError(name, n, "not a candump line '(SECONDS.MICROS) IFACE ID#DATA' or 'ID##F DATA'")
        us = int(m[1]) * 1_000_000 + int(m[2])
        if us < last:
            raise TraceError(name, n, "timestamp before the previous line's")
        last = us
        can_id, fd, data = int(m[4], 16), m[5] is not None, m[6]
        if len(m[4]) == 8 and can_id > 0x1FFFFFFF:
            raise TraceError(name, n, f"unknown ID {m[4]}: more than 29 bits")
        if data.startswith("R"):
            if fd:
                raise TraceError(name, n, "a remote frame with CAN FD flags (CAN FD has no remote frames)")
            frames.append((n, us, can_id, None))  # no signals: convert counts it
            continue
        if len(data) % 2:
            raise TraceError(name, n, "odd number of data hex digits (truncated or corrupt frame)")
        if len(data) // 2 > (64 if fd else 8):
            raise TraceError(name, n, f"{len(data) // 2} data bytes (a {'CAN FD' if fd else 'classic CAN'} frame "
                                      f"holds at most {64 if fd else 8})")
        frames.append((n, us, can_id, bytes.fromhex(data)))
    return frames


def convert(mapping, frames, log_name="log", strict=False):
    """Host messages [(type, words, cycle)] from decoded frames, and counts."""
    import cantools

    stats = {"frames": len(frames), "decoded": 0, "unknown_id": 0, "remote": 0, "triggers_before_all_signals": 0,
             "emitted": 0}
    latest = {}
    by_id = {}
    out = [(mtype, words, mapping.start_cycle + i * mapping.prelude_gap) for i, (mtype, words) in
           enumerate(mapping.prelude)]
    first = mapping.start_cycle + len(mapping.prelude) * mapping.prelude_gap
    us0 = None
    needed = {(s.message, s.signal) for s in mapping.sources.values() if s.message}
    for line, us, can_id, data in frames:
        if data is None:  # a remote frame carries no signals: counted, or with strict an error
            if strict:
                raise TraceError(log_name, line, f"remote frame (ID 0x{can_id:X}): it carries no signals")
            stats["remote"] += 1
            continue
        msg = by_id.get(can_id)
        if msg is None and can_id not in by_id:
            try:
                msg = mapping.db.get_message_by_frame_id(can_id)
            except KeyError:
                msg = None
            by_id[can_id] = msg
        if msg is None:
            if strict:
                raise TraceError(log_name, line, f"ID 0x{can_id:X} is not in {mapping.dbc_path.name}")
            stats["unknown_id"] += 1
            continue
        try:
            values = msg.decode(data, decode_choices=False)
        except (cantools.database.DecodeError, ValueError) as e:
            raise TraceError(log_name, line, f"{msg.name}: cannot decode {len(data)} data bytes: {e}") from None
        stats["decoded"] += 1
        for k, v in values.items():
            latest[(msg.name, k)] = v
        if msg.name != mapping.trigger.name:
            continue
        if not needed <= latest.keys():
            stats["triggers_before_all_signals"] += 1
            continue
        if us0 is None:
            us0 = us
        words = []
        for name, kind, _ in mapping.layout:
            s = mapping.sources.get(name)
            if s is None:
                v = stats["emitted"] if name == "index" else 0.0
            elif s.message is None:
                v = s.const
            else:
                v = float(latest[(s.message, s.signal)]) * s.scale + s.offset
            words.append(_word(kind, v, f"{mapping.message}.{name}", log_name, line))
        cycle = first + (us - us0) * mapping.clkin_hz // 2_000_000
        out.append((mapping.type, words, cycle))
        stats["emitted"] += 1
    return out, stats


def host_events(messages):
    """Host-only trace events (every post accepted, sequence = order)."""
    return [(0, False, mtype, words, k, cycle) for k, (mtype, words, cycle) in enumerate(messages)]
