// -O2's loop optimisation (RPTB for counted loops): each case checks the
// emitted assembly and the program's result on the emulator.
#include "cc_test.hpp"

using namespace c30::cc::test;


static const char* const kDot =
    "float x[64], y[64];\n"
    "float dot(const float *a, const float *b) { float s = 0.0f; int i; for (i = 0; i < 64; i++) s += a[i] * b[i]; return s; }\n"
    "int main(void) { int i; for (i = 0; i < 64; i++) { x[i] = (float)i * 0.5f; y[i] = 2.0f; } return (int)dot(x, y) - 2016; }\n";

TEST_CASE("opt: a counted loop becomes RPTB at -O2 (no compare, no branch per iteration)", "[opt]") {
  const std::string a = assembly_of(kDot, 2);
  INFO(a);
  // dot's loop is the pipelined MAC (below); main's initialisation loop stays a RPTB block
  CHECK(has(a, "RPTB\tL"));
  CHECK(has(a, "RPTS\t62"));
  const std::string a1 = assembly_of(kDot, 1);
  CHECK_FALSE(has(a1, "RPTB"));
  for (int level : {2, 1}) {
    Outcome o = run_c(kDot, level);
    INFO(o.log);
    CHECK(o.exit_code == 0);
  }
}

TEST_CASE("opt: the RPTB block ends at its last instruction and keeps the counter's final value", "[opt]") {
  const char* src =
      "int a[10];\n"
      "int main(void) { int i, s = 0; for (i = 3; i < 10; i++) { a[i] = i; s += i; } if (i != 10) return 1;\n"
      "  if (s != 42 || a[9] != 9 || a[2] != 0) return 2; return 0; }\n";
  const std::string a = assembly_of(src, 2);
  INFO(a);
  CHECK(has(a, "LDI\t6,RC"));
  Outcome o = run_c(src, 2, c30::sim::Mode::kCycle);
  INFO(o.log);
  CHECK(o.end == c30::sim::RunEnd::kHalted);
  CHECK(o.exit_code == 0);
}

TEST_CASE("opt: loops RPTB cannot run stay ordinary loops at -O2", "[opt]") {
  struct Case { const char* what; const char* src; };
  const Case cases[] = {
      {"a call in the body", "int g(int x) { return x + 1; }\n int main(void) { int i, s = 0; for (i = 0; i < 5; i++) s = g(s); return s - 5; }"},
      {"a helper (division)", "volatile int d = 3;\n int main(void) { int i, s = 0; for (i = 0; i < 5; i++) s += 30 / d; return s - 50; }"},
      {"a break", "int main(void) { int i, s = 0; for (i = 0; i < 9; i++) { if (i == 4) break; s += i; } return s - 6; }"},
      {"the counter assigned in the body", "int main(void) { int i, s = 0; for (i = 0; i < 9; i++) { s++; i += 1; } return s - 5; }"},
      {"a variable bound", "volatile int n = 4;\n int main(void) { int i, s = 0, m = n; for (i = 0; i < m; i++) s += 2; return s - 8; }"},
      {"no iteration", "int main(void) { int i, s = 0; for (i = 5; i < 5; i++) s++; return s; }"},
  };
  for (const auto& c : cases) {
    DYNAMIC_SECTION(c.what) {
      const std::string a = assembly_of(c.src, 2);
      INFO(a);
      CHECK_FALSE(has(a, "RPTB"));
      Outcome o = run_c(c.src, 2);
      INFO(o.log);
      CHECK(o.exit_code == 0);
    }
  }
}

TEST_CASE("opt: nested counted loops: the inner one repeats, the outer one counts with DB", "[opt]") {
  const char* src =
      "float m[4][4], v[4] = {1, 2, 3, 4}, out[4];\n"
      "int main(void) { int i, j; for (i = 0; i < 4; i++) for (j = 0; j < 4; j++) m[i][j] = (float)(i == j) * 2.0f;\n"
      "  for (i = 0; i < 4; i++) { float s = 0; for (j = 0; j < 4; j++) s += m[i][j] * v[j]; out[i] = s; }\n"
      "  for (i = 0; i < 4; i++) if (out[i] != 2.0f * v[i]) return 1 + i; return 0; }\n";
  const std::string a = assembly_of(src, 2);
  INFO(a);
  CHECK(has(a, "RPTB"));
  CHECK(has(a, "\tDBD\tAR"));  // RPTB cannot nest: the outer loops decrement an AR
  Outcome o = run_c(src, 2, c30::sim::Mode::kCycle);
  INFO(o.log);
  CHECK(o.exit_code == 0);
}

TEST_CASE("opt: interrupt handlers keep ordinary loops (RS, RE, RC are not saved there)", "[opt]") {
  const std::string a = assembly_of("int n[4]; __interrupt(1) void isr(void) { int i; for (i = 0; i < 4; i++) n[i]++; }", 2);
  INFO(a);
  CHECK_FALSE(has(a, "RPTB"));
}

// ---- register allocation and memory operands (-O1 and up)

// The adaptive law's shape: four long-lived floats (E, Ed, r, tau) and short
// temporaries, all in a leaf. Everything must stay in R2-R7: no frame slot.
static std::string law(int x, const std::string& sig) {
  const std::string k = std::to_string(x);
  return "{ float u = r * " + sig + "; float S = z->S[" + k + "] + u; z->S[" + k + "] = S; tau = tau + (p->P0[" + k +
         "] + p->k1[" + k + "] * u + p->k2T[" + k + "] * S) * " + sig + "; }\n";
}
static const std::string kLaw =
    "typedef struct { float w1[6], w2[6], k1[6], k2T[6], P0[6]; } P;\n"
    "typedef struct { float S[6]; } Z;\n"
    "float step(const P *p, Z *z, const float *in) {\n"
    "  float E = in[2] - in[0], Ed = in[3] - in[1], r, tau;\n"
    "  r = p->w1[0] * E + p->w2[0] * Ed; z->S[5] = z->S[5] + r; tau = p->P0[5] + p->k1[5] * r + p->k2T[5] * z->S[5];\n" +
    law(0, "E") + law(1, "Ed") + law(2, "in[2]") + law(3, "in[3]") + law(4, "in[4]") +
    "  return tau; }\n"
    "P p; Z z; float in[5] = {1.0f, 0.5f, 2.0f, 1.5f, 0.25f};\n"
    "int main(void) { int x; float t;\n"
    "  for (x = 0; x < 6; x++) { p.w1[x] = 1.0f; p.w2[x] = 0.5f; p.k1[x] = 0.25f; p.k2T[x] = 2.0f; p.P0[x] = 0.125f; z.S[x] = 0.0f; }\n"
    "  t = step(&p, &z, in);\n"
    // E = 1, Ed = 1, r = 1.5; law f: S5 = 1.5, tau = 0.125 + 0.375 + 3 = 3.5; law x with
    // signal s: u = 1.5 s = S, term (0.125 + 2.25 u) s; all values dyadic, so exact
    "  if (z.S[5] != 1.5f || z.S[0] != 1.5f || z.S[2] != 3.0f || z.S[4] != 0.375f) return 1;\n"
    "  return t == 3.5f + (0.125f + 2.25f * 1.5f) * 1.0f + (0.125f + 2.25f * 1.5f) * 1.0f + (0.125f + 2.25f * 3.0f) * 2.0f\n"
    "              + (0.125f + 2.25f * 2.25f) * 1.5f + (0.125f + 2.25f * 0.375f) * 0.25f ? 0 : 2; }\n";

TEST_CASE("opt: long-lived floats of a leaf stay in registers (no frame spill)", "[opt][regalloc]") {
  for (int level : {1, 2}) {
    const std::string f = function_text(assembly_of(kLaw, level), "_step");
    INFO(f);
    REQUIRE(!f.empty());
    CHECK_FALSE(has(f, "STF\tR0,*+AR3"));  // a spill writes the frame through AR3
    CHECK_FALSE(has(f, "LDI\t*+AR3("));     // ... and reloads the mantissa word
    CHECK_FALSE(has(f, ",AR0"));            // `in` lives in an AR, not copied to AR0 per access
    Outcome o = run_c(kLaw, level);
    INFO(o.log);
    CHECK(o.exit_code == 0);
  }
}

// The same law in a loop over joints (the firmware's adaptive_step): four
// pointers, a count and the six floats. The count first gets a register the
// floats need later; the allocator must move it to a free AR, not spill it.
static const std::string kLawLoop =
    "typedef struct { float w1[6], w2[6], k1[6], k2T[6], P0[6]; } P;\n"
    "typedef struct { float S[6]; } Z;\n"
    "void steps(const P *p, Z *z, const float *in, float *out, int n) {\n"
    "  for (; n > 0; --n) {\n"
    "  float E = in[2] - in[0], Ed = in[3] - in[1], r, tau;\n"
    "  r = p->w1[0] * E + p->w2[0] * Ed; z->S[5] = z->S[5] + r; tau = p->P0[5] + p->k1[5] * r + p->k2T[5] * z->S[5];\n" +
    law(0, "E") + law(1, "Ed") + law(2, "in[2]") + law(3, "in[3]") + law(4, "in[4]") +
    "  *out = tau; out = out + 1; p = p + 1; z = z + 1; in = in + 5; } }\n"
    "P p[3]; Z z[3]; float in[15] = {1.0f, 0.5f, 2.0f, 1.5f, 0.25f, 1.0f, 0.5f, 2.0f, 1.5f, 0.25f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};\n"
    "float out[3] = {0.0f, 0.0f, 7.0f};\n"
    "int main(void) { int x, j;\n"
    "  for (j = 0; j < 3; j++) for (x = 0; x < 6; x++) { p[j].w1[x] = 1.0f; p[j].w2[x] = 0.5f; p[j].k1[x] = 0.25f;\n"
    "    p[j].k2T[x] = 2.0f; p[j].P0[x] = 0.125f; z[j].S[x] = 0.0f; }\n"
    "  steps(p, z, in, out, 2);\n"
    "  if (z[1].S[5] != 1.5f || z[1].S[4] != 0.375f || z[2].S[5] != 0.0f || out[2] != 7.0f) return 1;\n"
    "  if (out[0] != out[1]) return 2;\n"
    "  return out[1] == 3.5f + (0.125f + 2.25f * 1.5f) * 1.0f + (0.125f + 2.25f * 1.5f) * 1.0f + (0.125f + 2.25f * 3.0f) * 2.0f\n"
    "              + (0.125f + 2.25f * 2.25f) * 1.5f + (0.125f + 2.25f * 0.375f) * 0.25f ? 0 : 3; }\n";

TEST_CASE("opt: a count that loses its register to a float moves to a free AR instead of the frame",
          "[opt][regalloc]") {
  for (int level : {1, 2}) {
    const std::string f = function_text(assembly_of(kLawLoop, level), "_steps");
    INFO(f);
    REQUIRE(!f.empty());
    CHECK_FALSE(has(f, "*+AR3("));  // no frame slot at all (the arguments are *-AR3(n))
    CHECK_FALSE(has(f, ",AR0"));
    Outcome o = run_c(kLawLoop, level);
    INFO(o.log);
    CHECK(o.exit_code == 0);
  }
}

TEST_CASE("opt: a spilled address constant is read from its pool word, never stored to the frame",
          "[opt][regalloc][remat]") {
  // Ten arrays' addresses hoisted out of a loop that calls: more values live
  // across the call than there are callee-saved registers.
  std::string decl, sum;
  for (int k = 0; k < 10; ++k) {
    const std::string a = "a" + std::to_string(k);
    decl += "int " + a + "[4] = {0, 0, " + std::to_string(k + 2) + ", 0};\n";
    sum += " + " + a + "[n]";
  }
  const std::string src = decl + "int n = 2;\nint g(int x) { return x + 1; }\n"
                                 "int main(void) { int i, s = 0;\n"
                                 "  for (i = 0; i < 4; i++) s += g(i)" + sum + ";\n"
                          // (1 + 2 + 3 + 4) + 4 (2 + 0 + 2 + 1 + ... + 2 + 9) = 10 + 4 * 65
                          "  return s == 270 ? 0 : 1; }\n";
  for (int level : {1, 2}) {
    const std::string f = function_text(assembly_of(src, level), "_main");
    INFO(f);
    REQUIRE(!f.empty());
    // Some addresses did not fit: the loop reads them from their pool words ...
    const size_t loop = f.find("\nL");
    REQUIRE(loop != std::string::npos);
    CHECK(has(f.substr(loop), "LDI\t@LC"));
    // ... and none is copied into the frame first (`LDI @LCn,R0` then `STI R0,*+AR3(m)`),
    // so main, with no parameters either, sets up no frame pointer
    CHECK_FALSE(has(f, "*+AR3("));
    CHECK_FALSE(has(f, "PUSH\tAR3"));
    Outcome o = run_c(src, level);
    INFO(o.log);
    CHECK(o.exit_code == 0);
  }
}

TEST_CASE("opt: a constant base address is loaded into an AR, not into an R and copied to AR0",
          "[opt][regalloc]") {
  // (the last words of internal RAM block 0, which this program's .data does not reach)
  const char* src =
      "void put(unsigned x) { *(volatile unsigned *)0x809BF5 = x; ((volatile unsigned *)0x809BF0)[3] = x + 1u; }\n"
      "int main(void) { put(7u);\n"
      "  return *(volatile unsigned *)0x809BF5 == 7u && *(volatile unsigned *)0x809BF3 == 8u ? 0 : 1; }\n";
  for (int level : {1, 2}) {
    const std::string f = function_text(assembly_of(src, level), "_put");
    INFO(f);
    REQUIRE(!f.empty());
    CHECK_FALSE(has(f, ",AR0"));
    Outcome o = run_c(src, level);
    INFO(o.log);
    CHECK(o.exit_code == 0);
  }
}

TEST_CASE("opt: a value loaded once is read in place by the instruction that uses it", "[opt][fold]") {
  const char* src =
      "float v[4] = {0.5f, 3.0f, 0.25f, 8.0f}; int n[3] = {5, 7, 100};\n"
      "float f(const float *p) { return p[1] * p[2] + p[3]; }\n"
      "float g(const float *p) { return p[3] - p[1]; }\n"
      "int h(const int *q) { return q[2] - q[0] - q[1]; }\n"
      "int main(void) { if (f(v) != 8.75f) return 1; if (g(v) != 5.0f) return 2; if (h(n) != 88) return 3; return 0; }\n";
  const std::string a = assembly_of(src, 1);
  const std::string f = function_text(a, "_f"), g = function_text(a, "_g"), h = function_text(a, "_h");
  INFO(a);
  CHECK(has(f, "MPYF\t*+AR"));
  CHECK(has(f, "ADDF\t*+AR"));
  CHECK(has(g, "SUBF\t*+AR"));  // mem - mem: LDF p[3],d; SUBF p[1],d
  CHECK(has(h, "SUBI\t*AR"));
  for (int level : {1, 2}) {
    Outcome o = run_c(src, level);
    INFO(o.log);
    CHECK(o.exit_code == 0);
  }
}

TEST_CASE("opt: a volatile read is not moved or folded", "[opt][fold]") {
  const char* src =
      "volatile int port; int m;\n"
      "int f(int x) { int a = port; m = 1; return a + x; }\n"
      "int main(void) { port = 4; return f(3) == 7 && m == 1 ? 0 : 1; }\n";
  const std::string f = function_text(assembly_of(src, 1), "_f");
  INFO(f);
  CHECK(has(f, "LDI\t@_port,"));
  CHECK(f.find("@_port") < f.find(",@_m"));
  Outcome o = run_c(src, 1);
  CHECK(o.exit_code == 0);
}

// ---- -O2: strength reduction, post-increment, RPTS, the parallel MAC

TEST_CASE("opt: -O2 turns the dot product into the pipelined MPYF3 || ADDF3 under RPTS", "[opt][mac]") {
  const std::string f = function_text(assembly_of(kDot, 2), "_dot");
  INFO(f);
  CHECK(has(f, "MPYF3\t*AR2++,*AR1++,R0\n\tRPTS\t62\n\tMPYF3\t*AR2++,*AR1++,R0\n||\tADDF3\tR0,R2,R2\n\tADDF\tR0,R2"));
  CHECK_FALSE(has(f, "RPTB"));
  CHECK_FALSE(has(f, "ADDI3"));  // no address arithmetic per element
  for (auto mode : {c30::sim::Mode::kFunctional, c30::sim::Mode::kCycle}) {
    Outcome o = run_c(kDot, 2, mode);
    INFO(o.log);
    CHECK(o.exit_code == 0);
  }
  // the sum is bit-identical to -O1's (same additions in the same order)
  const char* src =
      "float x[16], y[16];\n"
      "float dot(const float *a, const float *b) { float s = 0.1f; int i; for (i = 0; i < 16; i++) s += a[i] * b[i]; return s; }\n"
      "float ref(const float *a, const float *b) { float s = 0.1f; int i = 0; while (i < 16) { s += a[i] * b[i]; i++; } return s; }\n"
      "int main(void) { int i; for (i = 0; i < 16; i++) { x[i] = 1.0f / (float)(i + 3); y[i] = 0.7f * (float)(i - 5); }\n"
      "  return dot(x, y) == ref(x, y) ? 0 : 1; }\n";
  CHECK(has(function_text(assembly_of(src, 2), "_dot"), "||\tADDF3"));
  CHECK(run_c(src, 2).exit_code == 0);
}

TEST_CASE("opt: -O2 strength reduction: strided addresses post-increment, a one-instruction body is RPTS", "[opt][sr]") {
  const char* src =
      "struct P { float a; float b; } st[8]; int v[10]; int w[10];\n"
      "int main(void) { int i;\n"
      "  for (i = 0; i < 8; i++) { st[i].a = (float)i; st[i].b = 0.0f; }\n"
      "  for (i = 0; i < 8; i++) st[i].b = st[i].a;\n"
      "  for (i = 0; i < 10; i++) w[i] = 7;\n"
      "  for (i = 2; i < 10; i++) v[i] = w[i];\n"
      "  if (i != 10) return 9;\n"
      "  for (i = 0; i < 8; i++) if (st[i].b != (float)i) return 1 + i;\n"
      "  if (v[1] != 0 || v[2] != 7 || v[9] != 7) return 20; return 0; }\n";
  const std::string a = assembly_of(src, 2);
  INFO(a);
  CHECK(has(a, "*AR1++(2)"));  // struct stride 2
  CHECK(has(a, "RPTS\t9"));    // w[i] = 7: one STI per element
  CHECK(has(a, "++,"));
  for (auto mode : {c30::sim::Mode::kFunctional, c30::sim::Mode::kCycle}) {
    Outcome o = run_c(src, 2, mode);
    INFO(o.log);
    CHECK(o.exit_code == 0);
  }
}

TEST_CASE("opt: INT_MIN / -1 and INT_MIN % -1 fold to what the runtime computes, not a compiler crash", "[opt]") {
  // Folded with the host's division the compiler died of SIGFPE (found by fuzzing);
  // the runtime's __divi/__modi give INT_MIN and 0, and the folded constants must agree.
  check_runs("volatile int m1 = -1;\n"
             "int main(void) { int x = -2147483647 - 1;\n"
             "  int a = (-2147483647 - 1) / -1, b = (-2147483647 - 1) % -1;\n"
             "  return a == x / m1 && b == x % m1 && a == x && b == 0 ? 0 : 1; }\n",
             {0, 1, 2});
}
