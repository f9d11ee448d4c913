"""c30float as a user runs it: output formats, exit codes, bad input."""
import re

import pytest

RESULT_RE = re.compile(
    r"^result=(?P<r>[0-9a-f]{2}:[0-9a-f]{8}|0x[0-9a-f]{8}) \((?P<dec>[^)]+)\) "
    r"N=(?P<N>[01]) Z=(?P<Z>[01]) V=(?P<V>[01]) UF=(?P<UF>[01])(?: C=(?P<C>[01]))?$")


def c30float(run_tool, *args, stdin=None):
    return run_tool("c30float", *args, stdin=stdin)


def test_help_lists_subcommands(run_tool):
    p = c30float(run_tool, "--help")
    assert p.returncode == 0
    for word in ("encode", "decode", "eval"):
        assert word in p.stdout
    p = c30float(run_tool, "eval", "--help")
    assert p.returncode == 0
    assert "OP src dst" in p.stdout


@pytest.mark.parametrize("fmt,value,word", [
    ("--single", "1.0", "0x00000000"), ("--single", "-1.0", "0xff800000"),
    ("--single", "0.1", "0xfc4ccccd"), ("--single", "0", "0x80000000"),
    ("--short", "0.1", "0xc4cd"), ("--short", "-0.5", "0xe800"),
    ("--extended", "0.1", "fc:4ccccccd"), ("--extended", "3.141592653589793", "01:490fdaa2"),
])
def test_encode_worked_values(run_tool, fmt, value, word):
    p = c30float(run_tool, "encode", fmt, value)
    assert p.returncode == 0, p.stderr
    assert p.stdout == word + "\n"


def test_encode_default_is_single_one_word_per_value(run_tool):
    p = c30float(run_tool, "encode", "1", "2", "-4")
    assert p.stdout.split() == ["0x00000000", "0x01000000", "0x01800000"]


def test_encode_saturation_warns_but_succeeds(run_tool):
    p = c30float(run_tool, "encode", "1e39")
    assert p.returncode == 0
    assert p.stdout == "0x7f7fffff\n"
    assert "saturated" in p.stderr


@pytest.mark.parametrize("fmt,most_positive,most_negative,zero", [
    ("--single", "0x7f7fffff", "0x7f800000", "0x80000000"),
    ("--short", "0x77ff", "0x7800", "0x8000"),
    ("--extended", "7f:7fffffff", "7f:80000000", "80:00000000"),
])
def test_encode_non_finite_and_overflow_as_documented(run_tool, fmt, most_positive, most_negative, zero):
    # docs/tools.md encode, fidelity.md F4: +-inf and overflow saturate keeping the sign,
    # NaN becomes zero; each with a warning on stderr, exit 0.
    name = fmt[2:]
    p = c30float(run_tool, "encode", fmt, "--", "inf", "-inf", "1e39", "-1e39", "nan", "NaN", "-Infinity")
    assert p.returncode == 0, p.stderr
    assert p.stdout.split() == [most_positive, most_negative, most_positive, most_negative, zero, zero,
                                most_negative]
    warnings = p.stderr.splitlines()
    assert warnings == [
        f"c30float: warning: inf saturated to the most positive {name} value",
        f"c30float: warning: -inf saturated to the most negative {name} value",
        f"c30float: warning: 1e39 saturated to the most positive {name} value",
        f"c30float: warning: -1e39 saturated to the most negative {name} value",
        "c30float: warning: nan is NaN; encoded as 0",
        "c30float: warning: NaN is NaN; encoded as 0",
        f"c30float: warning: -Infinity saturated to the most negative {name} value",
    ]


def test_encode_underflow_warns_for_either_sign(run_tool):
    p = c30float(run_tool, "encode", "--", "1e-40", "-1e-40")
    assert p.returncode == 0
    assert p.stdout.split() == ["0x80000000", "0x80000000"]
    assert p.stderr.splitlines() == [
        "c30float: warning: 1e-40 is nearer 0 than any non-zero single value; encoded as 0",
        "c30float: warning: -1e-40 is nearer 0 than any non-zero single value; encoded as 0"]


def test_encode_in_range_values_print_no_warning(run_tool):
    p = c30float(run_tool, "encode", "--", "3.4e38", "-3.4e38", "-256", "0")
    assert p.returncode == 0 and p.stderr == ""


def test_decode_shortest_and_exact(run_tool):
    p = c30float(run_tool, "decode", "0xFC4CCCCD", "0x81000000", "80000000")
    # 2^-127, the least positive single: every value from 2^-128 up encodes to it
    assert p.stdout.split() == ["0.1", "5.877e-39", "0"]
    p = c30float(run_tool, "decode", "--exact", "0xFC4CCCCD")
    assert p.stdout == "0.100000001490116119384765625\n"
    # Shortest for the short format: 255.94 reads back as 0x77ff; --exact gives every digit.
    assert c30float(run_tool, "decode", "--short", "0x77ff").stdout == "255.94\n"
    assert c30float(run_tool, "decode", "--short", "--exact", "0x77ff").stdout == "255.9375\n"


def test_decode_roundtrips_through_encode(run_tool):
    words = ["0xfc4ccccd", "0x01490fdb", "0x7f7fffff", "0x81ffffff", "0x00ffffff"]
    dec = c30float(run_tool, "decode", *words).stdout.split()
    enc = c30float(run_tool, "encode", *dec).stdout.split()
    assert enc == words


@pytest.mark.parametrize("args,result,flags", [
    (["ADDF", "1.0", "2.0"], "01:40000000", dict(N="0", Z="0", V="0", UF="0")),
    (["SUBF", "1.0", "3.0"], "01:00000000", dict(N="0", Z="0")),     # 3.0 - 1.0
    (["SUBF", "1.0", "1.0"], "80:00000000", dict(Z="1", UF="0")),    # exact zero is not underflow
    (["MPYF", "0.1", "10"], "00:00000020", dict(N="0")),
    (["NORM", "00:00001001"], "ed:00080000", dict(N="0", Z="0")),
    (["RND", "07:33c16eef"], "07:33c16f00", dict(V="0")),
    (["FLOAT", "-3"], "01:c0000000", dict(N="1")),
    (["FIX", "-1.5"], "0xfffffffe", dict(N="1")),
    (["STF", "01:490fdaa2"], "0x01490fda", dict()),
    (["ADDI", "0x7fffffff", "1"], "0x80000000", dict(V="1", N="0", C="0")),
    (["ASH", "-1", "0x80000000"], "0xc0000000", dict(N="1", C="0")),
    (["SUBI", "1", "0"], "0xffffffff", dict(N="1", C="1")),           # 0 - 1 borrows
])
def test_eval_result_lines(run_tool, args, result, flags):
    p = c30float(run_tool, "eval", *args)
    assert p.returncode == 0, p.stderr
    m = RESULT_RE.match(p.stdout.rstrip("\n"))
    assert m, p.stdout
    assert m["r"] == result
    for k, v in flags.items():
        assert m[k] == v, (k, p.stdout)


def test_eval_decimal_operands_are_encoded_as_encode_does(run_tool):
    # docs/tools.md eval: out-of-range decimals saturate with encode's warning and the
    # operation runs on the saturated single (7f:7fffff00), as on 0x7f7fffff.
    for big, word in (("1e39", "0x7f7fffff"), ("inf", "0x7f7fffff"), ("-1e39", "0x7f800000")):
        p = c30float(run_tool, "eval", "ADDF", big, "1")
        assert p.returncode == 0, p.stderr
        assert p.stdout == c30float(run_tool, "eval", "ADDF", word, "1").stdout
        assert p.stderr == c30float(run_tool, "encode", "--", big).stderr
        assert "saturated to the most" in p.stderr
    p = c30float(run_tool, "eval", "MPYF", "nan", "2")
    assert p.returncode == 0
    assert p.stdout.startswith("result=80:00000000 ")
    assert p.stderr == "c30float: warning: nan is NaN; encoded as 0\n"
    p = c30float(run_tool, "eval", "ADDF", "1e-40", "1")
    assert p.returncode == 0 and p.stdout.startswith("result=00:00000000 ") and "nearer 0" in p.stderr


def test_eval_stdin_warnings_name_their_line_and_keep_stdout_aligned(run_tool):
    p = c30float(run_tool, "eval", "-", stdin="ADDF 1 2\nADDF -1e39 1\nCMPF nan 0\n")
    assert p.returncode == 0
    lines = p.stdout.splitlines()
    assert len(lines) == 3
    assert lines[1] == c30float(run_tool, "eval", "ADDF", "0x7f800000", "1").stdout.rstrip("\n")
    assert lines[2] == "N=0 Z=1 V=0 UF=0"
    assert p.stderr.splitlines() == [
        "c30float: warning: line 2: -1e39 saturated to the most negative single value",
        "c30float: warning: line 3: nan is NaN; encoded as 0"]


def test_eval_integer_ops_print_carry_float_ops_do_not(run_tool):
    assert " C=" in c30float(run_tool, "eval", "ADDI", "1", "2").stdout
    assert " C=" not in c30float(run_tool, "eval", "ADDF", "1", "2").stdout


def test_eval_compares_print_only_flags(run_tool):
    assert c30float(run_tool, "eval", "CMPF", "1.0", "1.0").stdout == "N=0 Z=1 V=0 UF=0\n"
    # CMPI 1, R0 with R0 = 0x80000000: N from the infinitely precise result.
    assert c30float(run_tool, "eval", "CMPI", "1", "0x80000000").stdout == "N=1 Z=0 V=1 UF=0 C=0\n"


def test_eval_initial_status(run_tool):
    # OVM (0x80) saturates; C (0x01) feeds ADDC.
    assert c30float(run_tool, "eval", "--st", "0x80", "ADDI", "1", "0x7fffffff").stdout.startswith(
        "result=0x7fffffff")
    assert c30float(run_tool, "eval", "--st", "0x1", "ADDC", "2", "3").stdout.startswith("result=0x00000006")


def test_eval_stdin_keeps_going_after_errors(run_tool):
    p = c30float(run_tool, "eval", "-", stdin="ADDF 1 2\nFOO 1\nMPYF 0.1 10\nADDF 1\n\n")
    lines = p.stdout.splitlines()
    assert p.returncode == 2
    assert len(lines) == 5
    assert lines[0].startswith("result=01:40000000")
    assert lines[1] == "error: unknown operation 'FOO'"
    assert lines[2].startswith("result=00:00000020")
    assert lines[3].startswith("error: ADDF takes 2 operands")
    assert lines[4].startswith("error: missing operation")


def test_eval_stdin_all_good_exits_zero(run_tool):
    p = c30float(run_tool, "eval", "-", stdin="addf 1 2\nnegi 5\n")
    assert p.returncode == 0
    assert len(p.stdout.splitlines()) == 2


@pytest.mark.parametrize("args,needle", [
    (["eval", "ADDF", "x", "1"], "'x'"),
    (["eval", "ADDF", "0x123456789", "1"], "'0x123456789'"),
    (["eval", "ADDF", "1"], "takes 2 operands"),
    (["eval", "FROB", "1", "2"], "'FROB'"),
    (["eval", "ADDI", "1.5", "2"], "'1.5'"),
    (["eval", "ADDI", "4294967296", "2"], "'4294967296'"),
    (["eval", "ADDF", "0x1p3", "1"], "'0x1p3'"),
    (["eval", "ADDI", "inf", "1"], "'inf'"),
    (["eval", "ADDF", "0g:00000000", "1"], "'0g:00000000'"),
    (["decode", "--short", "0x12345"], "'0x12345'"),
    (["decode", "0x123456789"], "'0x123456789'"),
    (["decode", "--extended", "0x3f800000"], "'0x3f800000'"),
    (["encode", "abc"], "'abc'"),
    (["encode", "0x1p3"], "'0x1p3'"),
    (["encode", "nan(1)"], "'nan(1)'"),
    (["eval", "--st", "zz", "ADDI", "1", "2"], "'zz'"),
    ([], "subcommand"),
    (["frobnicate"], "frobnicate"),
])
def test_bad_input_is_one_line_error_exit_2(run_tool, args, needle):
    p = c30float(run_tool, *args)
    assert p.returncode == 2, (p.stdout, p.stderr)
    err = p.stderr.strip().splitlines()
    assert len(err) == 1, p.stderr
    assert needle in err[0]
    assert err[0].startswith("c30float: error:")


def test_the_separator_may_follow_a_first_value(run_tool):
    # `--` after a first operand ended up as an operand itself ("ADDF takes 2 operands, got 3").
    p = c30float(run_tool, "eval", "ADDF", "1.0", "--", "-inf")
    assert p.returncode == 0 and p.stdout.startswith("result=7f:80000000"), p.stdout + p.stderr
    p = c30float(run_tool, "eval", "FIX", "--", "-2.75")
    assert p.returncode == 0 and p.stdout.startswith("result=0xfffffffd"), p.stdout + p.stderr
    p = c30float(run_tool, "encode", "1.0", "--", "-inf")
    assert p.returncode == 0 and p.stdout.split() == ["0x00000000", "0x7f800000"], p.stdout + p.stderr
