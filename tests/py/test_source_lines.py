"""c30cc -g line numbers as c30run uses them: --profile-lines and --debug."""
import re
import struct

import pytest

from test_c30run import backtraces

# Line numbers matter: the tests name them.
SOURCE = """int data[64];
volatile int result;

int sum(int n)
{
    int s = 0;
    int i;
    for (i = 0; i < n; i++)
        s += data[i] << 1;
    return s;
}

int main(void)
{
    int k;
    for (k = 0; k < 64; k++) data[k] = k;
    result = sum(64);
    return 0;
}
"""
LOOP_BODY = 9   # runs 64 times
LOOP_HEAD = 8   # initialisation and first test: once
RETURN = 10


def build(run_tool, tmp_path, *flags, name="loop"):
    src = tmp_path / "loop.c"
    src.write_text(SOURCE)
    out = tmp_path / f"{name}.out"
    p = run_tool("c30cc", *flags, src, "-o", out)
    assert p.returncode == 0, p.stderr
    return out


def tables(stdout):
    """--profile then --profile-lines: {function: (cycles, instructions)}, {(line, function): (cycles, instructions)}."""
    functions, lines = {}, {}
    head, tail = stdout.split("\n\n")
    for row in head.splitlines()[1:]:
        f = row.split()
        functions[f[0]] = (int(f[1]), int(f[3]))
    for row in tail.splitlines()[1:]:
        line = "(no line)" if row.startswith("(no line)") else row.split()[0]
        function, cycles, _, instructions, _ = row[len(line):].split()
        lines[(line, function)] = (int(cycles), int(instructions))
    return functions, lines


@pytest.fixture()
def program(run_tool, tmp_path):
    return build(run_tool, tmp_path, "-g")


def test_assembly_carries_line_directives(run_tool, tmp_path):
    src = tmp_path / "loop.c"
    src.write_text(SOURCE)
    p = run_tool("c30cc", "-g", "--no-source-comments", "-S", src, "-o", tmp_path / "loop.asm")
    assert p.returncode == 0, p.stderr
    text = (tmp_path / "loop.asm").read_text()
    assert '\t.file\t"loop.c"' in text
    assert "\t.func\t_sum" in text and "\t.endfunc" in text
    assert f"\t.line\t{LOOP_BODY}\n" in text
    assert "; loop.c:" not in text  # -g alone adds no comments
    plain = run_tool("c30cc", "-S", src, "-o", tmp_path / "plain.asm")
    assert plain.returncode == 0 and ".line" not in (tmp_path / "plain.asm").read_text()


# -O2 turns these loops into RPTB, RPTS and the parallel multiply-accumulate.
KERNELS = """float a[32], b[32];
int c[32];
volatile float out;
volatile int iout;

int main(void)
{
    int i;
    float acc = 0.0f;
    int s = 0;
    for (i = 0; i < 32; i++) { a[i] = i; b[i] = 2.0f; c[i] = i; }
    for (i = 0; i < 32; i++)
        acc += a[i] * b[i];
    for (i = 0; i < 32; i++)
        s += c[i];
    out = acc;
    iout = s;
    return 0;
}
"""


@pytest.mark.parametrize("source", [SOURCE, KERNELS], ids=["loop", "kernels"])
@pytest.mark.parametrize("level", ["-O0", "-O1", "-O2"])
def test_g_does_not_change_the_code(run_tool, tmp_path, level, source):
    words = []
    src = tmp_path / "k.c"
    src.write_text(source)
    for flags, name in ((["-g"], "g"), ([], "plain")):
        out = tmp_path / f"{name}.out"
        p = run_tool("c30cc", level, *flags, src, "-o", out)
        assert p.returncode == 0, p.stderr
        dis = run_tool("c30dis", out)
        assert dis.returncode == 0, dis.stderr
        words.append([l for l in dis.stdout.splitlines() if not l.endswith(":")])
    assert words[0] == words[1]


def test_cycles_per_line_add_up_and_follow_the_source(run_tool, program):
    p = run_tool("c30run", program, "--profile", "--profile-lines")
    assert p.returncode == 0, p.stderr
    functions, lines = tables(p.stdout)
    # Every function's line rows add up to its row in the function table.
    for fn, (cycles, instructions) in functions.items():
        mine = [v for (_, f), v in lines.items() if f == fn]
        assert sum(c for c, _ in mine) == cycles, fn
        assert sum(i for _, i in mine) == instructions, fn
    assert sum(c for c, _ in lines.values()) == sum(c for c, _ in functions.values())
    body = lines[(f"loop.c:{LOOP_BODY}", "_sum")]
    # The loop body is the hot line: most of _sum, and 64 passes of the same instructions.
    assert body[0] > 0.8 * functions["_sum"][0]
    assert body[1] % 64 == 0
    assert 0 < lines[(f"loop.c:{LOOP_HEAD}", "_sum")][1] < 8
    assert 0 < lines[(f"loop.c:{RETURN}", "_sum")][1] < 8
    assert ("(no line)", "_c_int00") in lines  # the runtime has no line numbers
    # The function table is unchanged by --profile-lines.
    alone = run_tool("c30run", program, "--profile")
    assert alone.stdout == p.stdout.split("\n\n")[0] + "\n"


def test_profile_lines_without_line_numbers_warns(run_tool, tmp_path):
    out = build(run_tool, tmp_path)
    p = run_tool("c30run", out, "--profile-lines")
    assert p.returncode == 0
    assert "has no line numbers (compile with c30cc -g)" in p.stderr
    rows = p.stdout.splitlines()[1:]
    assert rows and all(r.startswith("(no line)") for r in rows)


def test_debugger_breaks_on_a_source_line(run_tool, program, tmp_path):
    script = "b loop.c:9\nc\nwhere\nlist\nc\nb loop.c:7\nb loop.c:99\nb other.c:1\nq\n"
    p = run_tool("c30run", program, "--debug", stdin=script, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    out = p.stdout
    assert re.search(r"breakpoint at loop\.c:9 \(0x[0-9A-F]{6}\)", out)
    stops = re.findall(r"stopped: breakpoint\ncycle (\d+)  PC ([0-9A-F]{6}) .*\nat loop\.c:9 \(_sum\): s \+= data\[i\] << 1;", out)
    assert len(stops) == 2 and stops[0][1] == stops[1][1] and int(stops[1][0]) > int(stops[0][0])
    assert re.search(r"^=>    9          s \+= data\[i\] << 1;$", out.replace("(c30) ", ""), re.M)
    assert "line 7 has no code; using line 8" in out
    assert "loop.c has no code at or after line 99" in out
    assert "no line numbers for 'other.c'" in out


def test_debugger_without_line_numbers_explains(run_tool, tmp_path):
    out = build(run_tool, tmp_path)
    p = run_tool("c30run", out, "--debug", stdin="b loop.c:9\nlist\nq\n")
    assert "has no line numbers (compile it with c30cc -g)" in p.stdout
    assert "no source line at PC" in p.stdout


def test_debugger_list_explains_a_line_past_the_end_and_a_bad_spec(run_tool, program, tmp_path):
    # SOURCE is 19 lines long; PC starts in crt0 (no line), loop.c is the only file.
    script = "list 20\nlist loop.c:120\nlist loop.c:19\nlist other.c:3\nlist loop.c:x\nlist loop.c:0\nlist 2x\nq\n"
    p = run_tool("c30run", program, "--debug", stdin=script, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    out = p.stdout.replace("(c30) ", "").splitlines()
    assert out[2:5] == ["error: line 20 is past the end of loop.c (19 lines)",
                        "error: line 120 is past the end of loop.c (19 lines)",
                        "     14  {"]
    assert out[5:10] == ["     15      int k;", "     16      for (k = 0; k < 64; k++) data[k] = k;",
                         "     17      result = sum(64);", "     18      return 0;", "     19  }"]
    assert out[10:] == ["error: no line numbers for 'other.c'; the program's files: loop.c",
                        "error: 'loop.c:x': expected LINE or FILE:LINE with a line number from 1",
                        "error: 'loop.c:0': expected LINE or FILE:LINE with a line number from 1",
                        "error: '2x': expected LINE or FILE:LINE with a line number from 1"]


def test_debugger_list_asks_for_a_file_when_line_alone_is_ambiguous(run_tool, tmp_path):
    (tmp_path / "loop.c").write_text(SOURCE)
    (tmp_path / "extra.c").write_text("int twice(int x)\n{\n    return x + x;\n}\n")
    out = tmp_path / "two.out"
    assert run_tool("c30cc", "-g", tmp_path / "loop.c", tmp_path / "extra.c", "-o", out).returncode == 0
    p = run_tool("c30run", out, "--debug", stdin="list 3\nlist extra.c:3\nq\n", cwd=tmp_path)
    assert re.search(r"^error: PC has no source line, so LINE names no file: say FILE:LINE "
                     r"\(the program's files: (loop\.c extra\.c|extra\.c loop\.c)\)$", p.stdout.replace("(c30) ", ""), re.M)
    assert "      3      return x + x;" in p.stdout


def line_table_offset(data):
    """File offset and count of .text's line entries (COFF2 header layout, docs/coff.md)."""
    nsec, opthdr = struct.unpack_from("<H", data, 2)[0], struct.unpack_from("<H", data, 16)[0]
    for i in range(nsec):
        h = 22 + opthdr + 48 * i
        if data[h:h + 8].rstrip(b"\0") == b".text":
            return struct.unpack_from("<I", data, h + 28)[0], struct.unpack_from("<I", data, h + 36)[0]
    raise AssertionError("no .text")


def test_corrupt_line_numbers_are_errors(run_tool, program, tmp_path):
    good = program.read_bytes()
    at, count = line_table_offset(good)
    assert count > 2
    bad_symbol = bytearray(good)
    struct.pack_into("<I", bad_symbol, at, 0x7FFFFFFF)  # the first entry names a function by index
    (tmp_path / "bad1.out").write_bytes(bad_symbol)
    p = run_tool("c30run", tmp_path / "bad1.out")
    assert p.returncode == 2 and "names symbol index 2147483647" in p.stderr
    bad_address = bytearray(good)
    struct.pack_into("<I", bad_address, at + 6, 0x7FFFFF)  # the second: an address far outside
    (tmp_path / "bad2.out").write_bytes(bad_address)
    p = run_tool("c30run", tmp_path / "bad2.out", "--profile-lines")
    assert p.returncode == 2 and "bad line-number information" in p.stderr and "lies outside function" in p.stderr
    assert run_tool("c30run", tmp_path / "bad2.out").returncode == 0  # a plain run does not need them


def stops_at(stdout):
    return stops_at_line(stdout, "loop.c")


def stops_at_line(stdout, name):
    return [int(n) for n in re.findall(rf"^(?:\(c30\) )?at {re.escape(name)}:(\d+) ", stdout, re.M)]


def test_debugger_steps_by_source_line(run_tool, program):
    # Into sum: 6, 8 (line 7 has no code), then the loop body each pass.
    p = run_tool("c30run", program, "--debug", stdin="b loop.c:6\nc\nn\nn\nn\nq\n")
    assert stops_at(p.stdout) == [6, 8, 9, 9]
    # Over the call in line 17: the next stop is line 18, nothing of sum in between.
    p = run_tool("c30run", program, "--debug", stdin="b loop.c:17\nc\nn\nq\n")
    assert stops_at(p.stdout) == [17, 18]
    # A deleted line breakpoint no longer stops.
    p = run_tool("c30run", program, "--debug", stdin="b loop.c:9\ndelete loop.c:9\nc\nq\n")
    assert "breakpoint removed at loop.c:9" in p.stdout and "stopped: halted" in p.stdout
    assert stops_at(p.stdout) == []
    # Deleting a line without a breakpoint says so.
    p = run_tool("c30run", program, "--debug", stdin="delete loop.c:9\nq\n")
    assert re.search(r"^(?:\(c30\) )?error: no breakpoint at loop\.c:9 \(0x[0-9A-F]{6}\)$", p.stdout, re.M)
    assert "removed" not in p.stdout
    # Setting a line breakpoint again says so, as for an address (tools.md).
    p = run_tool("c30run", program, "--debug", stdin="b loop.c:9\nb loop.c:9\nq\n")
    lines = re.findall(r"^(?:\(c30\) )?(breakpoint at loop\.c:9 \(0x[0-9A-F]{6}\).*)$", p.stdout, re.M)
    assert len(lines) == 2 and not lines[0].endswith("(already set)") and lines[1].endswith(" (already set)")
    # A count from 1 only; a refused one runs nothing.
    p = run_tool("c30run", program, "--debug", stdin="n -1\nn 0\nq\n")
    assert p.stdout.replace("(c30) ", "").splitlines()[2:] == [
        "error: count '-1' is not a number from 1 to 4294967295", "error: count '0' is not a number from 1 to 4294967295"]


FIR = """int coef[8] = {1, 2, 3, 4, 5, 6, 7, 8};
int samples[8] = {8, 7, 6, 5, 4, 3, 2, 1};
volatile int result;

int fir(const int *x, const int *h, int n)
{
    int acc = 0;
    int i;
    for (i = 0; i < n; i++) {
        int p;
        p = x[i] * h[i];

        acc += p;
    }
    return acc;
}

int main(void)
{
    result = fir(samples, coef, 8);
    return 0;
}
"""


def debug_c(run_tool, tmp_path, name, source, level, script):
    """Compiles SOURCE as tmp_path/NAME.c with -g at LEVEL and runs SCRIPT in c30run's debugger there."""
    (tmp_path / f"{name}.c").write_text(source)
    out = tmp_path / f"{name}.out"
    assert run_tool("c30cc", level, "-g", tmp_path / f"{name}.c", "-o", out).returncode == 0
    return run_tool("c30run", out, "--debug", stdin=script, cwd=tmp_path)


def stop_cycles(stdout):
    return [int(n) for n in re.findall(r"^(?:\(c30\) )?cycle (\d+)  PC ", stdout, re.M)]


@pytest.mark.parametrize("level", ["-O0", "-O1"])
def test_debugger_steps_off_a_breakpoint_a_step_ended_on(run_tool, tmp_path, level):
    # A `n` or `s` that ends on a breakpoint (line 13, once per pass) stops there
    # quietly; the command after it runs on from it instead of reporting it again.
    p = debug_c(run_tool, tmp_path, "fir", FIR, level, "b fir.c:13\nc\nn\nn\nn\nn\ns\nc\ns\ns 3\nc\nq\n")
    assert p.returncode == 0, p.stderr
    cycles = stop_cycles(p.stdout)
    assert len(cycles) == 11  # reset, then one stop per command
    assert all(a < b for a, b in zip(cycles, cycles[1:])), cycles
    # Each `n` goes on to the next line: 11, then the breakpoint's line 13 again, not reported as a stop.
    assert stops_at_line(p.stdout, "fir.c")[:5] == [13, 11, 13, 11, 13]
    assert p.stdout.count("stopped: breakpoint") == 3  # one per `c`, each a whole pass


NESTED = """volatile int out;
int f(int a)
{
    return a + 1;
}
int g(int b)
{
    return b + b;
}
int main(void)
{
    out = g(f(1));
    out = 0;
    return 0;
}
"""


@pytest.mark.parametrize("level", ["-O0", "-O1", "-O2"])
def test_debugger_next_from_a_return_steps_over_the_callers_next_call(run_tool, tmp_path, level):
    p = debug_c(run_tool, tmp_path, "nest", NESTED, level, "b nest.c:4\nc\nn\nn\nq\n")
    # f returns into the middle of line 12, which then calls g: g's line is inside a call, so 13.
    assert [int(n) for n in re.findall(r"^(?:\(c30\) )?at nest\.c:(\d+) ", p.stdout, re.M)] == [4, 13, 14]


ISR = """#include <c30.h>
volatile int ticks;
__interrupt(C30_VECTOR_TINT0) void tick(void) { ticks = ticks + 1; }
int main(void) {
  *(volatile unsigned *)0x808028 = 50;     /* timer 0 period */
  *(volatile unsigned *)0x808020 = 0x2C0;  /* GO | HLD | CLKSRC */
  c30_set_ie(1u << 8);                     /* ETINT0 */
  c30_enable_interrupts();
  while (ticks < 3) { }
  c30_disable_interrupts();
  return ticks;
}
"""


def test_debugger_stops_at_an_interrupt_handler_before_its_first_instruction(run_tool, tmp_path):
    (tmp_path / "isr.c").write_text(ISR)
    out = tmp_path / "isr.out"
    assert run_tool("c30cc", "-O2", "-g", tmp_path / "isr.c", "-o", out).returncode == 0
    p = run_tool("c30run", out, "--debug", stdin="b _tick\nc\nc\nc\nc\nq\n", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert p.stdout.count("stopped: breakpoint") == 3  # once per tick; the fourth `c` runs to the halt
    assert p.stdout.count("at isr.c:3 (_tick)") >= 3


RECURSION = """volatile int out;

int sum(int n)
{
    if (n <= 1)
        return 1;
    return n + sum(n - 1);
}

int main(void)
{
    out = sum(3);
    return 0;
}
"""
# crt0.asm is linked first (.text from 0x000040); its `call _main` is word 10, so main returns to word 11.
CRT0_FRAME = "00004B  _c_int00+11"


@pytest.mark.parametrize("level", ["-O0", "-O1", "-O2"])
def test_debugger_where_in_a_recursion_three_deep(run_tool, tmp_path, level):
    p = debug_c(run_tool, tmp_path, "rec", RECURSION, level, "b rec.c:6\nc\nwhere\nq\n")
    assert p.returncode == 0, p.stderr
    # Line 6 first runs in sum(1), called from sum(2), called from sum(3), called from main.
    [frames] = backtraces(p.stdout)
    assert len(frames) == 5
    assert re.fullmatch(r"#0  [0-9A-F]{6}  _sum\+\d+  at rec\.c:6", frames[0])
    assert re.fullmatch(r"#1  [0-9A-F]{6}  _sum\+\d+  at rec\.c:7", frames[1])
    assert frames[2] == "#2" + frames[1][2:]  # both return into sum after its call
    assert re.fullmatch(r"#3  [0-9A-F]{6}  _main\+\d+  at rec\.c:12", frames[3])
    assert frames[4] == "#4  " + CRT0_FRAME


ISR_CALLS = """#include <c30.h>
volatile int ticks;
void bump(void) { ticks = ticks + 1; }
__interrupt(C30_VECTOR_TINT0) void tick(void) { bump(); }
int main(void) {
  *(volatile unsigned *)0x808028 = 50;     /* timer 0 period */
  *(volatile unsigned *)0x808020 = 0x2C0;  /* GO | HLD | CLKSRC */
  c30_set_ie(1u << 8);                     /* ETINT0 */
  c30_enable_interrupts();
  while (ticks < 3) { }
  c30_disable_interrupts();
  return ticks;
}
"""


@pytest.mark.parametrize("level", ["-O1", "-O2"])
def test_debugger_where_shows_an_interrupt_handler_and_its_call(run_tool, tmp_path, level):
    p = debug_c(run_tool, tmp_path, "isr", ISR_CALLS, level, "b _tick\nb _bump\nc\nwhere\nc\nwhere\nq\n")
    assert p.returncode == 0, p.stderr
    tick, bump = (a.upper() for a in re.findall(r"^(?:\(c30\) )?breakpoint at 0x([0-9a-fA-F]{6})$", p.stdout, re.M))
    entry, inside = backtraces(p.stdout)
    # The first tick arrives while main waits in line 10.
    assert entry[0] == f"#0  {tick}  _tick  at isr.c:4  [interrupt TINT0]"
    assert re.fullmatch(r"#1  [0-9A-F]{6}  _main\+\d+  at isr\.c:10", entry[1])
    assert entry[2:] == ["#2  " + CRT0_FRAME]
    assert inside[0] == f"#0  {bump}  _bump  at isr.c:3"
    assert re.fullmatch(r"#1  [0-9A-F]{6}  _tick\+\d+  at isr\.c:4  \[interrupt TINT0\]", inside[1])
    assert inside[2:] == ["#2" + entry[1][2:], "#3  " + CRT0_FRAME]


MAT_VEC = """void mat_vec(int rows, int cols, const float *M, const float *v, float *out) {
  int i, j;
  for (i = 0; i < rows; i++) {
    float s = 0.0f;
    for (j = 0; j < cols; j++) s += M[i * cols + j] * v[j];
    out[i] = s;
  }
}
"""


@pytest.mark.parametrize("level", ["-O0", "-O1", "-O2"])
def test_comments_and_line_info_change_no_instruction(run_tool, tmp_path, level):
    # --no-source-comments lost mat_vec's *AR5++ strength reduction at -O2 (the passes saw fewer markers)
    src = tmp_path / "mv.c"
    src.write_text(MAT_VEC)
    listings = []
    for flags in ([], ["--no-source-comments"], ["-g"], ["-g", "--no-source-comments"]):
        out = tmp_path / f"mv{len(listings)}.asm"
        assert run_tool("c30cc", level, *flags, "-S", src, "-o", out).returncode == 0
        listings.append([l for l in out.read_text().splitlines()
                         if l and not l.startswith(";") and not l.startswith(("\t.line", "\t.file", "\t.func", "\t.endfunc"))])
    assert all(l == listings[0] for l in listings[1:])
