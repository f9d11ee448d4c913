"""c30dis on COFF files: labels belong to their own section."""


def test_object_labels_stay_in_their_section(run_tool, tmp_path):
    # In an object every section starts at 0: .data's labels must not appear in .text.
    (tmp_path / "o.asm").write_text("        .text\nstart:  ldi   @val, r0\n        br    start\n"
                                    "        .data\nval:    .word 5\nres:    .word 0\n")
    assert run_tool("c30as", "-o", tmp_path / "o.obj", tmp_path / "o.asm").returncode == 0
    out = run_tool("c30dis", tmp_path / "o.obj").stdout.splitlines()
    text, data = out.index("; section .text at 0x000000, 2 words"), out.index("; section .data at 0x000000, 2 words")
    # (the relocated fields name their targets, val in .data, not a .text label)
    assert out[text + 1:data] == ["start:", "000000  08200000  LDI @0x0000,R0  ; relocated: val",
                                  "000001  60000000  BR 0x000000  ; relocated: start"]
    assert out[data + 1:] == ["val:", "000000  00000005  ABSF R5,R0", "res:", "000001  00000000  ABSF R0,R0"]
