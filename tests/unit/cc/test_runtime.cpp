// The runtime's arithmetic (firmware/runtime/arith.asm) on the emulator:
// float division within 1 ulp of the exact quotient and exact when the
// quotient is a single; integer division and modulo over the full range.
#include <cmath>
#include <cstdio>

#include "arith/formats.hpp"
#include "cc_test.hpp"

using namespace c30::cc::test;

namespace {

struct Lcg {
  uint64_t s;
  uint32_t next() { s = s * 6364136223846793005ull + 1442695040888963407ull; return static_cast<uint32_t>(s >> 32); }
};

// A random single with an exponent in [-lo, lo].
uint32_t random_single(Lcg& r, int lo) {
  const int e = static_cast<int>(r.next() % static_cast<uint32_t>(2 * lo + 1)) - lo;
  const uint32_t mant = r.next() & 0xFFFFFFu;  // sign + 23 fraction bits
  return (static_cast<uint32_t>(e & 0xFF) << 24) | mant;
}

// Runs `body` (which fills the global float array q from a and b) and returns q.
std::vector<uint32_t> run_pairs(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b, const std::string& body,
                                int opt = 1) {
  c30::cc::Options o;
  o.opt_level = opt;
  return run_over_pairs("", body, a, b, o);
}

double ulps(double got, double exact) {
  if (exact == 0) return got == 0 ? 0 : 1e9;
  int e = 0;
  std::frexp(exact, &e);  // exact = f * 2^e, 0.5 <= |f| < 1
  return std::fabs(got - exact) / std::ldexp(1.0, e - 24);
}

}  // namespace

TEST_CASE("runtime: float division is within 1 ulp of the exact quotient", "[runtime]") {
  double worst = 0;
  int exact_rounded = 0, total = 0;
  for (uint64_t seed : {12345u, 999u, 4242u}) {
  Lcg r{seed};
  std::vector<uint32_t> a, b;
  for (int i = 0; i < 300; ++i) {
    a.push_back(random_single(r, 30));
    b.push_back(random_single(r, 30));
  }
  const auto q = run_pairs(a, b, "q[i] = fa[i] / fb[i];");
  for (size_t i = 0; i < a.size(); ++i, ++total) {
    const double x = c30::single_to_double(a[i]), y = c30::single_to_double(b[i]);
    const double e = x / y, got = c30::single_to_double(q[i]);
    const double u = ulps(got, e);
    INFO("a = " << x << " b = " << y << " exact " << e << " got " << got << " (" << u << " ulp)");
    CHECK(u <= 1.0);
    worst = std::max(worst, u);
    if (q[i] == c30::encode_single(e).word) ++exact_rounded;
  }
  }
  std::printf("__divf: worst error %.3f ulp over %d quotients, %d correctly rounded\n", worst, total, exact_rounded);
}

TEST_CASE("runtime: float division is exact when the quotient is a single", "[runtime]") {
  Lcg r{777};
  std::vector<uint32_t> a, b;
  for (int i = 0; i < 300; ++i) {
    // b and k with 12-bit mantissas: a = b * k is exact, and so is a / b = k
    const double y = std::ldexp(static_cast<double>((r.next() & 0xFFF) | 0x800), static_cast<int>(r.next() % 40) - 20 - 11);
    const double k = std::ldexp(static_cast<double>((r.next() & 0xFFF) | 0x800), static_cast<int>(r.next() % 20) - 10 - 11) *
                     ((r.next() & 1) ? -1 : 1);
    a.push_back(c30::encode_single(y * k).word);
    b.push_back(c30::encode_single(i % 3 == 0 ? -y : y).word);
  }
  const auto q = run_pairs(a, b, "q[i] = fa[i] / fb[i];");
  for (size_t i = 0; i < a.size(); ++i) {
    const double x = c30::single_to_double(a[i]), y = c30::single_to_double(b[i]);
    INFO(x << " / " << y);
    CHECK(c30::single_to_double(q[i]) == x / y);
  }
}

namespace {

// Runs `body` over the unsigned arrays a, b (each i) filling unsigned q[] and r[].
std::pair<std::vector<uint32_t>, std::vector<uint32_t>> run_int_pairs(const std::vector<uint32_t>& a,
                                                                      const std::vector<uint32_t>& b,
                                                                      const std::string& body) {
  const size_t n = a.size();
  const std::string ns = std::to_string(n);
  std::string src = "unsigned a[" + ns + "] = {";
  for (size_t i = 0; i < n; ++i) src += (i ? "," : "") + std::to_string(a[i]) + "u";
  src += "};\nunsigned b[" + ns + "] = {";
  for (size_t i = 0; i < n; ++i) src += (i ? "," : "") + std::to_string(b[i]) + "u";
  src += "};\nunsigned q[" + ns + "], r[" + ns + "];\nint main(void) {\n  int i;\n  int *sa = (int *)a, *sb = (int *)b;\n"
         "  int *sq = (int *)q, *sr = (int *)r;\n  for (i = 0; i < " + ns + "; i++) { " + body + " }\n  return 0;\n}\n";
  c30::cc::Options o;
  o.preprocess = false;
  auto bp = c30::cc::build_program({{"idiv.c", src}}, o);
  for (const auto& d : bp.diagnostics.all()) UNSCOPED_INFO(c30::format_diagnostic(d));
  REQUIRE(bp.executable);
  c30::sim::MachineConfig cfg;
  cfg.mode = c30::sim::Mode::kFunctional;
  c30::sim::Machine m(cfg);
  std::string err;
  REQUIRE(m.load(*bp.executable, err));
  REQUIRE(m.run_until(200'000'000) == c30::sim::RunEnd::kHalted);
  std::pair<std::vector<uint32_t>, std::vector<uint32_t>> out;
  const uint32_t qb = symbol_address(*bp.executable, "_q"), rb = symbol_address(*bp.executable, "_r");
  for (size_t i = 0; i < n; ++i) {
    out.first.push_back(m.bus().peek(qb + static_cast<uint32_t>(i)));
    out.second.push_back(m.bus().peek(rb + static_cast<uint32_t>(i)));
  }
  return out;
}

// Operand pairs: every magnitude class (1..32 significant bits for both), the
// edges (0x80000000, 0xFFFFFFFF, powers of two and their neighbours), random words.
void int_operands(std::vector<uint32_t>& a, std::vector<uint32_t>& b, int batch) {
  Lcg r{2024u + static_cast<uint64_t>(batch)};
  const uint32_t edges[] = {0u, 1u, 2u, 3u, 7u, 0x7FFFFFFFu, 0x80000000u, 0x80000001u, 0xFFFFFFFFu, 0xFFFFFFFEu,
                            0x40000000u, 0x3FFFFFFFu, 0x00FFFFFFu, 0x01000000u, 0x0000FFFFu, 0xC0000000u};
  if (batch == 0) {
    for (uint32_t x : edges)
      for (uint32_t y : edges) if (y) { a.push_back(x); b.push_back(y); }
    return;
  }
  for (int i = 0; i < 200; ++i) {
    const int ba = static_cast<int>(r.next() % 33), bb = 1 + static_cast<int>(r.next() % 32);
    const uint32_t x = ba == 0 ? 0 : (r.next() | 1u << (ba - 1)) & (ba == 32 ? 0xFFFFFFFFu : (1u << ba) - 1);
    const uint32_t y = (r.next() | 1u << (bb - 1)) & (bb == 32 ? 0xFFFFFFFFu : (1u << bb) - 1);
    a.push_back(x);
    b.push_back(y);
  }
}

}  // namespace

TEST_CASE("runtime: unsigned division and modulo (SUBC) are exact over the full range", "[runtime]") {
  for (int batch : {0, 1, 2, 3, 4}) {
  std::vector<uint32_t> a, b;
  int_operands(a, b, batch);
  const auto [q, r] = run_int_pairs(a, b, "q[i] = a[i] / b[i]; r[i] = a[i] % b[i];");
  for (size_t i = 0; i < a.size(); ++i) {
    INFO(a[i] << " / " << b[i]);
    CHECK(q[i] == a[i] / b[i]);
    CHECK(r[i] == a[i] % b[i]);
  }
  }
}

TEST_CASE("runtime: signed division and modulo truncate toward zero (C99)", "[runtime]") {
  for (int batch : {0, 1, 2, 3, 4}) {
  std::vector<uint32_t> a, b;
  int_operands(a, b, batch);
  Lcg g{77u + static_cast<uint64_t>(batch)};
  for (size_t i = 0; i < a.size(); ++i) {
    if (g.next() & 1) a[i] = 0u - a[i];
    if (g.next() & 1) b[i] = 0u - b[i];
    if (a[i] == 0x80000000u && b[i] == 0xFFFFFFFFu) b[i] = 3;  // INT_MIN / -1 overflows: undefined in C
  }
  const auto [q, r] = run_int_pairs(a, b, "sq[i] = sa[i] / sb[i]; sr[i] = sa[i] % sb[i];");
  for (size_t i = 0; i < a.size(); ++i) {
    const int64_t x = static_cast<int32_t>(a[i]), y = static_cast<int32_t>(b[i]);
    INFO(x << " / " << y);
    CHECK(static_cast<int32_t>(q[i]) == x / y);
    CHECK(static_cast<int32_t>(r[i]) == x % y);
  }
  }
}

TEST_CASE("runtime: c30_xf_out drives XF0/XF1, c30_xf_in reads the levels the host sets", "[cc][runtime][xf]") {
  // main reports the two input levels it read (bit n = XFn) and leaves XF0
  // driving 1 and XF1 driving 0.
  const char* src = R"(
#include <c30.h>
int main(void) {
  unsigned seen = c30_xf_in(0) | (c30_xf_in(1) << 1);
  c30_xf_out(0, 1);
  c30_xf_out(1, 0);
  return (int)seen;
}
)";
  c30::cc::Options o;
  o.opt_level = 2;
  const auto b = c30::cc::build_program({{"xf.c", src}}, o);
  REQUIRE(b.executable);
  for (const auto& [x0, x1] : {std::pair{false, true}, std::pair{true, false}, std::pair{true, true}}) {
    c30::sim::Machine m;
    std::string error;
    REQUIRE(m.load(*b.executable, error));
    m.cpu().set_xf_input(0, x0);
    m.cpu().set_xf_input(1, x1);
    REQUIRE(m.run_until(100'000) == c30::sim::RunEnd::kHalted);
    CHECK(m.bus().peek(symbol_address(*b.executable, "__c30_exit_code")) == (x0 ? 1u : 0u) + (x1 ? 2u : 0u));
    CHECK(m.cpu().xf_output(0));
    CHECK_FALSE(m.cpu().xf_output(1));
    CHECK((m.cpu().state().iof & 0x66u) == 0x26u);  // XF0: output (0x02), 1 (0x04); XF1: output (0x20), 0 (c30-facts §1.5)
  }
}
