// -O2 nested and branching loops (firmware/cc/loops.cpp): each case checks the
// emitted assembly and the program's result on the emulator; the reference
// results come from while loops, which these passes leave alone, computing the
// same operations in the same order (so the floats agree to the bit).
#include "cc_test.hpp"

using namespace c30::cc::test;

namespace {

// mv = m v with rows of W floats, the inner loop over the first N of them.
std::string matvec(int w, int n) {
  const std::string W = std::to_string(w), N = std::to_string(n);
  return "float m[4][" + W + "], v[" + W + "], mv[4], ref[4];\n"
         "void matvec(void) { int i, j; for (i = 0; i < 4; i++) { float s = 0.0f;\n"
         "  for (j = 0; j < " + N + "; j++) s += m[i][j] * v[j]; mv[i] = s; } }\n"
         "int main(void) { int i, j;\n"
         "  for (i = 0; i < 4; i++) for (j = 0; j < " + W + "; j++) m[i][j] = 1.0f / (float)(3 * i + j + 1);\n"
         "  for (j = 0; j < " + W + "; j++) v[j] = 0.3f * (float)(j - 2);\n"
         "  i = 0; while (i < 4) { float s = 0.0f; j = 0; while (j < " + N + ") { s += m[i][j] * v[j]; j++; } ref[i] = s; i++; }\n"
         "  matvec();\n"
         "  for (i = 0; i < 4; i++) if (mv[i] != ref[i]) return 1 + i;\n"
         "  return 0; }\n";
}

}  // namespace

TEST_CASE("loops: m[i][j] in nested loops runs one row pointer through the matrix, the MAC fused", "[opt][loops]") {
  const std::string src = matvec(4, 4);
  const std::string f = function_text(assembly_of(src, 2), "_matvec");
  INFO(f);
  // no row address per element or per row: no shift, no add of an index
  CHECK_FALSE(has(f, "LSH"));
  CHECK_FALSE(has(f, "ADDI3"));
  CHECK_FALSE(has(f, "ADDI\t4,"));
  // 4 products: MPYF3, then 3 fused steps written out (cheaper than RPTS's 4-cycle set-up)
  CHECK(count(f, "||\tADDF3\tR0,") == 3);
  CHECK_FALSE(has(f, "RPT"));
  CHECK(has(f, "*AR"));
  // the result store steps its pointer; the start test on i = 0 is gone
  CHECK(has(f, "STF\tR"));
  CHECK(count(f, "++") >= 8);
  CHECK_FALSE(has(f, "BGE"));
  check_runs(src);
}

TEST_CASE("loops: an inner loop that does not cover the row keeps a per-row pointer", "[opt][loops]") {
  // rows of 5, 3 used: the inner loop advances 3, the row 5: the pointers must not merge
  const std::string src = matvec(5, 3);
  const std::string f = function_text(assembly_of(src, 2), "_matvec");
  INFO(f);
  CHECK(count(f, "||\tADDF3\tR0,") == 2);
  CHECK(has(f, "ADDI\t5,"));  // the row pointer steps by a row
  check_runs(src);
  // a longer inner loop stays under RPTS
  const std::string big = matvec(16, 16);
  CHECK(has(function_text(assembly_of(big, 2), "_matvec"), "RPTS\t14"));
  check_runs(big);
}

TEST_CASE("loops: a loop that calls keeps its element pointers in registers, post-incremented", "[opt][loops]") {
  const char* src =
      "float num[6], den[6], quo[6];\n"
      "void divloop(void) { int i; for (i = 0; i < 6; i++) quo[i] = num[i] / den[i]; }\n"
      "int main(void) { int i; for (i = 0; i < 6; i++) { num[i] = (float)(7 * i + 1); den[i] = 0.75f * (float)(i + 3); }\n"
      "  divloop(); i = 0; while (i < 6) { if (quo[i] != num[i] / den[i]) return 1 + i; i++; } return 0; }\n";
  const std::string f = function_text(assembly_of(src, 2), "_divloop");
  INFO(f);
  CHECK_FALSE(has(f, "ADDI3"));
  CHECK(count(f, "++,R") == 2);  // LDF *ARn++,R0 and LDF *ARm++,R1 straight into the helper's registers
  CHECK(has(f, "++\n"));         // STF R,*ARk++
  check_runs(src);
}

TEST_CASE("loops: outer loops with a branch or an irregular counter are left as they were", "[opt][loops]") {
  const char* src =
      "int a[4][4], out[4];\n"
      "int main(void) { int i, j, k;\n"
      "  for (i = 0; i < 4; i++) for (j = 0; j < 4; j++) a[i][j] = i * 10 + j;\n"
      // a branch in the outer body: only some passes store
      "  for (i = 0; i < 4; i++) { int s = 0; for (j = 0; j < 4; j++) s += a[i][j]; if (i != 2) out[i] = s; }\n"
      "  if (out[0] != 6 || out[1] != 46 || out[2] != 0 || out[3] != 126) return 1;\n"
      // the counter steps by 2
      "  k = 0; for (i = 0; i < 4; i += 2) k += a[i][1] + a[i + 1][3]; if (k != 1 + 13 + 21 + 33) return 2;\n"
      "  return 0; }\n";
  check_runs(src);
}

TEST_CASE("loops: a repeat body that emits nothing leaves no RPTB behind", "[opt][loops]") {
  // x = x in its own register: the block would be empty (RPTB labelling itself never ends)
  const char* src = "float g = 2.5f;\n int main(void) { float x = g; int i, n = 0;\n"
                    "  for (i = 0; i < 4; i++) { x = x; } n = i; return (x == 2.5f && n == 4) ? 0 : 1; }\n";
  const std::string a = assembly_of(src, 2);
  INFO(a);
  CHECK_FALSE(has(a, "RPTB"));
  check_runs(src);
}

TEST_CASE("loops: a repeat block whose counter went keeps a non-branch last instruction", "[opt][loops]") {
  // the while loop's jump back would end the block (TI-UG 7-6: not allowed): a NOP follows it
  const char* src = "int g;\n int main(void) { int i, k;\n"
                    "  for (i = 0; i < 3; i++) { k = 0; while (k < 4) { k += 1; g += 2; } }\n"
                    "  return g == 24 ? 0 : 1; }\n";
  const std::string a = assembly_of(src, 2);
  INFO(a);
  CHECK(has(a, "RPTB"));
  const size_t end = a.find(":\n\tNOP");
  CHECK(end != std::string::npos);
  check_runs(src);
}

TEST_CASE("loops: a repeat block that ends at a join ends with an instruction there", "[opt][loops]") {
  // Once the counter's step goes, an if/else, a continue or a switch's break
  // leaves the block's last label after its last instruction: RE must be an
  // instruction at that label (a NOP), or the branch to it leaves the loop
  // after one pass (found by a fuzzing review: each returned 5 or 1, not these).
  for (const char* body : {"if (g0 += 5) g2 = 1; else g2 = 7;",
                           "pos++; if (sensor > 0) continue; neg++;",
                           "switch (sensor) { case 1: pos++; break; default: neg++; }",
                           "if (sensor) { if (pos & 1) g2 += 1; else g2 += 2; } else neg++; pos++;"}) {
    const std::string src = std::string("volatile int sensor = 1;\nint g0, g2, pos, neg;\n"
                                        "int main(void) { int i;\n  for (i = 0; i < 8; i++) { ") + body +
                            " }\n  return (g0 == 40 || pos == 8) && neg == 0 ? 0 : 1; }\n";
    INFO(src);
    const std::string a = assembly_of(src, 2);
    INFO(a);
    CHECK(has(a, "RPTB"));
    check_runs(src, {0, 1, 2});
  }
}

TEST_CASE("loops: the MAC's dead product is not copied back, its register not saved", "[opt][loops][mac]") {
  const char* dead =
      "float x[8], y[8];\n"
      "float dot(void) { float s = 0.0f; int i; for (i = 0; i < 8; i++) s += x[i] * y[i]; return s; }\n"
      "int main(void) { int i; for (i = 0; i < 8; i++) { x[i] = (float)i; y[i] = 0.5f; } return dot() == 14.0f ? 0 : 1; }\n";
  const std::string f = function_text(assembly_of(dead, 2), "_dot");
  INFO(f);
  CHECK(has(f, "||\tADDF3"));
  CHECK_FALSE(has(f, "LDF\tR0,R4"));
  CHECK_FALSE(has(f, "PUSHF"));  // no callee-saved register left to save
  check_runs(dead);
}

TEST_CASE("loops: a value set in a loop that may run no pass is not computed before it", "[opt][loops]") {
  // at o == 2 the while loop runs no pass: x keeps o == 1's value (2), s = 0 + 2 + 2 + 6
  const char* src = "volatile int one = 1;\n int main(void) { int o, x, s = 0, n;\n"
                    "  for (o = 0; o < 4; o++) { n = (o == 2) ? 0 : one; while (n > 0) { x = o * 2; n--; } s += x; }\n"
                    "  return s == 10 ? 0 : 1; }\n";
  check_runs(src);
}
