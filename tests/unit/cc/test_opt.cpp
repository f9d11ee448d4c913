// -O2's loop optimisation (RPTB for counted loops): each case checks the
// emitted assembly and the program's result on the emulator.
#include "cc_test.hpp"

using namespace c30::cc::test;

static bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

static const char* const kDot =
    "float x[64], y[64];\n"
    "float dot(const float *a, const float *b) { float s = 0.0f; int i; for (i = 0; i < 64; i++) s += a[i] * b[i]; return s; }\n"
    "int main(void) { int i; for (i = 0; i < 64; i++) { x[i] = (float)i * 0.5f; y[i] = 2.0f; } return (int)dot(x, y) - 2016; }\n";

TEST_CASE("opt: a counted loop becomes RPTB at -O2 (no compare, no branch per iteration)", "[opt]") {
  const std::string a = assembly_of(kDot, 2);
  INFO(a);
  CHECK(has(a, "LDI\t63,RC"));
  CHECK(has(a, "RPTB\tL"));
  CHECK_FALSE(has(a, "BLT"));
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

TEST_CASE("opt: nested counted loops: the inner one repeats, the outer one branches", "[opt]") {
  const char* src =
      "float m[4][4], v[4] = {1, 2, 3, 4}, out[4];\n"
      "int main(void) { int i, j; for (i = 0; i < 4; i++) for (j = 0; j < 4; j++) m[i][j] = (float)(i == j) * 2.0f;\n"
      "  for (i = 0; i < 4; i++) { float s = 0; for (j = 0; j < 4; j++) s += m[i][j] * v[j]; out[i] = s; }\n"
      "  for (i = 0; i < 4; i++) if (out[i] != 2.0f * v[i]) return 1 + i; return 0; }\n";
  const std::string a = assembly_of(src, 2);
  INFO(a);
  CHECK(has(a, "RPTB"));
  CHECK(has(a, "BLT"));
  Outcome o = run_c(src, 2, c30::sim::Mode::kCycle);
  INFO(o.log);
  CHECK(o.exit_code == 0);
}

TEST_CASE("opt: interrupt handlers keep ordinary loops (RS, RE, RC are not saved there)", "[opt]") {
  const std::string a = assembly_of("int n[4]; __interrupt(1) void isr(void) { int i; for (i = 0; i < 4; i++) n[i]++; }", 2);
  INFO(a);
  CHECK_FALSE(has(a, "RPTB"));
}
