"""c30as as a user runs it: outputs, listing, diagnostics, exit codes, one-step link."""
import struct

import pytest

PROGRAM = """\
        .global start
start:  ldi     65535,r0        ; 0x0860FFFF
        mpyf3   *ar0,*ar1,r0
||      addf3   r4,r5,r2
loop:   db      ar1,loop
        .data
value:  .word   start
"""


def c30as(run_tool, *args):
    return run_tool("c30as", *args)


def write(tmp_path, name, text):
    p = tmp_path / name
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)
    return p


def coff_header(path):
    data = path.read_bytes()
    magic, nscns, _time, _symptr, nsyms, opthdr, flags, target = struct.unpack_from("<HHIIIHHH", data)
    return dict(magic=magic, nscns=nscns, nsyms=nsyms, opthdr=opthdr, flags=flags, target=target)


def test_help(run_tool):
    p = c30as(run_tool, "--help")
    assert p.returncode == 0
    for option in ("-o", "-l", "--listing", "-I", "--mrev", "--link", "-e", "-c"):
        assert option in p.stdout


def test_object_by_default(run_tool, tmp_path):
    src = write(tmp_path, "prog.asm", PROGRAM)
    p = c30as(run_tool, src)
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""
    h = coff_header(tmp_path / "prog.obj")
    assert h["magic"] == 0x00C2 and h["target"] == 0x0093
    assert h["nscns"] == 3 and h["opthdr"] == 0
    assert h["flags"] & 0x0002 == 0          # not an executable
    assert h["flags"] & 0x0100               # little-endian


def test_listing_default_name_and_explicit_file(run_tool, tmp_path):
    src = write(tmp_path, "prog.asm", PROGRAM)
    assert c30as(run_tool, "-l", "-o", tmp_path / "x.obj", src).returncode == 0
    lines = (tmp_path / "prog.lst").read_text().splitlines()
    assert lines[0] == f"c30as listing of {src}"
    assert lines[3] == "    1  000000                   .global start"
    assert lines[4] == "    2  000000 0860FFFF  start:  ldi     65535,r0        ; 0x0860FFFF"
    assert lines[5].startswith("    3  000001 802CC1C0 ")
    assert lines[6] == "    4                   ||      addf3   r4,r5,r2"
    assert lines[7].startswith("    5  000002 6E40FFFF ")
    assert lines[9] == "    7  000000 00000000' value:  .word   start"
    out = tmp_path / "other.txt"
    assert c30as(run_tool, "--listing", out, "-o", tmp_path / "y.obj", src).returncode == 0
    assert out.read_text().splitlines()[4] == lines[4]


def test_errors_exit_1_with_location_and_caret(run_tool, tmp_path):
    src = write(tmp_path, "bad.asm", " nop\n mpyf3 r0,r1,ar1\n ldi 70000,r0\n")
    p = c30as(run_tool, src)
    assert p.returncode == 1
    assert not (tmp_path / "bad.obj").exists()
    lines = p.stderr.splitlines()
    assert lines[0] == f"{src}:2:14: error: expected a register R0-R7 for MPYF3's destination, got 'ar1'"
    assert lines[1] == "     mpyf3 r0,r1,ar1"
    assert lines[2] == "                 ^"
    assert lines[3] == f"{src}:3:6: error: immediate 70000 is out of range for LDI's source (signed: -32768..65535)"


def test_twenty_errors_then_stop(run_tool, tmp_path):
    src = write(tmp_path, "many.asm", " and -1,r0\n" * 40)
    p = c30as(run_tool, src)
    assert p.returncode == 1
    assert p.stderr.count(": error: ") == 20
    assert "too many errors (20); stopping" in p.stderr


def test_warnings_do_not_fail(run_tool, tmp_path):
    src = write(tmp_path, "warn.asm", " ldf *ar0,r1\n|| ldf *ar1,r1\n call elsewhere\n")
    p = c30as(run_tool, src)
    assert p.returncode == 0
    assert "warning: both loads of this parallel pair write R1" in p.stderr
    assert "warning: 'elsewhere' is not defined in this file" in p.stderr
    assert (tmp_path / "warn.obj").exists()
    src = write(tmp_path, "big.asm", " .data\n .float 1e39, 1e-50\n")
    p = c30as(run_tool, src)  # the value as written, not as the assembler prints a double
    assert p.returncode == 0
    assert "big.asm:2:9: warning: '1e39' is too large for the C30 format; saturated" in p.stderr, p.stderr
    assert "big.asm:2:15: warning: '1e-50' is too small for the C30 format; stored as 0" in p.stderr, p.stderr


def test_silicon_revision(run_tool, tmp_path):
    src = write(tmp_path, "idle.asm", " idle2\n")
    p = c30as(run_tool, src)
    assert p.returncode == 1
    assert "IDLE2 needs C30 silicon revision 7 or later (assemble with --mrev 7)" in p.stderr
    assert c30as(run_tool, "--mrev", "7", src).returncode == 0


def test_include_dirs(run_tool, tmp_path):
    write(tmp_path, "inc/regs.inc", "COUNT .set 3\n")
    write(tmp_path, "src/part.asm", " ldi COUNT,r0\n")
    src = write(tmp_path, "src/main.asm", " .include \"regs.inc\"\n .copy part.asm\n")
    assert c30as(run_tool, src).returncode == 1  # regs.inc not found
    p = c30as(run_tool, "-I", tmp_path / "inc", "-l", src)
    assert p.returncode == 0, p.stderr
    assert "    1+ 000000 08600003   ldi COUNT,r0" in (tmp_path / "src/main.lst").read_text()


def test_one_step_link(run_tool, tmp_path):
    src = write(tmp_path, "prog.asm", PROGRAM)
    exe = tmp_path / "prog.out"
    p = c30as(run_tool, "-o", exe, "-e", "start", src)
    assert p.returncode == 0, p.stderr
    h = coff_header(exe)
    assert h["flags"] & 0x0002                 # F_EXEC
    assert h["opthdr"] == 28
    obj = tmp_path / "forced.out"
    assert c30as(run_tool, "-c", "-o", obj, src).returncode == 0
    assert coff_header(obj)["flags"] & 0x0002 == 0
    assert c30as(run_tool, "--link", src).returncode == 0
    assert coff_header(tmp_path / "prog.out")["flags"] & 0x0002


def test_link_errors_exit_1(run_tool, tmp_path):
    src = write(tmp_path, "ext.asm", " .ref missing\n call missing\n")
    p = c30as(run_tool, "-o", tmp_path / "ext.out", src)
    assert p.returncode == 1
    assert "undefined symbol 'missing'" in p.stderr


@pytest.mark.parametrize("args", [[], ["--mrev", "x", "a.asm"], ["--bogus", "a.asm"]])
def test_bad_usage_exit_2(run_tool, args):
    assert c30as(run_tool, *args).returncode == 2


def test_unreadable_input_is_a_usage_error(run_tool, tmp_path):
    # exit 2 as c30cc, c30ld and c30run (it was 1, an assembly error); a
    # directory is named as one (it opens as a stream and then fails to read)
    p = c30as(run_tool, tmp_path / "nope.asm")
    assert p.returncode == 2
    assert p.stderr == f"c30as: error: {tmp_path / 'nope.asm'}: no such file\n"
    p = c30as(run_tool, tmp_path)
    assert p.returncode == 2
    assert p.stderr == f"c30as: error: {tmp_path}: is a directory\n"
