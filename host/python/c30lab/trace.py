"""Traces (docs/traces.md) into numpy: the candump .log / .log.gz (strictly,
errors with line numbers), Vector .asc / .blf (through python-can's readers),
and the JSON sidecar with the exact cycle stamps. Mirrors host/trace/reader.cpp.
"""
import gzip
import hashlib
import json
import pathlib
import re

import numpy as np

from . import c30float, protocol

DIRECTION_BIT, REJECTED_BIT = 28, 27
TYPE_SHIFT, WORDS_SHIFT, FRAME_SHIFT = 19, 12, 10
SEQUENCE_BITS = 10
SEQUENCE_MASK = (1 << SEQUENCE_BITS) - 1
WORDS_PER_FRAME = 16
FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)

MESSAGE_DTYPE = np.dtype([
    ("direction", "u1"), ("rejected", "?"), ("type", "u1"), ("nwords", "u1"),
    ("sequence", "u8"), ("cycle", "u8"), ("us", "u8"), ("line", "u8"), ("words", "u4", (64,)),
])


class TraceError(Exception):
    """Bad input: names the file and, where there is one, the line (or frame)."""

    def __init__(self, file, line, message):
        self.file, self.line, self.message = str(file), line, message
        super().__init__(f"{file}:{line}: {message}" if line else f"{file}: {message}")


def encode_id(direction, rejected, mtype, nwords, frame, sequence):
    return (direction << DIRECTION_BIT) | (int(rejected) << REJECTED_BIT) | (mtype << TYPE_SHIFT) | \
        (nwords << WORDS_SHIFT) | (frame << FRAME_SHIFT) | (sequence & SEQUENCE_MASK)


def decode_id(can_id):
    return ((can_id >> DIRECTION_BIT) & 1, bool((can_id >> REJECTED_BIT) & 1), (can_id >> TYPE_SHIFT) & 0xFF,
            (can_id >> WORDS_SHIFT) & 0x7F, (can_id >> FRAME_SHIFT) & 3, can_id & SEQUENCE_MASK)


def frame_count(nwords):
    return 1 if nwords == 0 else (nwords + WORDS_PER_FRAME - 1) // WORDS_PER_FRAME


def words_in_frame(nwords, frame):
    return max(0, min(WORDS_PER_FRAME, nwords - frame * WORDS_PER_FRAME))


def fd_length(nbytes):
    return next(length for length in FD_LENGTHS if length >= nbytes)


def cycle_to_us(cycle, clkin_hz):
    """Exact: round(cycle * 2e6 / clkin_hz), ties up (python ints do not overflow)."""
    return (int(cycle) * 4_000_000 + clkin_hz) // (2 * clkin_hz)


def sidecar_path(log):
    p = pathlib.Path(log)
    name = p.name
    if name.endswith(".gz"):
        name = name[:-3]
    for ext in (".log", ".asc", ".blf"):
        if name.endswith(ext):
            name = name[: -len(ext)]
            break
    return p.with_name(name + ".json")


_LINE = re.compile(r"\((\d{1,10})\.(\d{6})\) (\S+) ([0-9A-Fa-f]+)(#.*)")


class _Frame:
    __slots__ = ("us", "channel", "can_id", "data", "where")

    def __init__(self, us, channel, can_id, data, where):
        self.us, self.channel, self.can_id, self.data, self.where = us, channel, can_id, data, where


_HEX_DIGITS = frozenset("0123456789abcdefABCDEF")
# As the C++ reader says it (host/trace/reader.cpp).
_SPACE_IN_DATA = "a space in the data (candump writes the data bytes as one run of hex digits)"


def _parse_log_lines(text, name):
    """candump lines -> frames; every problem is a TraceError with its line number."""
    if text and not text.endswith("\n"):
        raise TraceError(name, text.count("\n") + 1, "truncated line (the file ends without an end of line)")
    lines = text.split("\n")[:-1] if text else []
    for n, line in enumerate(lines, 1):
        if not line:
            raise TraceError(name, n, "empty line")
        if line.endswith("\r"):
            raise TraceError(name, n, "carriage return at the end of the line (candump logs end lines with LF)")
        m = _LINE.fullmatch(line)
        if not m:
            raise TraceError(name, n, "not a candump line '(SECONDS.MICROSECONDS) INTERFACE ID##FLAGS DATA'")
        sec, micro, channel, ident, rest = m.groups()
        if len(ident) == 3:
            raise TraceError(name, n, f"unknown ID {ident}: an 11-bit ID (c30lab frames have 29-bit IDs)")
        if len(ident) != 8:
            raise TraceError(name, n, f"bad CAN ID '{ident}' (expected 8 hex digits)")
        can_id = int(ident, 16)
        if can_id > 0x1FFFFFFF:
            raise TraceError(name, n, f"unknown ID {ident}: more than 29 bits")
        if not rest.startswith("##"):
            if rest[1:2] == "R":
                raise TraceError(name, n, "remote frame (c30lab frames are CAN FD data frames)")
            raise TraceError(name, n, "classic CAN frame 'ID#data' (c30lab frames are CAN FD: 'ID##' + flags + data)")
        body = rest[2:]
        if not body or body[0] not in "0123456789abcdefABCDEF":
            raise TraceError(name, n, "expected the CAN FD flags digit after '##'")
        hexdata = body[1:]
        # What is not a hex digit is named first (bytes.fromhex would skip
        # spaces): a space, or one trailing the line, is no truncated frame.
        bad = next((c for c in hexdata if c not in _HEX_DIGITS), None)
        if bad is not None:
            raise TraceError(name, n, _SPACE_IN_DATA if bad in " \t" else "bad hex digit in the data")
        if len(hexdata) % 2:
            raise TraceError(name, n, "odd number of data hex digits (truncated or corrupt frame)")
        if len(hexdata) > 128:
            raise TraceError(name, n, "more than 64 data bytes")
        data = bytes.fromhex(hexdata)
        yield _Frame(int(sec) * 1_000_000 + int(micro), channel, can_id, data, n)


# The lines of an ASC file that are not frames: python-can's ASCReader passes over them (and over
# any line it does not understand); the reader here accepts these and refuses every other line.
_ASC_META = re.compile(r"date\s.*|base\s+(hex|dec)(\s+timestamps\s+(absolute|relative))?|(no\s+)?internal\s+events"
                       r"\s+logged|//.*|begin\s+triggerblock(\s.*)?|end\s+triggerblock|\d+\.\d+\s+start\s+of\s+measurement",
                       re.IGNORECASE)


class _CountedLines:
    """A text's lines for python-can's ASCReader, counted: the frame it yields is on line `n`."""

    def __init__(self, lines):
        self._lines, self.n = lines, 0

    def __iter__(self):
        return self

    def __next__(self):
        if self.n == len(self._lines):
            raise StopIteration
        self.n += 1
        return self._lines[self.n - 1]

    def close(self):
        pass


def _asc_messages(path, name):
    """(line number, python-can Message) of every frame of an .asc file. Every line is a frame
    python-can reads or an ASC header/meta line (_ASC_META): nothing is skipped."""
    import can

    raw = path.read_bytes()
    try:
        text = raw.decode("ascii")
    except UnicodeDecodeError as e:
        raise TraceError(name, raw[: e.start].count(b"\n") + 1,
                         "non-ASCII byte (an ASC log is ASCII text: is this a BLF or another binary file?)") from None
    if not text:
        raise TraceError(name, 0, "empty file: not an ASC log (no 'date'/'base' header)")
    if not text.endswith("\n"):
        raise TraceError(name, text.count("\n") + 1, "truncated line (the file ends without an end of line)")
    lines = [line + "\n" for line in text.split("\n")[:-1]]
    src = _CountedLines(lines)
    out, done = [], 0

    def check_skipped(upto):  # lines python-can read without yielding a frame: only header/meta lines
        for n in range(done + 1, upto + 1):
            if not _ASC_META.fullmatch(lines[n - 1].strip()):
                raise TraceError(name, n, "not a CAN frame python-can's ASC reader reads, nor an ASC header line "
                                          f"({lines[n - 1].strip()[:40]!r})")

    it = iter(can.ASCReader(src))
    while True:
        try:
            msg = next(it)
        except StopIteration:
            break
        except Exception as e:  # python-can's parser fails with whatever the bad line makes it raise
            raise TraceError(name, src.n, f"python-can cannot read this ASC line: {type(e).__name__}: {e}") from None
        check_skipped(src.n - 1)
        done = src.n
        out.append((src.n, msg))
    check_skipped(len(lines))
    metas = [line.strip().lower() for line in lines if _ASC_META.fullmatch(line.strip())]
    if not any(m.startswith(("date", "base")) for m in metas):
        raise TraceError(name, 0, "not an ASC log: no 'date' or 'base' header line")
    begin = [n for n, line in enumerate(lines, 1) if re.match(r"begin\s+triggerblock", line.strip(), re.IGNORECASE)]
    if begin and not re.fullmatch(r"end\s+triggerblock", lines[-1].strip(), re.IGNORECASE):
        raise TraceError(name, len(lines), f"truncated: the file ends without the 'End TriggerBlock' that closes "
                                           f"the 'Begin Triggerblock' of line {begin[-1]}")
    return out


def _blf_messages(path, name):
    """(frame number, python-can Message) of every object of a .blf file; a file whose size or
    object count is not its header's (truncated, or holding objects python-can skips) is an error."""
    import can
    from can.io.blf import FILE_HEADER_STRUCT

    size = path.stat().st_size
    with open(path, "rb") as fh:
        head = fh.read(FILE_HEADER_STRUCT.size)
    if not size:
        raise TraceError(name, 0, "empty file: not a BLF log")
    if head[:4] != b"LOGG" or len(head) < 4:
        raise TraceError(name, 0, "not a BLF log (it does not start with a 'LOGG' header: is this an ASC or another file?)")
    if len(head) < FILE_HEADER_STRUCT.size:
        raise TraceError(name, 0, f"truncated: {size} bytes, less than a BLF file header ({FILE_HEADER_STRUCT.size})")
    header = FILE_HEADER_STRUCT.unpack(head)
    if header[10] != size:
        raise TraceError(name, 0, f"truncated: its header says {header[10]} bytes, the file has {size}"
                         if size < header[10] else f"its header says {header[10]} bytes, the file has {size}")
    out = []
    try:
        reader = can.BLFReader(str(path))
        out = [(n, msg) for n, msg in enumerate(reader, 1)]
        tail = len(getattr(reader, "_tail", b""))  # python-can 4.x: bytes of the last container left unparsed
    except Exception as e:  # python-can's parser fails with whatever the bad data makes it raise
        raise TraceError(name, 0, f"python-can cannot read the BLF file: {type(e).__name__}: {e}") from None
    if tail:
        raise TraceError(name, len(out) + 1, f"truncated: {tail} bytes after frame {len(out)} make no whole object")
    if len(out) != reader.object_count:
        raise TraceError(name, 0, f"its header counts {reader.object_count} objects, python-can read {len(out)} CAN "
                                  "frames (a damaged file, or objects that are not CAN frames: nothing is skipped)")
    return out


def _python_can_frames(path, name):
    """Frames of an .asc/.blf file through python-can; 'where' is the line (ASC) or frame (BLF) number."""
    messages = _asc_messages(path, name) if str(path).endswith(".asc") else _blf_messages(path, name)
    for n, msg in messages:
        # CAN FD has no remote frames: python-can's ASC reader reports an empty
        # CAN FD data frame (a message without words, e.g. RESET) as one.
        empty_fd = msg.is_remote_frame and msg.is_fd and len(msg.data) == 0
        if msg.is_error_frame or (msg.is_remote_frame and not empty_fd):
            raise TraceError(name, n, "error or remote frame (c30lab frames are CAN FD data frames)")
        if not msg.is_extended_id:
            raise TraceError(name, n, f"unknown ID {msg.arbitration_id:03X}: an 11-bit ID")
        if not msg.is_fd:
            raise TraceError(name, n, "classic CAN frame (c30lab frames are CAN FD)")
        # ASC/BLF number their channels: the candump interface name is not kept there.
        yield _Frame(int(round(msg.timestamp * 1e6)), "c30mbx", msg.arbitration_id, bytes(msg.data), n)


def _assemble(frames, name, clkin_hz, where="line"):
    rows, channel = [], None
    last_us, last_seq = None, {}
    cur = None  # [direction, rejected, type, nwords, seq_low, us, first, words, next_frame, frames_needed]
    for f in frames:
        def fail(msg):
            raise TraceError(name, f.where, msg)

        if channel is None:
            channel = f.channel
        elif f.channel != channel:
            fail(f"interface '{f.channel}' differs from '{channel}' of the {where}s before")
        if last_us is not None and f.us < last_us:
            fail(f"out-of-order timestamp {f.us // 10**6}.{f.us % 10**6:06d} "
                 f"(the {where} before has {last_us // 10**6}.{last_us % 10**6:06d})")
        last_us = f.us
        d, rej, mtype, nwords, frame, seq_low = decode_id(f.can_id)
        if nwords > 64:
            fail(f"unknown ID {f.can_id:08X}: word count {nwords} over 64")
        if frame >= frame_count(nwords):
            fail(f"unknown ID {f.can_id:08X}: frame {frame} of a {nwords}-word message "
                 f"(which has {frame_count(nwords)})")
        if rej and d == protocol.D2H and nwords:
            fail(f"unknown ID {f.can_id:08X}: a rejected reply with words (the mailbox keeps none)")
        nw = words_in_frame(nwords, frame)
        if len(f.data) != fd_length(4 * nw):
            fail(f"frame {frame} of a {nwords}-word message needs {fd_length(4 * nw)} data bytes, "
                 f"the {where} has {len(f.data)}")
        if any(f.data[4 * nw:]):
            fail(f"padding byte {4 * nw + next(i for i, b in enumerate(f.data[4 * nw:]) if b)} is not zero")
        if cur is not None:
            if frame == 0:
                fail(f"a new message starts, but the message at {where} {cur[6]} lacks frame {cur[8]} of {cur[9]}")
            if (frame, d, rej, mtype, nwords, seq_low) != (cur[8], cur[0], cur[1], cur[2], cur[3], cur[4]):
                fail(f"frame does not continue the message at {where} {cur[6]} (expected its frame {cur[8]})")
            if f.us != cur[5]:
                fail(f"frame {frame} has another timestamp than frame 0 ({where} {cur[6]})")
        else:
            if frame != 0:
                fail(f"frame {frame} without the frames before it")
            cur = [d, rej, mtype, nwords, seq_low, f.us, f.where, [], 0, frame_count(nwords)]
        cur[7].append(f.data[: 4 * nw])
        cur[8] += 1
        if cur[8] == cur[9]:
            seq = seq_low
            if d in last_seq:
                seq = ((last_seq[d] + 1) & ~SEQUENCE_MASK) | seq_low
                if seq <= last_seq[d]:
                    seq += 1 << SEQUENCE_BITS
                # The same low bits as the previous message of its direction: 1023
                # messages missing, or a --bus-view export (sequence bits cleared).
                if seq == last_seq[d] + (1 << SEQUENCE_BITS):
                    raise TraceError(name, cur[6], f"sequence number {seq_low} again right after the previous "
                                     f"{'DSP->host' if d else 'host->DSP'} message (1023 messages missing?); a "
                                     "c30trace --bus-view export is for CAN tools, not a trace c30lab reads")
            last_seq[d] = seq
            words = np.frombuffer(b"".join(cur[7]), dtype="<u4")
            rows.append((d, rej, mtype, nwords, seq, cur[5] * clkin_hz // 2_000_000, cur[5], cur[6], words))
            cur = None
    if cur is not None:
        raise TraceError(name, cur[6], f"truncated: the message lacks frame {cur[8]} of {cur[9]} at the end of the file")
    msgs = np.zeros(len(rows), dtype=MESSAGE_DTYPE)
    for i, (d, rej, mtype, nwords, seq, cycle, us, line, words) in enumerate(rows):
        msgs[i]["direction"], msgs[i]["rejected"], msgs[i]["type"], msgs[i]["nwords"] = d, rej, mtype, nwords
        msgs[i]["sequence"], msgs[i]["cycle"], msgs[i]["us"], msgs[i]["line"] = seq, cycle, us, line
        msgs[i]["words"][:nwords] = words
    return msgs, channel


CLKIN_MIN_HZ, CLKIN_MAX_HZ = 1_000_000, 100_000_000  # as c30run, c30lab and Machine


def _get(j, path, kind, file):
    cur = j
    for key in path.split("."):
        if not isinstance(cur, dict) or key not in cur:
            raise TraceError(file, 0, f"sidecar lacks '{path}'")
        cur = cur[key]
    ok = {"str": isinstance(cur, str), "uint": _is_uint(cur), "bool": isinstance(cur, bool),
          "list": isinstance(cur, list), "dict": isinstance(cur, dict),
          "number": isinstance(cur, (int, float)) and not isinstance(cur, bool)}[kind]
    if not ok:
        what = {"str": "a string", "uint": "an unsigned integer", "bool": "true or false", "list": "an array",
                "dict": "an object", "number": "a number"}[kind]
        raise TraceError(file, 0, f"sidecar '{path}' is not {what}")
    return cur


def _is_uint(v):
    """A JSON unsigned integer as nlohmann::json reads one (no bool, no float, no more than 64 bits)."""
    return isinstance(v, int) and not isinstance(v, bool) and 0 <= v < 1 << 64


def _check_setup(j, file):
    """machine.bus, machine.on_unmapped, machine.timer_match (written together): the checks of
    read_setup in host/trace/reader.cpp, so both readers refuse the same sidecars."""
    _get(j, "machine.bus.microcomputer_mode", "bool", file)
    for key in ("primary_memory", "expansion_memory"):
        for r in _get(j, f"machine.bus.{key}", "list", file):
            if not (isinstance(r, list) and len(r) == 2 and _is_uint(r[0]) and _is_uint(r[1])
                    and r[0] <= r[1] <= 0xFFFFFF):
                raise TraceError(file, 0, f"sidecar 'machine.bus.{key}' entries must be [first, last] word addresses, "
                                          "first <= last <= 0xFFFFFF")
    for key in ("primary_ready_wait_states", "expansion_ready_wait_states"):
        if _get(j, f"machine.bus.{key}", "uint", file) > 255:
            raise TraceError(file, 0, f"sidecar machine.bus.{key} over 255")
    if _get(j, "machine.on_unmapped", "str", file) not in ("warn", "stop"):
        raise TraceError(file, 0, "sidecar machine.on_unmapped is neither warn nor stop")
    if _get(j, "machine.timer_match", "str", file) not in ("next_increment", "match"):
        raise TraceError(file, 0, "sidecar machine.timer_match is neither next_increment nor match")


def _apply_sidecar(msgs, channel, side_text, side_name, log_name, log_sha256, where):
    try:
        j = json.loads(side_text)
    except ValueError as e:
        raise TraceError(side_name, 0, f"sidecar is not valid JSON: {e}") from None
    if not isinstance(j, dict):
        raise TraceError(side_name, 0, "sidecar is not a JSON object")
    if _get(j, "format", "str", side_name) != "c30lab-trace":
        raise TraceError(side_name, 0, 'sidecar \'format\' is not "c30lab-trace"')
    if _get(j, "format_version", "uint", side_name) != 1:
        raise TraceError(side_name, 0, "sidecar format_version is not 1")
    clk = _get(j, "clock.clkin_hz", "uint", side_name)
    if not CLKIN_MIN_HZ <= clk <= CLKIN_MAX_HZ:
        raise TraceError(side_name, 0, f"sidecar clock.clkin_hz {clk} is outside 1 MHz to 100 MHz (the C30 tools' range)")
    cs = _get(j, "clock.cycle_seconds", "number", side_name)
    if not abs(cs - 2.0 / clk) <= 1e-12 * (2.0 / clk):
        raise TraceError(side_name, 0, f"sidecar clock.cycle_seconds {cs:.17g} is not 2 / clock.clkin_hz ({2.0 / clk:.17g})")
    for key in ("c30lab_version", "channel", "machine.mode", "firmware.path", "firmware.sha256", "experiment.config"):
        _get(j, key, "str", side_name)
    for key in ("machine.inbound_depth", "machine.outbound_depth", "machine.interrupt_pin", "messages.count"):
        _get(j, key, "uint", side_name)
    # The same machine checks as the C++ reader (host/trace/reader.cpp), so both tools refuse the same sidecars.
    machine = j["machine"]
    if machine["mode"] not in ("cycle", "functional"):
        raise TraceError(side_name, 0, "sidecar machine.mode is neither cycle nor functional")
    for key in ("inbound_depth", "outbound_depth", "interrupt_pin"):
        if machine[key] > 1024:
            raise TraceError(side_name, 0, f"sidecar machine.{key} out of range")
    for key in ("inbound_depth", "outbound_depth"):
        if machine[key] == 0:
            raise TraceError(side_name, 0, f"sidecar machine.{key} is 0 (at least 1)")
    if machine["interrupt_pin"] > 3:
        raise TraceError(side_name, 0, "sidecar machine.interrupt_pin over 3")
    if "bus" in machine:  # optional (older sidecars, foreign logs), as in the C++ reader
        _check_setup(j, side_name)
    count = j["messages"]["count"]
    cycles, seqs = _get(j, "messages.cycle", "list", side_name), _get(j, "messages.sequence", "list", side_name)
    if len(cycles) != count or len(seqs) != count:
        raise TraceError(side_name, 0,
                         "sidecar messages.cycle and messages.sequence must be arrays of messages.count entries")
    if len(msgs) and j["channel"] != channel:
        raise TraceError(side_name, 0, f"sidecar channel '{j['channel']}' but the log's interface is '{channel}'")
    if count != len(msgs):
        raise TraceError(side_name, 0, f"sidecar has {count} messages, {log_name} has {len(msgs)}")
    for k, (c, s) in enumerate(zip(cycles, seqs)):
        if not (_is_uint(c) and _is_uint(s)):
            raise TraceError(side_name, 0, f"sidecar messages entry {k} is not an unsigned integer")
    cyc = np.array(cycles, dtype=np.uint64)
    seq = np.array(seqs, dtype=np.uint64)
    us = np.array([cycle_to_us(c, clk) for c in cycles], dtype=np.uint64)
    bad = np.nonzero(us != msgs["us"])[0]
    if len(bad):
        k = int(bad[0])
        t, u = int(msgs["us"][k]), int(us[k])
        raise TraceError(log_name, int(msgs["line"][k]),
                         f"timestamp {t // 10**6}.{t % 10**6:06d} does not match the sidecar's cycle {cycles[k]} "
                         f"(= {u // 10**6}.{u % 10**6:06d} s at {clk} Hz)")
    bad = np.nonzero((seq & SEQUENCE_MASK) != (msgs["sequence"] & SEQUENCE_MASK))[0]
    if len(bad):
        k = int(bad[0])
        raise TraceError(log_name, int(msgs["line"][k]),
                         f"sequence bits {int(msgs['sequence'][k]) & SEQUENCE_MASK} of the ID do not match "
                         f"the sidecar's sequence {seqs[k]}")
    if len(cyc) > 1 and np.any(cyc[1:] < cyc[:-1]):
        k = int(np.nonzero(cyc[1:] < cyc[:-1])[0][0]) + 1
        raise TraceError(log_name, int(msgs["line"][k]),
                         f"sidecar cycle {cycles[k]} of this message is before the previous message's")
    for d in (0, 1):
        idx = np.nonzero(msgs["direction"] == d)[0]
        s = seq[idx]
        if len(s) > 1 and np.any(s[1:] <= s[:-1]):
            k = int(idx[int(np.nonzero(s[1:] <= s[:-1])[0][0]) + 1])
            raise TraceError(log_name, int(msgs["line"][k]), f"sidecar sequence {seqs[k]} is not above the previous "
                             "message's in its direction")
    if "end_cycle" in j["messages"]:  # optional: where the capture stopped watching (docs/traces.md)
        end = _get(j, "messages.end_cycle", "uint", side_name)
        if len(cycles) and end < cycles[-1]:
            raise TraceError(side_name, 0, f"sidecar messages.end_cycle {end} is before the last message's cycle "
                             f"{cycles[-1]}")
    if "log_sha256" in j:
        _get(j, "log_sha256", "str", side_name)
    if log_sha256 is not None and "log_sha256" in j and j["log_sha256"] != log_sha256:
        raise TraceError(side_name, 0, f"sidecar log_sha256 does not match {log_name} "
                         "(the log was changed after capture)")
    msgs["cycle"], msgs["sequence"] = cyc, seq
    return j


class Trace:
    """A trace: `messages` (structured array, MESSAGE_DTYPE, log order), `sidecar`
    (the parsed JSON, or None), `clkin_hz`, `channel`."""

    def __init__(self, messages, sidecar, clkin_hz, channel, path):
        self.messages, self.sidecar, self.clkin_hz, self.channel, self.path = messages, sidecar, clkin_hz, channel, path

    @property
    def has_sidecar(self):
        return self.sidecar is not None

    @property
    def cycle_seconds(self):
        return 2.0 / self.clkin_hz

    def times(self, msgs=None):
        """Emulated seconds of messages (exact cycles with a sidecar, else the 1 us timestamps)."""
        m = self.messages if msgs is None else msgs
        return m["cycle"].astype(np.float64) * self.cycle_seconds

    def select(self, name):
        """The messages of one layout name ('TORQUE', 'SAMPLE', 'CONFIG_PID', ...), rejected ones excluded."""
        (d, mtype, nwords), _ = protocol.layout(name)
        m = self.messages
        return m[(m["direction"] == d) & (m["type"] == mtype) & (m["nwords"] == nwords) & ~m["rejected"]]

    def signals(self, name):
        """Decoded signals of one message kind: a structured array with time, cycle,
        sequence and one field per word (float64 for C30 floats, uint32 otherwise)."""
        _, sig = protocol.layout(name)
        m = self.select(name)
        dtype = [("time", "f8"), ("cycle", "u8"), ("sequence", "u8")] + \
            [(n, "f8" if kind == "f" else "u4") for n, kind, _ in sig]
        out = np.zeros(len(m), dtype=dtype)
        out["time"], out["cycle"], out["sequence"] = self.times(m), m["cycle"], m["sequence"]
        for k, (n, kind, _) in enumerate(sig):
            out[n] = c30float.to_float64(m["words"][:, k]) if kind == "f" else m["words"][:, k]
        return out


def read_log_text(path):
    """(bytes, text) of a candump log, a .log.gz decompressed: a TraceError if it is not
    gzip where it says so, or not ASCII (with the line of the first bad byte)."""
    path = pathlib.Path(path)
    name = str(path)
    raw = path.read_bytes()
    if path.name.endswith(".gz"):
        try:
            raw = gzip.decompress(raw)
        except (OSError, EOFError) as e:
            raise TraceError(name, 0, f"not a valid gzip file: {e}") from None
    try:
        return raw, raw.decode("ascii")
    except UnicodeDecodeError as e:
        raise TraceError(name, raw[: e.start].count(b"\n") + 1, "non-ASCII byte (candump logs are ASCII)") from None


def read_trace(path, use_sidecar=True, require_sidecar=False, clkin_hz=40_000_000):
    """Reads a .log, .log.gz, .asc or .blf trace and its sidecar (when present)."""
    path = pathlib.Path(path)
    name = str(path)
    if not path.is_file():
        raise TraceError(name, 0, "cannot read the file")
    log_sha = None
    if path.name.endswith((".log", ".log.gz")):
        raw, text = read_log_text(path)
        log_sha = hashlib.sha256(raw).hexdigest()
        frames, where = _parse_log_lines(text, name), "line"
    elif path.name.endswith((".asc", ".blf")):
        frames, where = _python_can_frames(path, name), "line" if path.name.endswith(".asc") else "frame"
    else:
        raise TraceError(name, 0, "unknown trace format (expected .log, .log.gz, .asc or .blf)")
    side = sidecar_path(path)
    side_text = None
    if use_sidecar and side.exists():
        if not side.is_file():  # the C++ reader refuses it too (it reads no JSON there)
            raise TraceError(str(side), 0, "the sidecar is not a file")
        raw_side = side.read_bytes()
        try:
            side_text = raw_side.decode("utf-8")
        except UnicodeDecodeError as e:
            raise TraceError(str(side), raw_side[: e.start].count(b"\n") + 1,
                             "sidecar is not valid JSON: not UTF-8 text") from None
    if side_text is None and require_sidecar:
        raise TraceError(str(side), 0, "the sidecar is missing")
    clk = clkin_hz
    if side_text is not None:
        try:
            clk = json.loads(side_text)["clock"]["clkin_hz"]
            if not _is_uint(clk) or not CLKIN_MIN_HZ <= clk <= CLKIN_MAX_HZ:
                clk = clkin_hz  # (_apply_sidecar reports it)
        except (ValueError, KeyError, TypeError):
            clk = clkin_hz  # _apply_sidecar reports it
    if path.name.endswith((".asc", ".blf")):
        frames = list(frames)
        # python-can's ASC writer stores times relative to the first frame: with a sidecar,
        # shift them so the first message is at its recorded time (the sidecar checks the rest).
        if side_text is not None and frames:
            try:
                first = json.loads(side_text)["messages"]["cycle"][0]
                offset = cycle_to_us(first, clk) - frames[0].us
                for f in frames:
                    f.us += offset
            except (ValueError, KeyError, TypeError, IndexError):
                pass  # _apply_sidecar reports a bad sidecar
    msgs, channel = _assemble(frames, name, clk, where)
    sidecar = None
    if side_text is not None:
        sidecar = _apply_sidecar(msgs, channel, side_text, str(side), name, log_sha, where)
    return Trace(msgs, sidecar, clk, channel or "c30mbx", path)


# ---- writing (exports) ----

def frames_of(trace, bus_view=False):
    """(us, can_id, data bytes) per CAN FD frame. bus_view: sequence bits cleared
    and C30 float words replaced by IEEE float32, as c30lab_mailbox.dbc describes."""
    for m in trace.messages:
        d, rej, mtype, nwords = int(m["direction"]), bool(m["rejected"]), int(m["type"]), int(m["nwords"])
        words = m["words"][:nwords].copy()
        seq = int(m["sequence"])
        if bus_view:
            seq = 0
            lay = protocol.LAYOUTS.get((d, mtype, nwords))
            if lay and not rej:
                for k, (_, kind, _) in enumerate(lay[1]):
                    if kind == "f":
                        words[k] = c30float.to_float32(words[k : k + 1]).view(np.uint32)[0]
        for fr in range(frame_count(nwords)):
            nw = words_in_frame(nwords, fr)
            data = words[fr * WORDS_PER_FRAME : fr * WORDS_PER_FRAME + nw].astype("<u4").tobytes()
            data += bytes(fd_length(len(data)) - len(data))
            yield int(m["us"]), encode_id(d, rej, mtype, nwords, fr, seq), data


def write_candump(trace, path, bus_view=False):
    lines = []
    for us, can_id, data in frames_of(trace, bus_view):
        lines.append(f"({us // 10**6:010d}.{us % 10**6:06d}) {trace.channel} {can_id:08X}##0{data.hex().upper()}\n")
    text = "".join(lines)
    if str(path).endswith(".gz"):
        pathlib.Path(path).write_bytes(gzip.compress(text.encode("ascii")))
    else:
        pathlib.Path(path).write_text(text)


def write_python_can(trace, path, bus_view=False):
    """Vector ASC or BLF through python-can's writers (timestamps in seconds)."""
    import can

    writer = can.ASCWriter(str(path)) if str(path).endswith(".asc") else can.BLFWriter(str(path))
    try:
        for us, can_id, data in frames_of(trace, bus_view):
            writer.on_message_received(can.Message(timestamp=us / 1e6, arbitration_id=can_id, is_extended_id=True,
                                                   is_fd=True, data=data, channel=0))
    finally:
        writer.stop()
