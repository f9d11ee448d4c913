"""The emulated DSP on a python-can bus (docs/python.md "The bridge").

Host->DSP mailbox messages arrive as CAN FD frames in the trace mapping of
docs/traces.md (29-bit IDs, 16 little-endian C30 words per frame); the bridge
posts each one into the emulated C30's mailbox, runs the DSP, and sends its
replies back as frames with the direction bit set. Another program on the bus
(a plant in Python, c30lab.bus_host) is the host; can.viewer / can.logger can
watch.

Time: the DSP runs as fast as it can between messages. Emulated time only moves
when a message arrives: it is posted at the DSP's current cycle, or with
`period_cycles` P at the previous post's cycle + P (a sample grid, as
c30lab's own loop posts); then the DSP runs until it sleeps (at most P cycles,
or `max_cycles`). `realtime` additionally waits for wall-clock time to catch up
with emulated time before each post. Frame timestamps are the bus's (wall clock);
the exact cycles are in the bridge's capture (`capture=`), a c30lab trace.

    python -m c30lab.bridge --firmware build/firmware/scara.out --interface virtual --channel c30
"""
import argparse
import os
import pathlib
import signal
import sys
import threading
import time

import numpy as np

from . import capture, protocol
from . import trace as T

H2D, D2H = protocol.H2D, protocol.D2H


class BridgeError(Exception):
    """A frame that breaks the mapping, or a DSP that stopped."""


def frames_for(direction, rejected, mtype, words, sequence, timestamp=0.0, channel=None):
    """The CAN FD frames (python-can Messages) of one mailbox message."""
    import can

    words = np.asarray(words, dtype=np.uint32)
    nwords = len(words)
    out = []
    for fr in range(T.frame_count(nwords)):
        nw = T.words_in_frame(nwords, fr)
        data = words[fr * T.WORDS_PER_FRAME: fr * T.WORDS_PER_FRAME + nw].astype("<u4").tobytes()
        data += bytes(T.fd_length(len(data)) - len(data))
        out.append(can.Message(timestamp=timestamp, arbitration_id=T.encode_id(direction, rejected, mtype, nwords,
                                                                                fr, sequence),
                               is_extended_id=True, is_fd=True, bitrate_switch=True, data=data, channel=channel))
    return out


class Assembler:
    """Joins the frames of one direction's messages; feed() returns
    (rejected, type, words, sequence_low) when a message is complete, else None.
    Frames that break the mapping raise BridgeError."""

    def __init__(self, direction):
        self.direction = direction
        self._partial = None  # (can_id fields, words so far)

    def feed(self, msg):
        if not msg.is_extended_id or msg.is_remote_frame:
            raise BridgeError(f"frame 0x{msg.arbitration_id:X}: not an extended data frame")
        d, rej, mtype, nwords, frame, seq = T.decode_id(msg.arbitration_id)
        if d != self.direction:
            return None
        if nwords > 64 or frame >= T.frame_count(nwords):
            raise BridgeError(f"frame 0x{msg.arbitration_id:08X}: frame {frame} of a {nwords}-word message")
        nw = T.words_in_frame(nwords, frame)
        data = bytes(msg.data)
        if len(data) != T.fd_length(4 * nw) or any(data[4 * nw:]):
            raise BridgeError(f"frame 0x{msg.arbitration_id:08X}: {len(data)} data bytes do not carry "
                              f"{nw} words with zero padding")
        words = list(np.frombuffer(data[: 4 * nw], dtype="<u4"))
        key = (rej, mtype, nwords, seq)
        if frame == 0:
            if self._partial is not None:
                raise BridgeError(f"frame 0x{msg.arbitration_id:08X}: a message starts before the previous one "
                                  "is complete")
            self._partial = (key, words)
        else:
            if self._partial is None or self._partial[0] != key or \
                    len(self._partial[1]) != frame * T.WORDS_PER_FRAME:
                self._partial = None
                raise BridgeError(f"frame 0x{msg.arbitration_id:08X}: does not continue a message")
            self._partial[1].extend(words)
        if len(self._partial[1]) == nwords:
            (rej, mtype, nwords, seq), w = self._partial
            self._partial = None
            return rej, mtype, np.array(w, dtype=np.uint32), seq
        return None


class Bridge:
    """The emulated C30 (a c30lab.Machine, loaded) behind a python-can bus."""

    def __init__(self, machine, bus, period_cycles=0, max_cycles=1_000_000, boot_cycles=1_000_000, realtime=False,
                 capture=None, firmware_path=""):
        self.machine, self.bus = machine, bus
        self.period_cycles, self.max_cycles, self.realtime = int(period_cycles), int(max_cycles), realtime
        self.assembler = Assembler(H2D)
        self.posts = self.replies = self.rejected_posts = self.frames_in = self.frames_ignored = 0
        self.last_post_cycle = None
        self.firmware_path = firmware_path
        self._capture_path = pathlib.Path(capture) if capture else None
        self._log = []  # (direction, rejected, type, words, sequence, cycle) for the capture
        self._next_in_sequence = 0
        self._overruns_seen = 0
        # Host messages lost on the way (a UDP receive buffer that overflowed, a
        # dropped frame): gaps in the sequence numbers of the host's messages,
        # as (cycle of the post after the gap, sequence expected, sequence received).
        self.sequence_gaps, self.lost_messages = [], 0
        self._expect_sequence = None  # None until the first message, False once the host turns out not to number
        self._check(machine.run_until_idle(machine.cycle + int(boot_cycles)), "boot")
        self._wall0, self._cycle0 = time.monotonic(), machine.cycle

    @property
    def pacing_origin(self):
        """The wall-clock instant (time.monotonic()) --realtime paces emulated time from: the end of
        the construction, when the DSP had booted."""
        return self._wall0

    def _note_sequence(self, received):
        """Checks the host message's sequence number (mod 1024, docs/traces.md) against the one expected."""
        expected = self._expect_sequence
        if expected is False:
            return
        if expected is not None and received != expected:
            if received == (expected - 1) % (T.SEQUENCE_MASK + 1) and not self.sequence_gaps:
                # The same number again from the start: this host does not number its messages
                # (e.g. frames with the sequence bits cleared), so losses cannot be seen.
                self._expect_sequence = False
                print("c30bridge: warning: the host does not number its messages (the same sequence number "
                      "twice): lost messages cannot be detected", file=sys.stderr)
                return
            missing = (received - expected) % (T.SEQUENCE_MASK + 1)
            self.sequence_gaps.append((self.machine.cycle, expected, received))
            self.lost_messages += missing
            if len(self.sequence_gaps) <= 10:
                print(f"c30bridge: warning: {missing} host message(s) lost before cycle {self.machine.cycle}: "
                      f"sequence {received} arrived, {expected} was expected", file=sys.stderr)
            elif len(self.sequence_gaps) == 11:
                print("c30bridge: warning: further sequence gaps are counted, not shown", file=sys.stderr)
        self._expect_sequence = (received + 1) % (T.SEQUENCE_MASK + 1)

    def _check(self, end, during):
        if end != "cycle_limit":
            msg, pc, cycle = self.machine.fault
            raise BridgeError(f"the DSP stopped during {during}: {end} at PC 0x{self.machine.pc:06X}, cycle "
                              f"{self.machine.cycle}" + (f" ({msg})" if msg else ""))

    def _send_replies(self):
        m = self.machine
        events = [(r.sequence, False, r.type, r.words, r.cycle) for r in m.take_replies()]
        overruns = m.overruns()
        for direction, cycle, mtype, seq in overruns[self._overruns_seen:]:
            if direction == "outbound":
                events.append((seq, True, mtype, [], cycle))
        self._overruns_seen = len(overruns)
        for seq, rej, mtype, words, cycle in sorted(events, key=lambda e: e[0]):
            for f in frames_for(D2H, rej, mtype, words, seq, timestamp=cycle * m.cycle_seconds):
                self.bus.send(f)
            self.replies += 1
            self._log.append((D2H, rej, mtype, list(words), seq, cycle))

    def handle(self, msg):
        """Takes one received frame; posts the message when it is complete.
        Returns True when a message was posted."""
        self.frames_in += 1
        got = self.assembler.feed(msg)
        if got is None:
            if T.decode_id(msg.arbitration_id)[0] != H2D:
                self.frames_ignored += 1
            return False
        _, mtype, words, sequence = got
        self._note_sequence(sequence)
        m = self.machine
        target = m.cycle
        if self.period_cycles and self.last_post_cycle is not None:
            target = max(target, self.last_post_cycle + self.period_cycles)
        if self.realtime:
            delay = self._wall0 + (target - self._cycle0) * m.cycle_seconds - time.monotonic()
            if delay > 0:
                time.sleep(delay)
        self._check(m.run_until(target), "the run to a post")
        self._send_replies()
        result = m.post(mtype, words)
        if result == "too_long":
            raise BridgeError(f"a {len(words)}-word message is longer than the mailbox takes")
        seq = self._next_in_sequence
        self._next_in_sequence += 1
        self.posts += 1
        self.last_post_cycle = m.cycle
        self._log.append((H2D, result == "overrun", mtype, list(words), seq, m.cycle))
        if result == "overrun":
            # Tell the host: its post is echoed with the rejected bit (docs/traces.md ID layout).
            self.rejected_posts += 1
            for f in frames_for(H2D, True, mtype, words, seq, timestamp=m.cycle * m.cycle_seconds):
                self.bus.send(f)
        limit = m.cycle + (self.period_cycles if self.period_cycles else self.max_cycles)
        self._check(m.run_until_idle(limit), f"message type 0x{mtype:02X}")
        self._send_replies()
        return True

    def serve(self, max_messages=None, idle_timeout=None, duration=None):
        """Handles frames until `max_messages` posts, `idle_timeout` seconds
        without a frame, or `duration` seconds (None: no such bound)."""
        start = time.monotonic()
        while max_messages is None or self.posts < max_messages:
            wait = 0.5 if idle_timeout is None else idle_timeout
            if duration is not None:
                left = start + duration - time.monotonic()
                if left <= 0:
                    break
                wait = min(wait, left)
            msg = self.bus.recv(timeout=wait)
            if msg is None:
                if idle_timeout is not None:
                    break
                continue
            self.handle(msg)
        return self.posts

    def write_capture(self, path=None):
        """Writes what crossed the bridge as a c30lab trace (candump log + sidecar, exact cycles)."""
        m = self.machine
        return capture.write_trace(path or self._capture_path, self._log, m.clkin_hz, m.mode, self.firmware_path,
                                   f"# recorded by c30lab.bridge (period_cycles = {self.period_cycles})\n")


def open_bus(interface, channel, **kwargs):
    """A python-can bus for CAN FD: `virtual` (in-process) or `udp_multicast`
    (across processes on one host; the channel is a multicast group)."""
    import can

    if interface == "udp_multicast":
        return can.Bus(interface="udp_multicast", channel=channel or "239.74.163.2", fd=True, **kwargs)
    return can.Bus(interface=interface, channel=channel or "c30lab", fd=True, **kwargs)


class _Stopped(Exception):
    """A signal asked the bridge to stop (main)."""


def capture_problem(path, firmware):
    """Why the capture PATH (a trace: X.log or X.log.gz, and its sidecar X.json) cannot be
    written after serving, or "": a wrong suffix, a missing or unwritable folder, or a file
    that is the firmware."""
    p = pathlib.Path(path)
    if not (p.name.endswith(".log") or p.name.endswith(".log.gz")):
        return "expected a trace name ending in .log or .log.gz (its sidecar is written beside it as .json)"
    folder = p.parent if str(p.parent) else pathlib.Path(".")
    if not folder.is_dir():
        return f"no folder {folder}"
    if not os.access(folder, os.W_OK):
        return f"cannot write in {folder}"
    fw = pathlib.Path(firmware)
    for out in (p, T.sidecar_path(p)):
        try:
            same = out.resolve() == fw.resolve() or (out.exists() and fw.exists() and os.path.samefile(out, fw))
        except OSError:
            same = False
        if same:
            return f"{out} is the firmware: refusing to overwrite it"
    return ""


def main(argv=None):
    p = argparse.ArgumentParser(prog="c30bridge", description="The emulated C30 running a firmware, its mailbox "
                                "on a python-can bus (frame mapping: docs/traces.md).")
    p.add_argument("--firmware", required=True, help="the C30 COFF executable (e.g. build/firmware/scara.out)")
    p.add_argument("--interface", default="virtual", help="python-can interface: virtual or udp_multicast (default virtual)")
    p.add_argument("--channel", default=None,
                   help="bus channel (virtual: a name, default c30lab; udp_multicast: a group, default 239.74.163.2)")
    p.add_argument("--port", type=int, default=None, help="udp_multicast UDP port")
    p.add_argument("--mode", choices=("cycle", "functional"), default="cycle")
    p.add_argument("--clkin", type=float, default=40e6, help="CLKIN in Hz, 1e6 to 100e6 (a cycle is two periods)")
    p.add_argument("--period", type=float, default=0.0,
                   help="post host messages at least this many emulated seconds apart (e.g. 1e-3); 0: as soon "
                        "as the DSP sleeps")
    p.add_argument("--max-cycles", type=int, default=1_000_000, help="DSP cycles one message may take (period 0)")
    p.add_argument("--realtime", action="store_true", help="pace emulated time to the wall clock")
    p.add_argument("--max-messages", type=int, default=None, help="stop after this many host messages")
    p.add_argument("--idle-timeout", type=float, default=None, help="stop after this many seconds without a frame")
    p.add_argument("--duration", type=float, default=None, help="stop after this many wall-clock seconds")
    p.add_argument("--capture", default=None, help="write the traffic as a c30lab trace (X.log + X.json)")
    args = p.parse_args(argv)
    for name, value, ok, need in (("--clkin", args.clkin, 1e6 <= args.clkin <= 100e6,
                                   "a CLKIN from 1 MHz to 100 MHz (1e6 to 100e6 Hz), as c30run and Machine"),
                                  ("--period", args.period, args.period >= 0, "0 or more seconds"),
                                  ("--max-cycles", args.max_cycles, args.max_cycles > 0, "at least 1"),
                                  ("--max-messages", args.max_messages,
                                   args.max_messages is None or args.max_messages > 0, "at least 1"),
                                  ("--idle-timeout", args.idle_timeout,
                                   args.idle_timeout is None or args.idle_timeout > 0, "more than 0 seconds"),
                                  ("--duration", args.duration, args.duration is None or args.duration > 0,
                                   "more than 0 seconds")):
        if not ok or (isinstance(value, float) and value != value):  # NaN compares false both ways
            print(f"c30bridge: error: {name} {value}: expected {need}", file=sys.stderr)
            return 2

    if args.capture:  # checked before serving: a capture that cannot be written would lose the session
        why = capture_problem(args.capture, args.firmware)
        if why:
            print(f"c30bridge: error: --capture {args.capture}: {why}", file=sys.stderr)
            return 2

    from . import _emu

    m = _emu.Machine(mode=args.mode, clkin_hz=args.clkin)
    try:
        m.load(args.firmware)
    except RuntimeError as e:
        print(f"c30bridge: error: {e}", file=sys.stderr)
        return 2
    kwargs = {"port": args.port} if args.port and args.interface == "udp_multicast" else {}
    try:
        bus = open_bus(args.interface, args.channel, **kwargs)
    except Exception as e:  # python-can: unknown interface, no such device, no multicast route, ...
        print(f"c30bridge: error: cannot open the {args.interface} bus"
              f"{' ' + args.channel if args.channel else ''}: {e}", file=sys.stderr)
        return 2
    period = int(round(args.period / m.cycle_seconds))
    if args.period and abs(period * m.cycle_seconds - args.period) > 1e-12:
        print(f"c30bridge: error: --period {args.period} is not a whole number of DSP cycles", file=sys.stderr)
        return 2
    # SIGTERM (`kill PID`) and SIGINT stop the serving the way its limits do, and the capture
    # is still written; SIGINT too where it arrives ignored (every background job of a
    # non-interactive shell). A second signal while the capture is written is ignored.
    def stop(signum, frame):
        raise _Stopped(signal.Signals(signum).name)

    in_main_thread = threading.current_thread() is threading.main_thread()  # only there can it catch signals
    if in_main_thread:
        for sig in (signal.SIGTERM, signal.SIGINT):
            signal.signal(sig, stop)
    b = None
    try:
        b = Bridge(m, bus, period_cycles=period, max_cycles=args.max_cycles, realtime=args.realtime,
                   capture=args.capture, firmware_path=args.firmware)
        where = args.channel or ("239.74.163.2" if args.interface == "udp_multicast" else "c30lab")
        print(f"c30bridge: {args.firmware} on {args.interface} {where}, DSP asleep at cycle {m.cycle}",
              file=sys.stderr, flush=True)
        b.serve(max_messages=args.max_messages, idle_timeout=args.idle_timeout, duration=args.duration)
    except BridgeError as e:
        print(f"c30bridge: error: {e}", file=sys.stderr)
        return 1
    except (KeyboardInterrupt, _Stopped):
        pass
    finally:
        if in_main_thread:
            for sig in (signal.SIGTERM, signal.SIGINT):
                signal.signal(sig, signal.SIG_IGN)
        bus.shutdown()
    if b is None:  # stopped while starting: nothing served, nothing to write
        return 1
    if args.capture:
        b.write_capture()
    for w in m.take_warnings():  # unmapped or reserved accesses: PC, address, cycle, once per address
        print(f"c30bridge: warning: {w}", file=sys.stderr)
    print(f"c30bridge: {b.posts} messages posted ({b.rejected_posts} rejected), {b.replies} replies, "
          f"DSP at cycle {m.cycle} ({m.cycle * m.cycle_seconds:.6f} s emulated)"
          + (f", {b.lost_messages} host messages lost ({len(b.sequence_gaps)} sequence gaps)"
             if b.lost_messages else ""), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
