"""c30trace: look at, convert, compare and replay c30lab traces (docs/traces.md).

    c30trace info TRACE
    c30trace export TRACE -o OUT.csv|.parquet|.asc|.blf|.log|.log.gz [--message NAME] [--bus-view]
    c30trace plot TRACE -o OUT.png SIGNAL...        (SIGNAL = MESSAGE.FIELD, e.g. TORQUE.tau0)
    c30trace diff A B [--strict-timing]
    c30trace replay TRACE --firmware PROG.out [--c30replay PATH] [c30replay options]
    c30trace map CANDUMP.log --mapping MAP.toml -o HOST.log [--firmware PROG.out] [--strict]

Exit status: 0 success (diff, replay: identical), 1 diff found differences or replay diverged,
2 bad input.
"""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np

from . import protocol
from .trace import TraceError, read_log_text, read_trace, sidecar_path, write_candump, write_python_can

PROG = "c30trace"


def _read(args, path):
    return read_trace(path, use_sidecar=not args.no_sidecar, require_sidecar=args.require_sidecar)


def _same_file(a, b):
    a, b = pathlib.Path(a), pathlib.Path(b)
    try:
        return a.resolve() == b.resolve() or (a.exists() and b.exists() and os.path.samefile(a, b))
    except OSError:
        return False


def _refuse_overwriting(outputs, inputs, what):
    """As c30replay --record: an output that is one of the inputs would replace what is read (exit 2)."""
    for out in outputs:
        for given in inputs:
            if given is not None and _same_file(out, given):
                raise TraceError(str(out), 0, f"would overwrite {what} ({given}): write elsewhere, then copy if meant")


def _kind_label(d, ty, nwords, rejected):
    """(direction, type, name) of a message: its layout name where there is one; a rejected
    reply (no words) under its type's layout when the type has one; else the type and length."""
    lay = protocol.LAYOUTS.get((d, ty, nwords))
    if lay is None and rejected and d == protocol.D2H:
        names = [n for (dd, tt, _), (n, _) in protocol.LAYOUTS.items() if (dd, tt) == (d, ty)]
        lay = (names[0], None) if len(names) == 1 else None
    return d, ty, lay[0] if lay else f"{protocol.type_name(d, ty)} ({nwords} words)"


def _message_names():
    return ", ".join(n for n, _ in protocol.LAYOUTS.values())


def cmd_info(args):
    t = _read(args, args.trace)
    m = t.messages
    out = [f"trace: {args.trace}", f"sidecar: {'yes' if t.has_sidecar else 'no (cycles from 1 us timestamps)'}"]
    if t.has_sidecar:
        s = t.sidecar
        out.append(f"clock: {s['clock']['clkin_hz']} Hz CLKIN ({t.cycle_seconds * 1e9:g} ns per cycle)")
        out.append(f"firmware: {s['firmware']['path'] or '-'} sha256 {s['firmware']['sha256'] or '-'}")
        out.append(f"c30lab: {s['c30lab_version']}")
    out.append(f"messages: {len(m)}")
    if not len(m):  # c30replay refuses such a log; say so here too (a capture that never started?)
        print(f"c30trace: warning: {args.trace}: the trace holds no messages", file=sys.stderr)
    if len(m):
        times = t.times()
        out.append(f"duration: {times[-1] - times[0]:.6f} s (from {times[0]:.6f} s to {times[-1]:.6f} s)")
    # Counted under the names plot and export take (CONFIG_PID, CONFIG_ADAPTIVE: one type, two layouts).
    counts = {}
    for d, ty, nw, rej in zip(m["direction"], m["type"], m["nwords"], m["rejected"]):
        label = _kind_label(int(d), int(ty), int(nw), bool(rej))
        total, rejected = counts.get(label, (0, 0))
        counts[label] = (total + 1, rejected + int(rej))
    for (d, _, label), (total, rej) in sorted(counts.items()):
        arrow = "host->DSP" if d == protocol.H2D else "DSP->host"
        out.append(f"  {arrow} {label}: {total}" + (f" ({rej} rejected)" if rej else ""))
    samples = np.nonzero((m["direction"] == protocol.H2D) & (m["type"] == protocol.MSG_SAMPLE))[0]
    if len(samples) > 1:
        ts = t.times()[samples]
        gaps = np.diff(ts)
        k = int(np.argmax(gaps))
        out.append(f"sample gaps: mean {gaps.mean() * 1e6:.3f} us, min {gaps.min() * 1e6:.3f} us, "
                   f"max {gaps.max() * 1e6:.3f} us (before sample at line {int(m['line'][samples[k + 1]])})")
    # Deadline misses: a sample with no TORQUE answering it before the next sample.
    misses = []
    replies = np.nonzero((m["direction"] == protocol.D2H) & (m["type"] == protocol.MSG_TORQUE) & ~m["rejected"])[0]
    reply_idx = m["words"][replies, 0]
    for i, s in enumerate(samples):
        end = samples[i + 1] if i + 1 < len(samples) else len(m)
        window = replies[(replies > s) & (replies < end)]
        if not np.any(m["words"][window, 0] == m["words"][s, 0]):
            misses.append(s)
    del reply_idx
    out.append(f"deadline misses: {len(misses)} of {len(samples)} samples"
               + (f" (first: sample at line {int(m['line'][misses[0]])})" if misses else ""))
    print("\n".join(out))
    return 0


def _export_table(t, name, path):
    table = t.signals(name)
    if str(path).endswith(".parquet"):
        import pyarrow as pa
        import pyarrow.parquet as pq

        pq.write_table(pa.table({n: table[n] for n in table.dtype.names}), str(path))
    else:
        _, sig = protocol.layout(name)
        fmt = ["%.9f", "%d", "%d"] + ["%.9g" if kind == "f" else "%d" for _, kind, _ in sig]
        np.savetxt(str(path), table, delimiter=",", header=",".join(table.dtype.names), comments="", fmt=fmt)
    return len(table)


def cmd_export(args):
    out = pathlib.Path(args.output)
    _refuse_overwriting([out], [args.trace, sidecar_path(args.trace)], "the trace being exported")
    name = out.name
    frames = name.endswith((".log", ".log.gz", ".asc", ".blf"))
    if frames and args.message:  # a part of a trace is no trace (its sidecar would not match it)
        raise TraceError(str(out), 0, "--message applies to tables (.csv, .parquet); "
                                      "frame formats (.log, .log.gz, .asc, .blf) hold the whole trace")
    t = _read(args, args.trace)
    if not len(t.messages):  # as plot, and c30replay: nothing to export is an error, not an empty file
        raise TraceError(args.trace, 0, "the trace holds no messages: nothing to export")
    side = sidecar_path(out)
    if frames and (args.bus_view or not t.has_sidecar) and side.exists():
        # Every tool reads X.json with X's log: one left there from another
        # export (or the input's own) would be taken for this one's.
        why = "--bus-view writes" if args.bus_view else "the trace has no sidecar, so the export gets"
        raise TraceError(str(side), 0, f"is in the way: {why} no sidecar, and tools would read this one with "
                                       f"{out.name} (remove it, or export to another name)")
    if name.endswith((".log", ".log.gz")):
        write_candump(t, out, bus_view=args.bus_view)
    elif name.endswith((".asc", ".blf")):
        write_python_can(t, out, bus_view=args.bus_view)
    elif name.endswith((".csv", ".parquet")):
        if args.bus_view:  # tables are decoded signals: there are no frames to lay out
            raise TraceError(str(out), 0, "--bus-view applies to frame formats (.log, .log.gz, .asc, .blf), not tables")
        present = []
        for (d, ty, nw), (mname, _) in protocol.LAYOUTS.items():
            if len(t.select(mname)):
                present.append(mname)
        names = [args.message] if args.message else present
        if args.message and args.message not in [n for n, _ in protocol.LAYOUTS.values()]:
            raise TraceError(args.message, 0, "unknown message name (one of: " +
                             ", ".join(n for n, _ in protocol.LAYOUTS.values()) + ")")
        if args.message and args.message not in present:
            raise TraceError(args.trace, 0, f"the trace holds no {args.message} message: nothing to export")
        if not names:
            raise TraceError(args.trace, 0, "the trace holds no message of a known kind (" +
                             ", ".join(n for n, _ in protocol.LAYOUTS.values()) + "): nothing to export")
        for mname in names:
            path = out if len(names) == 1 else out.with_name(f"{out.stem}.{mname}{out.suffix}")
            n = _export_table(t, mname, path)
            print(f"{path}: {n} {mname} messages")
        return 0
    else:
        raise TraceError(str(out), 0, "unknown output format (.csv .parquet .asc .blf .log .log.gz)")
    if not args.bus_view and t.has_sidecar:
        import hashlib
        import json

        shared = side.resolve() == sidecar_path(t.path).resolve()
        if not shared:
            # The exact cycles and the run's settings carry over; "log" and its hash
            # name the file written (ASC and BLF hold python-can's bytes: no hash).
            meta = dict(t.sidecar)
            meta["log"] = out.name
            if name.endswith((".log", ".log.gz")):
                meta["log_sha256"] = hashlib.sha256(read_log_text(out)[0]).hexdigest()
            else:
                meta.pop("log_sha256", None)
            side.write_text(json.dumps(meta, indent=1) + "\n")
    if args.bus_view:
        print(f"{out}: bus view (IEEE floats, sequence bits 0): decode with host/trace/c30lab_mailbox.dbc")
    else:
        said = ""
        if t.has_sidecar:
            said = f", sidecar {side}" + (f" (the input's, unchanged: next to {t.path.name} too)" if shared else "")
        print(f"{out}: {len(t.messages)} messages" + said)
    return 0


def cmd_plot(args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.figure import Figure

    # matplotlib picks the format by the extension: an unknown one is said before any work.
    formats = sorted(Figure().canvas.get_supported_filetypes())
    ext = pathlib.Path(args.output).suffix.lower().lstrip(".")
    if ext not in formats:
        raise TraceError(args.output, 0, (f"unknown image format '.{ext}'" if ext else "no image format extension") +
                         f" (supported: {', '.join('.' + f for f in formats)})")
    t = _read(args, args.trace)
    # One panel per unit (rad, m/s, N*m, ...), so signals of different units never share an axis.
    curves = {}
    for spec in args.signals:
        mname, _, field = spec.partition(".")
        try:
            table = t.signals(mname)
        except KeyError:
            raise TraceError(spec, 0, f"unknown message name '{mname}' (one of: {_message_names()}; "
                                      "SIGNAL is MESSAGE.FIELD, e.g. TORQUE.tau0)") from None
        if field not in table.dtype.names:
            raise TraceError(spec, 0, f"{mname} has no field '{field}' (fields: {', '.join(table.dtype.names[3:])})")
        if not len(table):
            raise TraceError(args.trace, 0, f"{spec}: the trace holds no {mname} message: nothing to plot")
        unit = next((u for n, _, u in protocol.layout(mname)[1] if n == field), "")
        curves.setdefault(unit, []).append((spec, table["time"], table[field]))
    # constrained layout keeps the title clear of the top panel
    fig, axes = plt.subplots(len(curves), 1, figsize=(10, 3.2 * len(curves) + 0.8), sharex=True, squeeze=False,
                             layout="constrained")
    for ax, (unit, group) in zip(axes[:, 0], curves.items()):
        for spec, time, values in group:
            # a sparse signal (ACK.code, a few CONFIGs) as dots too: a line of 5 points hardly shows
            ax.plot(time, values, label=spec, **({"marker": ".", "ms": 5} if len(values) < 50 else {}))
        # the DBC keeps ASCII units (N*m); the figure writes them as c30lab's plots do
        ax.set_ylabel(f"[{unit.replace('N*m', 'N·m')}]" if unit else "(no unit)")
        ax.legend(loc="best")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("emulated time [s]")
    fig.suptitle(pathlib.Path(args.trace).name)
    fig.savefig(args.output, dpi=110)
    n = len(args.signals)
    print(f"{args.output}: {n} signal{'s' if n != 1 else ''} on {len(curves)} "
          f"ax{'es' if len(curves) != 1 else 'is'} (one per unit)")
    return 0


_RESYNC_WINDOW = 8  # as c30replay: how far ahead a missing or extra message is looked for


def _same_content(x, y):
    """The same message apart from its sequence number and cycle."""
    n = int(x["nwords"])
    return (x["direction"] == y["direction"] and x["rejected"] == y["rejected"] and x["type"] == y["type"]
            and n == int(y["nwords"]) and np.array_equal(x["words"][:n], y["words"][:n]))


def _align(ma, mb):
    """Pairs (i, j) of the messages of two traces, in order; (i, None) or (None, j) for a
    message only one has. In step while they carry the same content; where they stop, a
    message only in one trace is recognised by the next two being alike again after skipping
    it (docs/traces.md, as c30replay), so one added message does not shift every later pair."""
    na, nb = len(ma), len(mb)

    def alike(i, j):
        return i >= na or j >= nb or _same_content(ma[i], mb[j])

    pairs = []
    i = j = 0
    while i < na and j < nb:
        if not _same_content(ma[i], mb[j]):
            for k in range(1, _RESYNC_WINDOW + 1):
                if i + k < na and _same_content(ma[i + k], mb[j]) and alike(i + k + 1, j + 1):
                    pairs.extend((i + s, None) for s in range(k))
                    i += k
                    break
                if j + k < nb and _same_content(ma[i], mb[j + k]) and alike(i + 1, j + k + 1):
                    pairs.extend((None, j + s) for s in range(k))
                    j += k
                    break
        pairs.append((i, j))
        i += 1
        j += 1
    pairs.extend((s, None) for s in range(i, na))
    pairs.extend((None, s) for s in range(j, nb))
    return pairs


def _print_word_differences(x, y):
    d = int(x["direction"])
    nx, ny = int(x["nwords"]), int(y["nwords"])
    # Field names only where both messages have the same layout; words past
    # a message's end are "absent", never shown as zeros.
    lay_x = protocol.LAYOUTS.get((d, int(x["type"]), nx))
    lay_y = protocol.LAYOUTS.get((int(y["direction"]), int(y["type"]), ny))
    lay = lay_x if lay_x is not None and lay_x == lay_y else None
    for k in range(max(nx, ny)):
        wx = f"0x{int(x['words'][k]):08X}" if k < nx else "absent"
        wy = f"0x{int(y['words'][k]):08X}" if k < ny else "absent"
        if wx != wy:
            label = f" ({lay[1][k][0]})" if lay and k < len(lay[1]) else ""
            print(f"  word {k}{label}: {wx} vs {wy}")


def cmd_diff(args):
    a, b = _read(args, args.a), _read(args, args.b)
    ma, mb = a.messages, b.messages
    keys = ("direction", "rejected", "type", "nwords", "sequence")
    pairs = _align(ma, mb)
    first = None
    first_cycle = None
    differing = compared = only_a = only_b = 0
    cycles = 0
    for pair in pairs:
        i, j = pair
        if i is None or j is None:
            only_a += j is None
            only_b += i is None
            if first is None:
                first = pair
            continue
        compared += 1
        x, y = ma[i], mb[j]
        if x["cycle"] != y["cycle"]:
            cycles += 1
            if first_cycle is None:
                first_cycle = pair
        if not (x["sequence"] == y["sequence"] and _same_content(x, y)):
            differing += 1
            if first is None:
                first = pair
    if first is not None:
        i, j = first
        if j is None or i is None:
            name, t, k = (args.a, ma, i) if j is None else (args.b, mb, j)
            x = t[k]
            print(f"first difference: message {k} ({name} line {int(x['line'])}), "
                  f"{protocol.type_name(int(x['direction']), int(x['type']))} seq {int(x['sequence'])}: "
                  f"only in {name}")
        else:
            x, y = ma[i], mb[j]
            where = f"{args.b} line {int(y['line'])}" + (f", its message {j}" if j != i else "")
            print(f"first difference: message {i} ({args.a} line {int(x['line'])}, {where}), "
                  f"{protocol.type_name(int(x['direction']), int(x['type']))} seq {int(x['sequence'])}")
            for k in keys:  # (the header line names A's sequence number; a different one in B is shown too)
                if x[k] != y[k]:
                    print(f"  {k}: {int(x[k])} vs {int(y[k])}")
            _print_word_differences(x, y)
    if first_cycle is not None:
        i, j = first_cycle
        x, y = ma[i], mb[j]
        print(f"first cycle difference: message {i} ({args.a} line {int(x['line'])}), "
              f"{protocol.type_name(int(x['direction']), int(x['type']))} seq {int(x['sequence'])}: "
              f"cycle {int(x['cycle'])} vs {int(y['cycle'])} ({int(y['cycle']) - int(x['cycle']):+d})")
    only = f"; {only_a} only in {args.a}, {only_b} only in {args.b}" if only_a or only_b else ""
    print(f"messages: {len(ma)} vs {len(mb)}; {differing} of {compared} compared differ{only}; {cycles} at other cycles")
    if a.clkin_hz != b.clkin_hz:  # a cycle of one is not a cycle of the other
        print(f"note: the clocks differ ({a.clkin_hz / 1e6:g} vs {b.clkin_hz / 1e6:g} MHz CLKIN): cycles are compared "
              "as numbers, not as times")
    if cycles:
        for name, t in ((args.a, a), (args.b, b)):
            if not t.has_sidecar:
                print(f"note: {name} has no sidecar: its cycles come from the 1 us timestamps, so they differ from exact ones")
    # As c30replay: timing alone is not a difference unless asked for.
    timing = cycles and args.strict_timing
    if differing or only_a or only_b or timing:
        print("result: different" + (" (timing)" if not (differing or only_a or only_b) else ""))
        return 1
    print("result: identical" + (" (cycles differ; --strict-timing makes that a difference)" if cycles else ""))
    return 0


def _source_checkouts():
    """Source checkouts this package may come from: the one the compiled module was built
    from (an installed package lives in .venv/lib/..., far from the checkout's build/), and
    the one this file sits in when it runs from host/python."""
    roots = []
    try:
        from . import _emu
        roots.append(pathlib.Path(_emu.source_dir))
    except ImportError:  # run from the source tree without `pip install .`
        pass
    here = pathlib.Path(__file__).resolve()
    if here.parent.name == "c30lab" and here.parents[1].name == "python" and here.parents[2].name == "host":
        roots.append(here.parents[3])
    return roots


def _is_program(path):
    return path.is_file() and os.access(path, os.X_OK)


def _find_c30replay(explicit=None):
    """c30replay, in this order: --c30replay PATH, $C30_BIN/c30replay, PATH, then build/bin of a
    source checkout: the current directory or one above it, then the package's own checkout
    (docs/traces.md). Raises TraceError saying where it looked."""
    if explicit:
        path = pathlib.Path(explicit)
        if not _is_program(path):
            raise TraceError("c30replay", 0, f"--c30replay {explicit}: "
                             f"{'not an executable file' if path.exists() else 'no such file'}")
        return str(path)
    looked = []
    env = os.environ.get("C30_BIN")
    if env:
        looked.append(str(pathlib.Path(env) / "c30replay") + " ($C30_BIN)")
        if _is_program(pathlib.Path(env) / "c30replay"):
            return str(pathlib.Path(env) / "c30replay")
    found = shutil.which("c30replay")
    if found:
        return found
    looked.append("PATH")
    cwd = pathlib.Path.cwd()
    tried = []
    for root in [cwd, *cwd.parents, *_source_checkouts()]:
        cand = root / "build" / "bin" / "c30replay"
        if cand in tried:
            continue
        tried.append(cand)
        if _is_program(cand):
            return str(cand)
    looked.append(f"build/bin/c30replay in {cwd} and each directory above it")
    looked += [str(c) for c in tried[len(cwd.parents) + 1:]]
    raise TraceError("c30replay", 0, "not found; looked in " + ", ".join(looked) +
                     ". Build it (ninja -C build c30replay in the source checkout), run from the checkout, "
                     "or name it: c30trace replay ... --c30replay PATH, or C30_BIN=DIR (the tools' folder)")


def cmd_replay(args, rest):
    # The shared parser takes --no-sidecar and --require-sidecar: pass on the first (c30replay has
    # it), check the second here (c30replay has no such option; it uses a sidecar that is there).
    side = sidecar_path(args.trace)
    if args.require_sidecar and not args.no_sidecar and not side.is_file():
        raise TraceError(str(side), 0, "the sidecar is missing")
    tool = _find_c30replay(args.c30replay)
    return subprocess.call([tool, args.trace, "--firmware", args.firmware,
                            *(["--no-sidecar"] if args.no_sidecar else []), *rest])


def cmd_map(args):
    from . import capture, mapping

    out = pathlib.Path(args.output)
    if not out.name.endswith((".log", ".log.gz")):  # the trace is candump text: X.log (or .log.gz) and X.json
        raise TraceError(args.output, 0, "the output is a c30lab trace: name it X.log or X.log.gz (its sidecar is X.json)")
    _refuse_overwriting([out, sidecar_path(out)], [args.log, args.mapping, args.firmware], "the input")
    mp = mapping.Mapping(args.mapping)
    _refuse_overwriting([out, sidecar_path(out)], [mp.dbc_path], "the input")
    msgs, stats = mapping.convert(mp, mapping.read_candump(args.log), args.log, strict=args.strict)
    note = f"# c30trace map {args.log} --mapping {args.mapping}\n" + pathlib.Path(args.mapping).read_text()
    if args.firmware:
        from . import _emu

        m = _emu.Machine(mode=args.mode, clkin_hz=mp.clkin_hz)
        try:
            m.load(args.firmware)
            events = capture.run_host_messages(m, msgs)
        except RuntimeError as e:
            raise TraceError(args.firmware, 0, str(e)) from None
        capture.write_trace(args.output, events, mp.clkin_hz, args.mode, args.firmware, note)
        replies = sum(1 for e in events if e[0] == 1)
        rejected = sum(1 for e in events if e[1])
        # An ACK with a code other than OK: the firmware refused a message (a prelude's joint
        # out of range, say); the trace is written all the same, but say so.
        refused = [e for e in events if e[0] == protocol.D2H and e[2] == protocol.MSG_ACK and len(e[3]) >= 3
                   and int(e[3][2]) != 0]
        if refused:
            w = refused[0][3]
            print(f"c30trace: warning: {len(refused)} ACK(s) with an error code; the first: "
                  f"{protocol.ACK_CODES.get(int(w[2]), int(w[2]))} answering {protocol.type_name(protocol.H2D, int(w[0]))} "
                  f"(0x{int(w[0]):02X}), "
                  f"joint {int(w[1])}", file=sys.stderr)
    else:
        capture.write_trace(args.output, mapping.host_events(msgs), mp.clkin_hz, args.mode, "", note)
        replies = rejected = 0
    print(f"frames: {stats['frames']} read, {stats['decoded']} decoded, {stats['unknown_id']} with IDs not in "
          f"{mp.dbc_path.name} (skipped, counted)" +
          (f", {stats['remote']} remote frames (no signals; skipped, counted)" if stats["remote"] else ""))
    if not stats["emitted"]:
        print(f"c30trace: warning: {args.log}: no {mp.trigger.name} frame came after every mapped signal: "
              f"the trace holds the prelude only", file=sys.stderr)
    print(f"{mp.message}: {stats['emitted']} written ({stats['triggers_before_all_signals']} {mp.trigger.name} "
          f"frames came before every mapped signal was seen), prelude {len(mp.prelude)}")
    if args.firmware:
        print(f"ran on {args.firmware}: {replies} replies, {rejected} rejected messages")
    print(f"wrote {args.output} and {sidecar_path(args.output)}")
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--no-sidecar", action="store_true", help="ignore the sidecar (cycles from the 1 us timestamps)")
    p.add_argument("--require-sidecar", action="store_true", help="a missing sidecar is an error")
    # The same two options after the subcommand too (`c30trace info X --require-sidecar`);
    # SUPPRESS keeps a subcommand that does not name them from resetting the ones given before it.
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--no-sidecar", action="store_true", default=argparse.SUPPRESS,
                        help="ignore the sidecar (cycles from the 1 us timestamps)")
    common.add_argument("--require-sidecar", action="store_true", default=argparse.SUPPRESS,
                        help="a missing sidecar is an error")
    sub = p.add_subparsers(dest="command", required=True)

    def command(name, help, description=None):
        return sub.add_parser(name, help=help, description=description or help, parents=[common])

    s = command("info", "duration, message counts, sample gaps, deadline misses")
    s.add_argument("trace")
    s = command("export", "CSV/Parquet of decoded signals, or ASC/BLF/candump via python-can")
    s.add_argument("trace")
    s.add_argument("-o", "--output", required=True)
    s.add_argument("--message", help="CSV/Parquet only: one message kind (" +
                   ", ".join(n for n, _ in protocol.LAYOUTS.values()) + ")")
    s.add_argument("--bus-view", action="store_true",
                   help="ASC/BLF/log: IEEE floats and sequence bits 0, as c30lab_mailbox.dbc describes")
    s = command("plot", "PNG of signals over emulated time")
    s.add_argument("trace")
    s.add_argument("-o", "--output", required=True)
    s.add_argument("signals", nargs="+", metavar="SIGNAL", help="MESSAGE.FIELD, e.g. TORQUE.tau0 SAMPLE.q0")
    s = command("diff", "compare two traces message by message (exit 1 if they differ)")
    s.add_argument("a")
    s.add_argument("b")
    s.add_argument("--strict-timing", action="store_true",
                   help="a message at another cycle is a difference too (as c30replay --strict-timing)")
    s = command("replay", "run c30replay (further options are passed on)",
                description="Runs c30replay on TRACE. --no-sidecar and every option not listed here "
                            "(--tolerance X, --strict-timing, --tail-cycles N, --clock-mhz F, --record NEW.log, "
                            "-q) go to c30replay; see c30replay --help. --require-sidecar is checked here. "
                            "Exit 0 identical, 1 divergence, 2 bad input.")
    s.add_argument("trace")
    s.add_argument("--firmware", required=True)
    s.add_argument("--c30replay", metavar="PATH",
                   help="the c30replay to run (default: $C30_BIN/c30replay, PATH, then build/bin of the source "
                        "checkout in or above the current directory, or of the one the package was built from)")
    s = command("map", "a foreign CAN log (DBC signals) -> host->DSP messages, via a mapping file")
    s.add_argument("log", help="a candump -L log (.log or .log.gz)")
    s.add_argument("--mapping", required=True, help="the mapping file (TOML; docs/python.md)")
    s.add_argument("-o", "--output", required=True, help="the trace to write (X.log or X.log.gz, and X.json)")
    s.add_argument("--firmware", help="also run the messages on this firmware and record its replies")
    s.add_argument("--mode", choices=("cycle", "functional"), default="cycle",
                   help="the emulator mode the sidecar records and --firmware runs in (default: cycle)")
    s.add_argument("--strict", action="store_true", help="an ID not in the DBC, or a remote frame, is an error")
    args, rest = p.parse_known_args(argv)
    if rest and args.command != "replay":
        p.error(f"unrecognized arguments: {' '.join(rest)}")
    if args.no_sidecar and args.require_sidecar:  # not "the sidecar is missing" when it is there
        p.error("--no-sidecar and --require-sidecar conflict: ignore the sidecar, or require it, not both")
    try:
        if args.command == "replay":
            return cmd_replay(args, rest)
        return {"info": cmd_info, "export": cmd_export, "plot": cmd_plot, "diff": cmd_diff,
                "map": cmd_map}[args.command](args)
    except TraceError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # `c30trace ... | head`: the reader left; not an error of ours
        sys.stdout = None
        return 0
    except OSError as e:  # say which file and why, not Python's "[Errno 2]"
        where = e.filename if e.filename else ""
        print(f"{PROG}: error: {where}{': ' if where else ''}{e.strerror or e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
