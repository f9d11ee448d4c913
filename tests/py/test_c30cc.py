"""c30cc's command line as a user types it."""
import re

import pytest


def test_include_and_define_options_take_one_value_anywhere(run_tool, tmp_path):
    inc = tmp_path / "inc"
    inc.mkdir()
    (inc / "k.h").write_text("#define K 3\n")
    src = tmp_path / "t.c"
    src.write_text("#include \"k.h\"\nint main(void) { return K + V - 5; }\n")
    for args in (["-I", inc, src], [f"-I{inc}", src], ["-DV=2", "-I", inc, src],
                 ["-D", "V=2", f"-I{inc}", "-I", tmp_path, src], [src, "-I", inc]):
        if not any(str(a).startswith("-D") for a in args):
            args = ["-DV=2", *args]
        r = run_tool("c30cc", "-S", "-o", tmp_path / "t.asm", *args)
        assert r.returncode == 0, (args, r.stderr)
        assert "_main:" in (tmp_path / "t.asm").read_text()


def test_missing_file_is_a_usage_error(run_tool):
    r = run_tool("c30cc", "-I", "/tmp")
    assert r.returncode == 2
    assert "FILES is required" in r.stderr


def test_an_unreadable_input_is_a_usage_error_and_dash_is_stdout(run_tool, tmp_path):
    # As c30ld and c30run: a file that cannot be read is exit 2, whatever its kind
    # (an .asm that did not exist used to assemble as an empty file).
    for name in ("nosuch.c", "nosuch.asm", "nosuch.obj"):
        r = run_tool("c30cc", tmp_path / name, "-o", tmp_path / "a.out")
        assert r.returncode == 2 and f"c30cc: error: {tmp_path / name}: no such file" in r.stderr, name
    (tmp_path / "both.c").write_text("int main(void) { return 0; }\n")
    r = run_tool("c30cc", "-S", "-c", tmp_path / "both.c")  # the usage line says [-S | -c]; -S used to win
    assert r.returncode == 2 and "-S excludes -c" in r.stderr
    (tmp_path / "dir.c").mkdir()
    r = run_tool("c30cc", tmp_path / "dir.c", "-o", tmp_path / "a.out")
    assert r.returncode == 2 and f"c30cc: error: {tmp_path / 'dir.c'}: is a directory" in r.stderr
    src = tmp_path / "ok.c"
    src.write_text("int main(void) { return 3; }\n")
    r = run_tool("c30cc", "-S", src, "-o", "-", cwd=tmp_path)
    assert r.returncode == 0 and "_main:" in r.stdout
    assert not (tmp_path / "-").exists()


def test_link_errors_name_the_c_function(run_tool, tmp_path):
    # The linker's "undefined symbol '_g'" in the C programmer's terms.
    src = tmp_path / "u.c"
    src.write_text("int g(int);\nint main(void) { return g(1); }\n")
    r = run_tool("c30cc", src, "-o", tmp_path / "u.out")
    assert r.returncode == 1
    assert ("undefined reference to 'g': no function or variable of that name is defined in any file of the "
            "program (assembler symbol '_g', referenced at section '.text' offset 0x") in r.stderr
    nomain = tmp_path / "nomain.c"
    nomain.write_text("int f(void) { return 1; }\n")
    r = run_tool("c30cc", nomain, "-o", tmp_path / "n.out")
    assert r.returncode == 1 and "crt0.asm: error: the program has no function 'main' (the start-up code calls it)" in r.stderr


def test_an_address_in_data_of_a_function_in_another_file_links_without_warnings(run_tool, tmp_path):
    # The initializer's symbol was not declared .ref: the assembler warned about line 17 of
    # the generated assembly as if it were a line of the C file (found by a review).
    (tmp_path / "a.c").write_text("int f(void);\nint (*fp)(void) = f;\nint main(void) { return fp(); }\n")
    (tmp_path / "b.c").write_text("int f(void) { return 0; }\n")
    r = run_tool("c30cc", "-O1", tmp_path / "a.c", tmp_path / "b.c", "-o", tmp_path / "ab.out")
    assert r.returncode == 0 and r.stderr == "", r.stderr
    r = run_tool("c30cc", "-O1", tmp_path / "a.c", "-o", tmp_path / "a.out")  # f nowhere: the link error alone
    assert r.returncode == 1 and "warning" not in r.stderr and "undefined reference to 'f'" in r.stderr, r.stderr


def test_a_define_without_a_macro_name_is_a_usage_error(run_tool, tmp_path):
    # cpp's "<command-line>: error: macro names must be identifiers" was a compile error (exit 1).
    src = tmp_path / "x.c"
    src.write_text("int main(void) { return 0; }\n")
    for bad in ("=5", "", "1X=2", "A-B"):
        r = run_tool("c30cc", f"-D{bad}" if bad else "-D", *([] if bad else [""]), src, "-o", tmp_path / "x.out")
        assert r.returncode == 2, (bad, r.stderr)
        assert f"c30cc: error: -D '{bad}': expected a macro name (-D NAME or -D NAME=VALUE)" in r.stderr
        assert "<command-line>" not in r.stderr
    for good in ("N", "N=5", "F(x)=x", "_n1="):
        r = run_tool("c30cc", "-S", f"-D{good}", src, "-o", tmp_path / "x.asm")
        assert r.returncode == 0, (good, r.stderr)


def test_a_preprocessor_error_is_one_line_of_ours(run_tool, tmp_path):
    # Was "<input>: error: pp2.c:1: error: unterminated #if".
    src = tmp_path / "pp2.c"
    src.write_text("int x;\n  #if 1\nint y;\n")
    r = run_tool("c30cc", "-S", src, "-o", tmp_path / "pp2.asm")
    assert r.returncode == 1
    assert r.stderr == f"{src}:2:3: error: unterminated #if\n      #if 1\n      ^\n"


def test_errors_in_generated_assembly_point_at_the_c_line(run_tool, tmp_path):
    # an __asm line the assembler refused was reported at the generated .asm's line under the .c name
    src = tmp_path / "inl.c"
    src.write_text("int x;\nvoid f(void) {\n  x = 1;\n  __asm(\"\\tFROB R0\");\n}\n")
    for mode in ("-c", None):
        args = [mode] if mode else []
        r = run_tool("c30cc", *args, src, "-o", tmp_path / ("inl.obj" if mode else "inl.out"))
        assert r.returncode == 1
        assert f"{src}:4: error: unknown instruction 'FROB' (in the assembly generated for this line: " in r.stderr, r.stderr
        assert '__asm("\\tFROB R0");' in r.stderr  # the C line is quoted
    r = run_tool("c30cc", "-c", "--no-source-comments", src, "-o", tmp_path / "inl.obj")
    assert r.returncode == 1 and f"{src}.asm:" in r.stderr  # no comment to map by: the generated file's own line


# A command file can break what compiled code assumes without the linker seeing it:
# the vector table must be at 0, and .data, .bss and the constant pool in DP's one page.
@pytest.mark.parametrize("sections, said", [
    (".vectors > VECS\n  .text > EXT\n  .data > RAM0\n  .bss > EXT\n  .stack > RAM1",
     r"small model: \.bss \(0x[0-9A-F]{6}-0x[0-9A-F]{6}\) is not all in the 64K-word page 0x800000-0x80FFFF of \.data"),
    (".text > EXT\n  .data > RAM0\n  .bss > RAM1\n  .stack > RAM1",
     r"\.vectors is at 0x[0-9A-F]{6}, not 0: the C30 takes its reset and interrupt vectors from words 0-63"),
])
def test_a_command_file_that_breaks_the_c_placement_is_a_link_error(run_tool, tmp_path, sections, said):
    cmd = tmp_path / "map.cmd"
    cmd.write_text("MEMORY {\n  VECS: origin = 0, length = 0x40\n  EXT: origin = 0x40, length = 0x4000\n"
                   "  RAM0: origin = 0x809800, length = 0x400\n  RAM1: origin = 0x809C00, length = 0x400\n}\n"
                   "SECTIONS {\n  " + sections + "\n}\n")
    src = tmp_path / "m.c"
    src.write_text("int g; int h = 5;\nint main(void) { g = h + 1; return g; }\n")
    p = run_tool("c30cc", "-T", cmd, src, "-o", tmp_path / "m.out")
    assert p.returncode == 1
    assert re.search(re.escape(str(cmd)) + ": error: " + said, p.stderr), p.stderr
    assert not (tmp_path / "m.out").exists()
