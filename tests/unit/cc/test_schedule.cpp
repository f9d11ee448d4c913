// -O2 post-pass over the assembly (firmware/cc/schedule.cpp): list scheduling
// against register conflicts, parallel load/store pairs, delayed branches.
// The rules are checked on small line lists; compiled programs check that the
// passes fire on real code and that the results stay right.
#include "cc_test.hpp"
#include "cc/ir.hpp"

using namespace c30::cc::test;

namespace {


std::string run(std::vector<std::string> lines) {
  c30::cc::schedule(lines);
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

const char* const kDivLoop =
    "float num[6], den[6], quo[6];\n"
    "void divloop(void) { int i; for (i = 0; i < 6; i++) quo[i] = num[i] / den[i]; }\n"
    "int main(void) { int i; for (i = 0; i < 6; i++) { num[i] = (float)(7 * i + 1); den[i] = 0.75f * (float)(i + 3); }\n"
    "  divloop(); i = 0; while (i < 6) { if (quo[i] != num[i] / den[i]) return 1 + i; i++; } return 0; }\n";

}  // namespace

TEST_CASE("schedule: independent instructions before a branch fill its delay slots", "[opt][schedule][delayed]") {
  // one independent instruction: BLTD, it, two NOPs (4 cycles instead of 1 + 4)
  CHECK(run({"\tLDI\t1,R2", "\tCMPI\t4,R3", "\tBLT\tL5"}) == "\tCMPI\t4,R3\n\tBLTD\tL5\n\tLDI\t1,R2\n\tNOP\n\tNOP\n");
  // up to three, in their order
  CHECK(run({"\tLDI\t1,R2", "\tSTF\tR4,*AR2++", "\tLDI\t7,R5", "\tLDI\t8,R6", "\tB\tL5"}) ==
        "\tLDI\t1,R2\n\tBD\tL5\n\tSTF\tR4,*AR2++\n\tLDI\t7,R5\n\tLDI\t8,R6\n");
  // the compare's operand, the flags the branch reads: nothing to move, the standard branch stays
  CHECK(run({"\tADDI\t1,R3", "\tCMPI\t4,R3", "\tBLT\tL5"}) == "\tADDI\t1,R3\n\tCMPI\t4,R3\n\tBLT\tL5\n");
  CHECK(run({"\tLDI\t1,R2", "\tBLT\tL5"}) == "\tLDI\t1,R2\n\tBLT\tL5\n");
  // a conditional load keeps the compare it reads (and it stays behind it)
  CHECK(!has(run({"\tCMPI\t0,R3", "\tLDILT\t1,R2", "\tCMPI\t4,R4", "\tBLT\tL5"}), "BLTD"));
  // no call before (a barrier), and nothing inside a RPTB block (RE may not be in the slots)
  CHECK(run({"\tCALL\t_f", "\tBLT\tL5"}) == "\tCALL\t_f\n\tBLT\tL5\n");
  CHECK(!has(run({"\tLDI\t3,RC", "\tRPTB\tL9", "\tLDI\t1,R2", "\tCMPI\t4,R3", "\tBLT\tL5", "\tADDI\t1,R2", "L9:", "\tADDI\t1,R3",
                  "L5:", "\tRETS"}),
             "BLTD"));
}

TEST_CASE("schedule: DB takes its slots like a branch, never its own AR's users", "[opt][schedule][delayed][dbcond]") {
  // DB reads no flags: a compare may go into its slots, the stores after it
  CHECK(run({"\tSTF\tR2,*AR1++", "\tCMPI\t4,R3", "\tDB\tAR4,L5"}) ==
        "\tDBD\tAR4,L5\n\tSTF\tR2,*AR1++\n\tCMPI\t4,R3\n\tNOP\n");
  // an instruction reading or stepping the counter's AR stays before the decrement
  CHECK(run({"\tLDI\t*AR4,R2", "\tDB\tAR4,L5"}) == "\tLDI\t*AR4,R2\n\tDB\tAR4,L5\n");
  CHECK(run({"\tLDI\t*AR4++,R2", "\tDB\tAR4,L5"}) == "\tLDI\t*AR4++,R2\n\tDB\tAR4,L5\n");
  CHECK(run({"\tLDI\tAR4,R2", "\tDB\tAR4,L5"}) == "\tLDI\tAR4,R2\n\tDB\tAR4,L5\n");
}

TEST_CASE("schedule: an address register is written well before it addresses memory", "[opt][schedule]") {
  // LDI @LC0,AR1 then *AR1 stalls 2 cycles: the independent LDF goes between
  CHECK(run({"\tLDI\t@LC0,AR1", "\tLDF\t*AR1,R3", "\tLDF\t0.0,R2", "\tRETS"}) ==
        "\tLDI\t@LC0,AR1\n\tLDF\t0.0,R2\n\tLDF\t*AR1,R3\n\tRETS\n");
  // every instruction needs the one before: the order stays
  CHECK(run({"\tLDI\t@LC0,AR1", "\tLDF\t*AR1,R3", "\tADDF\tR3,R2", "\tRETS"}) ==
        "\tLDI\t@LC0,AR1\n\tLDF\t*AR1,R3\n\tADDF\tR3,R2\n\tRETS\n");
  // a store and a load of memory keep their order
  CHECK(run({"\tLDI\t@LC0,AR1", "\tSTF\tR2,@_x", "\tLDF\t*AR1,R3", "\tRETS"}) ==
        "\tLDI\t@LC0,AR1\n\tSTF\tR2,@_x\n\tLDF\t*AR1,R3\n\tRETS\n");
  // in the compiled mat-vec the row's pointer load comes first, then the zeroing of the sum
  const char* src =
      "float m[4][4], v[4], mv[4];\n"
      "void matvec(void) { int i, j; for (i = 0; i < 4; i++) { float s = 0.0f; for (j = 0; j < 4; j++) s += m[i][j] * v[j]; mv[i] = s; } }\n"
      "int main(void) { int i, j; for (i = 0; i < 4; i++) { v[i] = (float)(i + 1); for (j = 0; j < 4; j++) m[i][j] = (float)(i - j); }\n"
      "  matvec(); return (mv[0] == -20.0f && mv[1] == -10.0f && mv[2] == 0.0f && mv[3] == 10.0f) ? 0 : 1; }\n";
  const std::string f = function_text(assembly_of(src, 2), "_matvec");
  INFO(f);
  CHECK((has(f, ",AR4\n\tLDF\t0.0,R") || has(f, ",AR5\n\tLDF\t0.0,R")));
  check_runs(src);
}

TEST_CASE("schedule: adjacent loads (or a load then a store) in parallel form", "[opt][schedule][parallel]") {
  CHECK(run({"\tLDF\t*AR4++,R0", "\tLDF\t*AR5++,R1", "\tCALL\t__divf"}) ==
        "\tLDF\t*AR4++,R0\n||\tLDF\t*AR5++,R1\n\tCALL\t__divf\n");
  CHECK(has(run({"\tLDI\t*AR1,R2", "\tSTI\tR3,*-AR2(1)", "\tRETS"}), "\tLDI\t*AR1,R2\n||\tSTI\tR3,*-AR2(1)\n"));
  // not: the same AR stepped, a displacement above 1, a store first (same address?),
  // the loaded register stored, an AR destination, flags read next (LDF||LDF sets none)
  CHECK(!has(run({"\tLDF\t*AR4++,R0", "\tLDF\t*AR4,R1", "\tRETS"}), "||"));
  CHECK(!has(run({"\tLDF\t*+AR1(2),R0", "\tLDF\t*AR2,R1", "\tRETS"}), "||"));
  CHECK(!has(run({"\tSTF\tR0,*AR1", "\tLDF\t*AR2,R1", "\tRETS"}), "||"));
  CHECK(!has(run({"\tSTF\tR0,*AR1", "\tSTF\tR1,*AR2", "\tRETS"}), "||"));
  CHECK(!has(run({"\tSTI\tR0,*AR1", "\tSTI\tR1,*AR1", "\tRETS"}), "||"));
  // a store first where the words surely differ: the same AR, offsets 0 and 1
  CHECK(has(run({"\tSTF\tR0,*AR1", "\tSTF\tR1,*+AR1(1)", "\tRETS"}), "\tSTF\tR0,*AR1\n||\tSTF\tR1,*+AR1(1)\n"));
  CHECK(has(run({"\tSTI\tR0,*-AR1(1)", "\tLDI\t*AR1,R1", "\tRETS"}), "\tLDI\t*AR1,R1\n||\tSTI\tR0,*-AR1(1)\n"));
  CHECK(!has(run({"\tLDF\t*AR1,R0", "\tSTF\tR0,*AR2", "\tRETS"}), "||"));
  CHECK(!has(run({"\tLDI\t*AR1,AR4", "\tLDI\t*AR2,R1", "\tRETS"}), "||"));
  CHECK(!has(run({"\tLDF\t*AR1,R0", "\tLDF\t*AR2,R1", "\tBLT\tL3"}), "||"));
  // compiled: the division loop reads both operands in one instruction, the branch is delayed
  const std::string f = function_text(assembly_of(kDivLoop, 2), "_divloop");
  INFO(f);
  CHECK(has(f, "\n||\tLDF\t*AR"));
  CHECK(has(f, "\tCALL\t__divf\n\tDBD\tAR"));  // the counted loop's DB, delayed
  CHECK(!has(f, "CMPI"));
  check_runs(kDivLoop);
}

TEST_CASE("schedule: a straight run of thousands of instructions is scheduled in windows, and stays right", "[opt][schedule]") {
  // 2000 stores in one block took 30 s at -O2 (the ready test rescanned the
  // whole dependence matrix each step); runs now go in 256-instruction
  // windows. The program computes a chain through memory whose value the
  // host works out with the same wrapping arithmetic.
  std::string body;
  uint32_t v[61] = {};
  for (int i = 0; i < 61; ++i) v[i] = static_cast<uint32_t>(i * 3 + 1);
  for (int i = 0; i < 1200; ++i) {
    const int a = (i * 7) % 61, b = (i * 3 + 5) % 61, c = (i * 11 + 2) % 61;
    body += "  v[" + std::to_string(a) + "] = v[" + std::to_string(b) + "] + (v[" + std::to_string(c) + "] ^ " +
            std::to_string(i) + ");\n";
    v[a] = v[b] + (v[c] ^ static_cast<uint32_t>(i));
  }
  uint32_t sum = 0;
  for (uint32_t x : v) sum += x;
  std::string init;
  for (int i = 0; i < 61; ++i) init += "  v[" + std::to_string(i) + "] = " + std::to_string(i * 3 + 1) + ";\n";
  const std::string src = "unsigned v[61];\nvoid chain(void) {\n" + body +
                          "}\nint main(void) {\n  unsigned s = 0; int i;\n" + init +
                          "  chain();\n  for (i = 0; i < 61; i++) s += v[i];\n  return s == " + std::to_string(sum) +
                          "u ? 0 : 1;\n}\n";
  const std::string f = function_text(assembly_of(src, 2), "_chain");
  CHECK(count(f, "\n") > 2400);  // one block, much longer than a window
  check_runs(src);
}
