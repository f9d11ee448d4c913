"""c30run, c30ld and c30dis as a user runs them: formats, exit codes, errors."""
import json
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

PROGRAM = """
        .global start, fir, scale
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   3, ar4
again:  call  fir
        call  scale
        db    ar4, again
        br    $
fir:    ldi   @pc, ar0
        ldf   0.0, r2
        rpts  15
        addf  *ar0++, r2
        rets
scale:  mpyf  2.0, r2
        stf   r2, @result
        rets
stk:    .word 0809f00h
pc:     .word coef
result: .word 0
coef:   .float 1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16
"""


@pytest.fixture()
def program(tmp_path, run_tool):
    src = tmp_path / "prog.asm"
    src.write_text(PROGRAM)
    out = tmp_path / "prog.out"
    p = run_tool("c30as", "-o", out, src)
    assert p.returncode == 0, p.stderr
    return out


def test_regs_dump_stats(run_tool, program):
    p = run_tool("c30run", program, "--regs", "--dump", "result", "--dump", "coef:2", "--stats")
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    # sum(1..16) = 136, doubled = 272 = 1.0625 * 2^8 -> 08:08000000
    assert "R2 = 08:08000000 (272; int 134217728)" in lines
    assert re.search(r"^AR4 = 0x00FFFFFF$", p.stdout, re.M)
    assert re.search(r"^PC = 0x[0-9A-F]{6}$", p.stdout, re.M)
    dump = [l for l in lines if re.match(r"^0x[0-9A-F]{6}: 0x[0-9A-F]{8}$", l)]
    assert dump[0].endswith("0x08080000")  # STF of 272.0
    assert dump[1].endswith("0x00000000") and dump[2].endswith("0x01000000")  # 1.0, 2.0
    stats = dict(l.split(": ", 1) for l in lines if ": " in l and not l.startswith("0x"))
    assert int(stats["instructions"]) > 0
    assert int(stats["cycles"]) >= int(stats["instructions"])
    assert "stalls.wait state" in stats


def test_functional_and_cycle_modes_agree_on_state(run_tool, program):
    a = run_tool("c30run", program, "--regs", "--mode", "functional")
    b = run_tool("c30run", program, "--regs", "--mode", "cycle")
    assert a.stdout == b.stdout


def test_trace_is_a_commit_log(run_tool, program, tmp_path):
    trace = tmp_path / "t.txt"
    assert run_tool("c30run", program, "--trace", trace).returncode == 0
    lines = trace.read_text().splitlines()
    assert re.match(r"^\d+ [0-9A-F]{6} [0-9A-F]{8} \S", lines[0])
    assert any(" ; R2=" in l for l in lines)
    assert any(re.search(r"\[[0-9A-F]{6}\]=[0-9A-F]{8}", l) for l in lines)  # the STF


def test_profile_folded_chrome(run_tool, program, tmp_path):
    folded, chrome = tmp_path / "f.txt", tmp_path / "c.json"
    p = run_tool("c30run", program, "--profile", "--folded", folded, "--chrome-trace", chrome)
    assert p.returncode == 0, p.stderr
    table = p.stdout.splitlines()
    assert table[0].split()[:2] == ["function", "cycles"]
    assert table[1].split()[0] == "fir"  # the hottest function first
    stacks = dict(l.rsplit(" ", 1) for l in folded.read_text().splitlines())
    assert "start;fir" in stacks and "start;scale" in stacks
    trace = json.loads(chrome.read_text())
    spans = [e for e in trace["traceEvents"] if e["ph"] != "M"]
    assert {"start", "fir", "scale"} <= {e["name"] for e in spans}
    assert all("cycle" in e["args"] for e in spans)
    # Perfetto names the track after the program and the CPU (metadata events)
    meta = {e["name"]: e["args"]["name"] for e in trace["traceEvents"] if e["ph"] == "M"}
    assert meta == {"process_name": str(program), "thread_name": "TMS320C30 CPU"}, meta


def test_profile_books_idle_waits_to_idle_not_to_the_waking_interrupt(run_tool, tmp_path):
    # The IDLE wait before a timer interrupt was charged to its handler (10x its own cycles).
    src = tmp_path / "idle.c"
    src.write_text("#include <c30.h>\nvolatile int ticks;\n"
                   "__interrupt(C30_VECTOR_TINT0) void on_tick(void) { ticks = ticks + 1; }\n"
                   "int main(void) {\n  *(volatile unsigned *)0x808028 = 500;\n  *(volatile unsigned *)0x808020 = 0x3C1;\n"
                   "  c30_set_ie(0x100);\n  c30_enable_interrupts();\n  while (ticks < 3) c30_idle();\n"
                   "  c30_disable_interrupts();\n  return ticks;\n}\n")
    exe, chrome = tmp_path / "idle.out", tmp_path / "idle.json"
    assert run_tool("c30cc", "-g", "-O1", src, "-o", exe).returncode == 0
    p = run_tool("c30run", exe, "--profile", "--stats", "--chrome-trace", chrome)
    assert p.returncode == 0, p.stderr
    rows = {m[0]: [int(x) for x in m[1:]] for m in re.findall(r"^(\S+) +(\d+) +[\d.]+% +(\d+) +(\d+)$", p.stdout, re.M)}
    cycles, instructions, stalls = rows["_on_tick"]
    # the handler's cycles: its instructions, their stalls and the three entries (5 cycles each, TI-UG 7-34)
    assert cycles == instructions + stalls + 3 * 5, rows
    assert rows["(idle)"][0] > 2000 and rows["(idle)"][1] == 0
    assert sum(r[0] for r in rows.values()) == int(re.search(r"cycles: (\d+)", p.stdout).group(1))
    # each interrupt span opens at the wake-up: none is longer than the handler's whole work
    spans, opened = [], None
    for e in json.loads(chrome.read_text())["traceEvents"]:
        if e["name"] == "_on_tick":
            if e["ph"] == "B":
                opened = e["args"]["cycle"]
            else:
                spans.append(e["args"]["cycle"] - opened)
    assert len(spans) == 3 and sum(spans) == cycles, (spans, cycles)


def test_debugger_session(run_tool, program):
    p = run_tool("c30run", program, "--debug", stdin="b scale\nc\nx result\nw result\nc\nfoo\nq\n")
    assert p.returncode == 0
    assert "stopped: breakpoint" in p.stdout
    assert "watchpoint" in p.stdout
    assert "unknown command 'foo'" in p.stdout
    long = run_tool("c30run", program, "--debug", stdin="break scale\ncontinue\nregs\nstep\nquit\n")
    assert long.returncode == 0 and "stopped: breakpoint" in long.stdout and "unknown command" not in long.stdout
    assert "R0 " in long.stdout or "R0=" in long.stdout or "r0" in long.stdout.lower()


def test_debugger_delete_says_when_there_was_no_breakpoint(run_tool, program):
    p = run_tool("c30run", program, "--debug", stdin="delete 0x67\nb scale\ndelete scale\ndelete scale\nc\nq\n")
    assert p.returncode == 0, p.stderr
    out = p.stdout.replace("(c30) ", "").splitlines()
    scale = out[3].split()[-1]
    assert out[2:6] == ["error: no breakpoint at 0x000067", f"breakpoint at {scale}",
                        f"breakpoint at {scale} removed", f"error: no breakpoint at {scale}"]
    assert "stopped: halted" in p.stdout


def test_dump_marks_device_registers(run_tool, tmp_path):
    # a timer's, the DMA's or the mailbox's registers dumped as 0x00000000, silently
    src = tmp_path / "d.asm"
    src.write_text("        .text\n        ldi 5, r0\n        br $\n")
    exe = tmp_path / "d.out"
    assert run_tool("c30as", "-o", exe, src).returncode == 0
    p = run_tool("c30run", exe, "--dump", "0x808024:1", "--dump", "0x808000:1", "--dump", "0x804000:1",
                 "--dump", "0x808064:1")
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines()[-4:] == ["0x808024: (device register)", "0x808000: (device register)",
                                          "0x804000: (device register)", "0x808064: 0x000010F8"]


def test_debugger_stays_where_the_program_halted(run_tool, program):
    # s, n and c after the halt ran the branch-to-itself on, the cycle climbing (472 -> 476 -> 480)
    p = run_tool("c30run", program, "--debug", stdin="c\ns\nc\nr\nq\n")
    assert p.returncode == 0, p.stderr
    out = p.stdout.replace("(c30) ", "")
    assert out.count("stopped: halted") == 1
    refusals = re.findall(r"the program has halted at PC (0x[0-9a-f]{6}), cycle (\d+): nothing more to run", out)
    assert len(refusals) == 2 and refusals[0] == refusals[1], out
    assert "R0 = " in out  # r still inspects it


def test_debugger_refuses_extra_words_and_keeps_one_breakpoint_and_watch_per_address(run_tool, program):
    script = "c 5\nx result 3 junk\nr now\nb scale\nb scale\nw result\nw result\nunwatch result\nunwatch result\n" \
             "delete scale\ndelete scale\nc\nq\n"
    p = run_tool("c30run", program, "--debug", stdin=script)
    assert p.returncode == 0, p.stderr
    out = p.stdout.replace("(c30) ", "").splitlines()
    scale, result = out[5].split()[-1], out[7].split()[-1]
    assert out[2:13] == [
        "error: unexpected '5': the command is `c`",
        "error: unexpected 'junk': the command is `x ADDR|SYMBOL [N]`",
        "error: unexpected 'now': the command is `r`",
        f"breakpoint at {scale}", f"breakpoint at {scale} (already set)",
        f"watching {result}", f"watching {result} (already)",
        f"no longer watching {result}", f"error: no watchpoint at {result}",
        f"breakpoint at {scale} removed", f"error: no breakpoint at {scale}"]  # one delete removes it: it was set once
    assert "stopped: halted" in p.stdout and f"watchpoint {result}:" not in p.stdout  # unwatched: no report


def test_debugger_counts_from_1_only(run_tool, program):
    # Negative, zero and non-numbers are refused, as --dump's COUNT is, and do nothing.
    script = "x result -1\nx result 0\nd start -2\nd start 0\ns -1\ns 0\ns 2x\nd start 16777217\ns 4294967296\n" \
             "x result 0x2\ns 3\nq\n"
    p = run_tool("c30run", program, "--debug", stdin=script)
    assert p.returncode == 0, p.stderr
    out = p.stdout.replace("(c30) ", "").splitlines()
    assert out[2:11] == [
        "error: count '-1' is not a number from 1 to 16777216",
        "error: count '0' is not a number from 1 to 16777216",
        "error: count '-2' is not a number from 1 to 16777216",
        "error: count '0' is not a number from 1 to 16777216",
        "error: count '-1' is not a number from 1 to 4294967295",
        "error: count '0' is not a number from 1 to 4294967295",
        "error: count '2x' is not a number from 1 to 4294967295",
        "error: count '16777217' is not a number from 1 to 16777216",
        "error: count '4294967296' is not a number from 1 to 4294967295"]
    assert len(out[11:13]) == 2 and all(re.match(r"^0x[0-9A-F]{6}: 0x[0-9A-F]{8}$", l) for l in out[11:13])
    assert re.match(r"^cycle \d+  PC 000043  CALL ", out[13])  # s 3: three instructions from reset, none before
    assert len(out) == 14
    # COUNT is decimal or 0x-hex: 010 is ten words, not eight (octal).
    p = run_tool("c30run", program, "--dump", "coef:010")
    assert p.returncode == 0 and len(p.stdout.splitlines()) == 10


def assemble(run_tool, tmp_path, text, name):
    src = tmp_path / f"{name}.asm"
    src.write_text(text)
    out = tmp_path / f"{name}.out"
    p = run_tool("c30as", "-o", out, src)
    assert p.returncode == 0, p.stderr
    return out


def backtraces(stdout):
    """Each backtrace `where` printed, as its list of frame lines."""
    blocks = []
    for line in stdout.replace("(c30) ", "\n").splitlines():
        if line.startswith("#0 "):
            blocks.append([])
        if line.startswith("#"):
            blocks[-1].append(line)
    return blocks


# The addresses in the comments are worked out by hand: the default map puts .text at 0x000040.
CALLS = """
        .global start, outer, inner, fact
        .text
start:  ldp   stk                ; 000040
        ldi   @stk, sp           ; 000041
        call  outer              ; 000042
        ldi   3, r0              ; 000043
        call  fact               ; 000044
        br    $                  ; 000045
outer:  ldi   1, r1              ; 000046
        call  inner              ; 000047
        rets                     ; 000048
inner:  ldi   2, r1              ; 000049
        rets                     ; 00004A
fact:   subi  1, r0              ; 00004B
        callnz fact              ; 00004C: taken while r0 > 0
        rets                     ; 00004D
stk:    .word 0809f00h
"""


def test_debugger_where_lists_the_callers_innermost_first(run_tool, tmp_path):
    out = assemble(run_tool, tmp_path, CALLS, "calls")
    script = "b inner\nb 4D\nc\nwhere\nc\nwhere\ns\nbt\ndelete 4D\nc\nbacktrace\nq\n"
    p = run_tool("c30run", out, "--debug", stdin=script)
    assert p.returncode == 0, p.stderr
    assert backtraces(p.stdout) == [
        # start calls outer, outer calls inner: each caller at its return address.
        ["#0  000049  inner", "#1  000048  outer+2", "#2  000043  start+3"],
        # fact's RETS is first reached in the third call (r0 = 0): three frames of fact.
        ["#0  00004D  fact+2", "#1  00004D  fact+2", "#2  00004D  fact+2", "#3  000045  start+5"],
        ["#0  00004D  fact+2", "#1  00004D  fact+2", "#2  000045  start+5"],  # one RETS later
        ["#0  000045  start+5"],  # halted: every call has returned
    ]


IRQ = """
        .sect ".vectors"
        .word start              ; 0: reset
        .space 8                 ; 1-8
        .word tick               ; 9: TINT0
        .global start, wait, tick, work
        .text
start:  ldp   stk                ; 000040
        ldi   @stk, sp           ; 000041
        ldi   @timer, ar0        ; 000042
        ldi   200, r0            ; 000043
        sti   r0, *+ar0(8)       ; 000044: timer 0 period
        ldi   2C0h, r0           ; 000045
        sti   r0, *ar0           ; 000046: GO | HLD | CLKSRC
        ldi   100h, ie           ; 000047: ETINT0
        or    2000h, st          ; 000048: GIE
        call  wait               ; 000049
        andn  2000h, st          ; 00004A
        br    $                  ; 00004B
wait:   idle                     ; 00004C
        rets                     ; 00004D: the interrupt returns here
tick:   call  work               ; 00004E
        reti                     ; 00004F
work:   addi  1, r5              ; 000050
        rets                     ; 000051
stk:    .word 0809f00h
timer:  .word 0808020h
"""


def test_debugger_where_marks_interrupt_frames(run_tool, tmp_path):
    out = assemble(run_tool, tmp_path, IRQ, "irq")
    p = run_tool("c30run", out, "--debug", stdin="b tick\nb work\nc\nwhere\nc\nwhere\nq\n")
    assert p.returncode == 0, p.stderr
    assert backtraces(p.stdout) == [
        # Stopped inside the entry, before tick's first instruction: its frame is there already.
        ["#0  00004E  tick  [interrupt TINT0]", "#1  00004D  wait+1", "#2  00004A  start+10"],
        ["#0  000050  work", "#1  00004F  tick+1  [interrupt TINT0]", "#2  00004D  wait+1", "#3  00004A  start+10"],
    ]


def test_exit_codes(run_tool, tmp_path):
    def build(text, name):
        src = tmp_path / f"{name}.asm"
        src.write_text(text)
        out = tmp_path / f"{name}.out"
        assert run_tool("c30as", "-o", out, src).returncode == 0
        return out

    spin = build("        .text\n        or 2000h, st\nloop:   br loop\n", "spin")
    p = run_tool("c30run", spin, "--max-cycles", "1000")
    assert p.returncode == 3 and "--max-cycles 1000 reached" in p.stderr
    # A halt whose last instruction ends past the limit did not finish within it (it exited 0).
    halt = build("        .text\n        nop\n        nop\nh:      br h\n", "halt")
    p = run_tool("c30run", halt, "--stats")
    assert p.returncode == 0, p.stderr
    cycles = int(next(l for l in p.stdout.splitlines() if l.strip().startswith("cycles:")).split()[1])
    p = run_tool("c30run", halt, "--max-cycles", str(cycles - 1))
    assert p.returncode == 3 and f"the program halted at cycle {cycles}, after the limit" in p.stderr, p.stderr
    assert run_tool("c30run", halt, "--max-cycles", str(cycles)).returncode == 0
    p = run_tool("c30run", spin, "--max-cycles", "-5")  # not a wrapped 2^64 - 5
    assert p.returncode == 2 and "expected a whole number of cycles, got '-5'" in p.stderr
    bad = build("        .text\n        nop\n        .word 03FFFFFFFh\n", "bad")
    p = run_tool("c30run", bad)
    assert p.returncode == 4 and "illegal instruction 0x3FFFFFFF at PC" in p.stderr
    # a long reason after a five-digit cycle was cut off at 160 characters
    late = build("        .text\n        ldi 2000, rc\n        rptb e\n        nop\ne:      nop\n"
                 "        .word 030000000h\n", "late")
    p = run_tool("c30run", late)
    line = next(l for l in p.stderr.splitlines() if "illegal instruction 0x30000000" in l)
    assert p.returncode == 4 and line.endswith(")") and line.count("(") == line.count(")"), line
    swi = build("        .text\n        nop\n        swi\n", "swi")
    p = run_tool("c30run", swi)  # the word and the cycle, as the other stops say them
    assert p.returncode == 4 and re.search(r"stopped: SWI \(0x66000000\) at PC 0x[0-9a-f]{6}, cycle \d+$", p.stderr.strip())
    slot = build("        .text\n        bned done\n        nop\n        callz done\n        nop\ndone:   br $\n", "slot")
    p = run_tool("c30run", slot)  # the instruction as c30dis shows it, not its table row CALL<c>
    assert p.returncode == 4 and re.fullmatch(
        r"c30run: error: CALLEQ 0x([0-9A-F]{6}) at PC 0x[0-9A-F]{6}, cycle \d+: a branch, call, return, trap, "
        r"repeat or IDLE in the delay slots of a delayed branch \(TI-UG 7-9\)\n", p.stderr), p.stderr
    unmapped = build("        .text\n        ldi @p, ar0\n        ldi *ar0, r0\n        br $\np: .word 0806000h\n", "un")
    p = run_tool("c30run", unmapped, "--on-unmapped", "stop")
    assert p.returncode == 4 and "reserved address" in p.stderr
    junk = tmp_path / "junk.out"
    junk.write_bytes(b"MZ" + b"\0" * 40)
    p = run_tool("c30run", junk)
    assert p.returncode == 2 and "bad magic" in p.stderr
    assert run_tool("c30run", junk, "--mode", "warp").returncode == 2
    assert run_tool("c30run", junk, "--clock", "fast").returncode == 2
    # An unlinked object would run its first word as the reset vector: refused.
    src = tmp_path / "obj.asm"
    src.write_text("        .text\nstart:  ldi 1, r0\n        br $\n")
    obj = tmp_path / "obj.obj"
    assert run_tool("c30as", "-c", "-o", obj, src).returncode == 0
    p = run_tool("c30run", obj)
    assert p.returncode == 2 and "not an executable but an object file" in p.stderr, p.stderr


def test_clock_needs_its_unit_and_a_c30_frequency(run_tool, program):
    def time(clock):
        p = run_tool("c30run", program, "--stats", "--clock", clock)
        assert p.returncode == 0, p.stderr
        return next(l for l in p.stdout.splitlines() if l.startswith("time: ")).split(" at ")[1]

    assert time("33MHz") == "CLKIN 33.000 MHz"
    assert time("33.3mhz") == "CLKIN 33.300 MHz"
    assert time("40000kHz") == time("40000000Hz") == "CLKIN 40.000 MHz"
    for clock, why in [("33", "give the unit (Hz, kHz or MHz), e.g. 33MHz"),
                       ("40000000", "give the unit (Hz, kHz or MHz), e.g. 40000000Hz"),
                       ("0MHz", "CLKIN must be from 1 MHz to 100 MHz"),
                       ("-40MHz", "CLKIN must be from 1 MHz to 100 MHz"),
                       ("0", "CLKIN must be from 1 MHz to 100 MHz"),
                       ("33Hz", "CLKIN must be from 1 MHz to 100 MHz"),
                       ("1e30MHz", "CLKIN must be from 1 MHz to 100 MHz"),
                       ("nanMHz", "CLKIN must be from 1 MHz to 100 MHz"),
                       ("MHz", "expected a frequency with its unit, e.g. 40MHz or 33.3MHz")]:
        p = run_tool("c30run", program, "--stats", "--clock", clock)
        assert (p.returncode, p.stdout, p.stderr) == (2, "", f"c30run: error: bad --clock '{clock}': {why}\n")


def test_a_c_program_that_spins_is_told_apart_from_one_that_returned(run_tool, tmp_path):
    (tmp_path / "spin.c").write_text("int main(void) { for (;;); }\n")
    (tmp_path / "ret.c").write_text("int main(void) { return 3; }\n")
    for name in ("spin", "ret"):
        assert run_tool("c30cc", tmp_path / f"{name}.c", "-o", tmp_path / f"{name}.out").returncode == 0
    p = run_tool("c30run", tmp_path / "spin.out")
    assert p.returncode == 0 and "not at __c30_halt: main did not return" in p.stderr
    assert "halted by a branch to itself with GIE = 0" in p.stderr
    (tmp_path / "idle.c").write_text("#include <c30.h>\nint main(void) { c30_idle(); return 1; }\n")
    assert run_tool("c30cc", tmp_path / "idle.c", "-o", tmp_path / "idle.out",
                    "-I", ROOT / "firmware/include").returncode == 0
    p = run_tool("c30run", tmp_path / "idle.out")  # it idles with no interrupt enabled: not a branch
    assert p.returncode == 0 and "halted by IDLE with no interrupt enabled at PC" in p.stderr
    p = run_tool("c30run", tmp_path / "ret.out", "--dump", "__c30_exit_code")
    assert p.returncode == 0 and "did not return" not in p.stderr and p.stdout.endswith(": 0x00000003\n")


def test_c30ld_with_command_file_and_map(run_tool, tmp_path):
    (tmp_path / "a.asm").write_text("        .global start, f\n        .text\nstart:  call f\n        br $\n")
    (tmp_path / "b.asm").write_text("        .global f\n        .text\nf:      ldi 5, r0\n        rets\n")
    for n in "ab":
        assert run_tool("c30as", "-c", "-o", tmp_path / f"{n}.obj", tmp_path / f"{n}.asm").returncode == 0
    cmd = tmp_path / "map.cmd"
    cmd.write_text("MEMORY { RAM0: origin = 0x809800, length = 0x400 }\nSECTIONS { .text: > RAM0 }\n")
    out, mapf = tmp_path / "p.out", tmp_path / "p.map"
    p = run_tool("c30ld", "-o", out, "-T", cmd, "-m", mapf, tmp_path / "a.obj", tmp_path / "b.obj")
    assert p.returncode == 0, p.stderr
    assert "0x809802  global  f" in mapf.read_text()
    dis = run_tool("c30dis", out).stdout.splitlines()
    assert "809800  62809802  CALL f" in dis or "809800  62809802  CALL 0x809802" in dis
    assert "f:" in dis
    cmd.write_text("MEMORY { RAM0: origin = 0x809800, length = 0x1 }\nSECTIONS { .text: > RAM0 }\n")
    p = run_tool("c30ld", "-o", out, "-T", cmd, tmp_path / "a.obj", tmp_path / "b.obj")
    assert p.returncode == 1 and "does not fit in region 'RAM0'" in p.stderr
    p = run_tool("c30ld", "-o", out, tmp_path / "a.obj")
    assert p.returncode == 1 and "undefined symbol 'f'" in p.stderr
    # an error about the whole link names the tool, not a placeholder file ("<input>: error:")
    p = run_tool("c30ld", "-o", out, "-e", "nosuch", tmp_path / "a.obj", tmp_path / "b.obj")
    assert p.returncode == 1 and p.stderr == "c30ld: error: entry point symbol 'nosuch' is not defined\n", p.stderr


@pytest.mark.parametrize("argv", [
    ["c30run", "{dir}"],
    ["c30dis", "{dir}"],
    ["c30ld", "-o", "{tmp}/x.out", "{dir}"],
    ["c30replay", "{trace}", "--firmware", "{dir}"],
    ["c30replay", "{dir}", "--firmware", "{firmware}"],
])
def test_a_directory_given_as_a_file_is_named_not_a_crash(run_tool, tmp_path, argv):
    # A directory opens as a stream on Linux; reading it threw, and the tools
    # aborted (exit 134) with libstdc++'s message.
    d = tmp_path / "d"
    d.mkdir()
    fill = {"dir": str(d), "tmp": str(tmp_path), "trace": str(ROOT / "traces" / "scara_pid_5kg_A.log"),
            "firmware": str(ROOT / "build" / "firmware" / "scara.out")}
    p = run_tool(*[a.format(**fill) for a in argv])
    assert p.returncode == 2, p.stderr
    assert f"{d}: " in p.stderr and "is a directory" in p.stderr


def test_unreadable_program_and_out_of_range_addresses_are_named(run_tool, program, tmp_path):
    p = run_tool("c30run", tmp_path / "nosuch.out")
    assert p.returncode == 2
    assert p.stderr == f"c30run: error: {tmp_path / 'nosuch.out'}: no such file\n"
    p = run_tool("c30run", "--debug", program, stdin="b 99999999\nb nosuch\nq\n")
    assert "error: '99999999' is beyond the 24-bit address space (0 to FFFFFF)" in p.stdout
    assert "error: 'nosuch' is neither a symbol nor a hex address" in p.stdout


def test_a_range_past_the_address_space_is_refused_not_wrapped(run_tool, program):
    p = run_tool("c30run", program, "--dump", "0xFFFFFF:3")
    assert (p.returncode, p.stdout) == (2, "")
    assert p.stderr == ("c30run: error: bad --dump '0xFFFFFF:3': words 0xFFFFFF to 0x1000001 run past "
                        "the 24-bit address space (0 to FFFFFF)\n")
    p = run_tool("c30run", program, "--dump", "0xFFFFFE:2")  # up to the last word is fine
    assert p.returncode == 0 and p.stdout.splitlines()[-1].startswith("0xFFFFFF: ")
    p = run_tool("c30run", program, "--debug", stdin="x 0xFFFFFF 3\nd 0xFFFFFE 3\nd 0xFFFFFE\nq\n")
    out = p.stdout.replace("(c30) ", "").splitlines()
    assert out[2:4] == ["error: words 0xFFFFFF to 0x1000001 run past the 24-bit address space (0 to FFFFFF)",
                        "error: words 0xFFFFFE to 0x1000000 run past the 24-bit address space (0 to FFFFFF)"]
    # d's default window stops at the last word.
    assert [l.split()[0] for l in out[4:]] == ["FFFFFE", "FFFFFF"]


def test_c30dis_words(run_tool):
    p = run_tool("c30dis", "--word", "0x0C800000", "0x6A00FFF9", "0x3FFFFFFF", "--start", "6")
    assert p.stdout.splitlines() == [
        "000006  0C800000  NOP", "000007  6A00FFF9  BU 0x000001", "000008  3FFFFFFF  .word 0x3FFFFFFF"]
    assert run_tool("c30dis", "--word", "xyz").returncode == 2
    p = run_tool("c30dis", "prog.out", "--word", "1")  # one or the other: the file was ignored
    assert p.returncode == 2 and "FILE excludes --word" in p.stderr


def test_c30dis_names_each_file_when_given_several(run_tool, program):
    lines = run_tool("c30dis", program, program).stdout.splitlines()
    assert lines[0] == f"; file {program}"
    assert lines.count(f"; file {program}") == 2 and lines[1].startswith("; section ")
    assert run_tool("c30dis", program).stdout.splitlines()[0].startswith("; section ")  # one file: as before


def test_c30dis_names_relocated_fields_of_an_object(run_tool, tmp_path):
    # In an object a relocated field holds only its addend: disassembled alone,
    # `call ext` read as a call of the word's own first label.
    src = tmp_path / "rel.asm"
    src.write_text("""        .global start
        .ref ext
        .text
start:  nop
        call ext
        bnz ext
        br start
        ldi @tbl,r0
        .data
tbl:    .word ext
        .word tbl+2
""")
    obj = tmp_path / "rel.obj"
    assert run_tool("c30as", "-c", src, "-o", obj).returncode == 0
    lines = run_tool("c30dis", obj).stdout.splitlines()
    assert "000001  62000000  CALL 0x000000  ; relocated: ext" in lines
    assert lines[4].startswith("000002  ") and lines[4].endswith("; relocated: ext")
    assert "000003  60000000  BR 0x000000  ; relocated: start" in lines
    assert "000004  08200000  LDI @0x0000,R0  ; relocated: tbl" in lines
    assert lines[-2].endswith("; relocated: ext")
    assert lines[-1].endswith("; relocated: tbl+2")
    # linked, nothing is relocated any more: plain lines
    exe = tmp_path / "rel.out"
    ext = tmp_path / "ext.asm"
    ext.write_text("        .global ext\n        .text\next:    rets\n")
    assert run_tool("c30as", "-c", ext, "-o", tmp_path / "ext.obj").returncode == 0
    assert run_tool("c30ld", "-o", exe, obj, tmp_path / "ext.obj").returncode == 0
    assert "relocated" not in run_tool("c30dis", exe).stdout


def test_an_empty_program_is_flagged_and_its_wild_run_reported_in_bounds(run_tool, tmp_path):
    # Nothing to run: the linker says so; run anyway, the CPU walks zero words
    # (ABSF R0, R0) through memory into the reserved space. Each address is
    # reported once, the first 32 only, then the total; then the illegal word stops it.
    src = tmp_path / "empty.asm"
    src.write_text("")
    out = tmp_path / "empty.out"
    p = run_tool("c30as", "-o", out, src)
    assert p.returncode == 0
    assert f"{src.name}: warning: the program has no code: no entry point (_c_int00 or start) and an empty .text" in p.stderr
    p = run_tool("c30run", "--mode", "functional", out)
    assert p.returncode == 4
    lines = p.stderr.splitlines()
    assert sum(re.search(r"warning: (reserved|unmapped) address 0x", line) is not None for line in lines) == 32
    assert "c30run: warning: more unmapped or reserved addresses may follow; only the first 32 are reported one by one" in lines
    total = [line for line in lines if line.endswith("addresses in all")]
    assert len(total) == 1 and int(total[0].split(" at ")[1].split()[0]) > 32
    assert "illegal instruction" in lines[-1]


# Every tool refuses to write over a file it reads (or to write two outputs
# into one file), with exit 2 and the file untouched.
@pytest.mark.parametrize("tool, args, victim", [
    ("c30as", ["-o", "{src}", "{src}"], "src"),
    ("c30as", ["--listing", "{src}", "-o", "{out}", "{src}"], "src"),
    ("c30as", ["--listing", "{out}", "-o", "{out}", "{src}"], "out"),
    ("c30ld", ["-o", "{obj}", "{obj}"], "obj"),
    ("c30ld", ["-o", "{tmp}/x.out", "-m", "{obj}", "{obj}"], "obj"),
    ("c30cc", ["-o", "{c}", "{c}"], "c"),
    ("c30cc", ["-S", "-o", "{c}", "{c}"], "c"),
    ("c30cc", ["-c", "-o", "{c}", "{c}"], "c"),
    ("c30run", ["{out}", "--trace", "{out}"], "out"),
    ("c30run", ["{out}", "--chrome-trace", "{out}"], "out"),
    ("c30run", ["{out}", "--folded", "{out}"], "out"),
    ("c30run", ["{out}", "--trace", "{tmp}/t.txt", "--folded", "{tmp}/./t.txt"], None),
])
def test_tools_refuse_to_overwrite_their_inputs(run_tool, program, tmp_path, tool, args, victim):
    files = {"src": tmp_path / "p.asm", "out": program, "obj": tmp_path / "p.obj", "c": tmp_path / "m.c"}
    files["src"].write_text(PROGRAM)
    assert run_tool("c30as", "-c", "-o", files["obj"], files["src"]).returncode == 0
    files["c"].write_text("int main(void) { return 0; }\n")
    before = {k: v.read_bytes() for k, v in files.items()}
    argv = [a.format(tmp=tmp_path, **files) for a in args]
    p = run_tool(tool, *argv)
    assert p.returncode == 2, p.stderr
    assert "refusing to overwrite" in p.stderr or "different names" in p.stderr
    for k, v in files.items():
        assert v.read_bytes() == before[k], f"{k} was changed"
    if victim is None:
        assert not (tmp_path / "t.txt").exists()


def test_debug_refuses_the_after_run_reports(run_tool, program, tmp_path):
    for option in (["--stats"], ["--regs"], ["--dump", "result"], ["--profile"], ["--trace", str(tmp_path / "t")],
                   ["--chrome-trace", str(tmp_path / "c.json")], ["--folded", str(tmp_path / "f")]):
        p = run_tool("c30run", program, "--debug", *option, stdin="c\n")
        assert p.returncode == 2, option
        assert "excludes" in p.stderr
    assert not any(tmp_path.glob("t")) and not any(tmp_path.glob("*.json"))
