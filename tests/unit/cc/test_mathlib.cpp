// The runtime library (math.h, string.h: firmware/runtime/*f.asm, mem*.asm) on the emulator.
// Each math function runs over a few thousand arguments in one program; the
// expected value is the host libm's double result rounded to C30 single by
// c30::encode_single (round to nearest, ties away from zero, saturate/flush),
// and the error is the number of C30 singles between the two (ulp distance).
#include <cmath>
#include <cstdio>
#include <functional>

#include "arith/formats.hpp"
#include "cc_test.hpp"

using namespace c30::cc::test;

namespace {

struct Lcg {
  uint64_t s;
  uint32_t next() { s = s * 6364136223846793005ull + 1442695040888963407ull; return static_cast<uint32_t>(s >> 32); }
  double uniform() { return next() / 4294967296.0; }  // [0, 1)
};

// Data in one external 64K page: the argument arrays do not fit the 1K RAM blocks.
const char* kMap = R"(MEMORY
{
  VECS: origin = 0x000000, length = 0x000040
  CODE: origin = 0x000040, length = 0x00FFC0
  DATA: origin = 0x010000, length = 0x010000
}
SECTIONS
{
  .vectors: > VECS
  .text: > CODE
  .data: > DATA
  .bss: > DATA
  .stack: > DATA
}
)";

// Runs `call` (an expression of fa[i], fb[i]) for every i; returns q[] as words.
std::vector<uint32_t> run_calls(const std::string& decl, const std::string& call, const std::vector<uint32_t>& a,
                                const std::vector<uint32_t>& b) {
  return run_over_pairs(decl, "q[i] = " + call + ";", a, b, c30::cc::Options{}, kMap);
}

// Position of a single on the ordered line of C30 singles: adjacent singles
// differ by 1, zero is 0, x and -x are opposite (the grids of the two signs
// agree: docs/c-subset.md). 2^-127 is 2^23 steps from zero.
int64_t ordinal(uint32_t w) {
  const int e = static_cast<int8_t>(w >> 24);
  if (e == -128) return 0;
  const int64_t f = w & 0x7FFFFF;
  const int64_t base = static_cast<int64_t>(e + 128) << 23;
  return (w & 0x800000) ? -(base + ((1 << 23) - f)) : base + f;
}

int64_t ulp_distance(uint32_t got, uint32_t want) {
  const int64_t d = ordinal(got) - ordinal(want);
  return d < 0 ? -d : d;
}

uint32_t single(double v) { return c30::encode_single(v).word; }
// The reference a library function is held to: libm's value as a single, but
// 0 below the least magnitude of its sign, as the C30's arithmetic flushes an
// underflowing result (UG 13-29) where an assembler's encoding rounds to it.
uint32_t reference_single(double v) {
  const double least = v < 0 ? std::ldexp(1.0 + std::ldexp(1.0, -23), -127) : std::ldexp(1.0, -127);
  return std::fabs(v) < least ? 0x80000000u : single(v);
}
double value(uint32_t w) { return c30::single_to_double(w); }

// A single of magnitude 2^lo .. 2^hi (log-uniform), random sign if `signs`.
uint32_t random_single(Lcg& r, double lo, double hi, bool signs) {
  const double v = std::exp2(lo + (hi - lo) * r.uniform());
  return single((signs && (r.next() & 1)) ? -v : v);
}

// |got - exact| in units of the spacing of singles at the exact value (for the
// record: a distance of 1 from the rounded reference is < 1.5 ulp from exact).
double ulps_from_exact(uint32_t got, double exact) {
  if (exact == 0) return 0;
  int e = 0;
  std::frexp(exact, &e);  // |exact| in [2^(e-1), 2^e)
  return std::fabs(value(got) - exact) / std::ldexp(1.0, e - 24);
}

struct Sweep {
  int64_t worst = 0;
  uint32_t worst_arg = 0;
  int total = 0, exact = 0;
  double worst_exact = 0;  // in ulps of the exact value, where it is a normal single
};

// Checks got against the libm reference for every argument; returns the stats.
Sweep check(const char* name, const std::vector<uint32_t>& a, const std::vector<uint32_t>& q,
            const std::function<double(double)>& ref, int64_t bound) {
  Sweep s;
  for (size_t i = 0; i < a.size(); ++i) {
    const uint32_t want = reference_single(ref(value(a[i])));
    const int64_t d = ulp_distance(q[i], want);
    INFO(name << "(" << value(a[i]) << " = 0x" << std::hex << a[i] << ") = " << value(q[i]) << " (0x" << q[i]
              << "), libm " << value(want) << " (0x" << want << std::dec << "): " << d << " ulp");
    CHECK(d <= bound);
    if (d > s.worst) { s.worst = d; s.worst_arg = a[i]; }
    const double e = ref(value(a[i]));
    if (std::fabs(e) > 1e-37 && std::fabs(e) < 1e38) {
      CHECK(ulps_from_exact(q[i], e) <= 1.0);  // the target: within 1 ulp of the exact value
      s.worst_exact = std::max(s.worst_exact, ulps_from_exact(q[i], e));
    }
    s.exact += d == 0;
    ++s.total;
  }
  std::printf("%s: worst %lld ulp from the rounded libm value (at %.9g), %.3f ulp from the exact; %d of %d correctly rounded\n",
              name, static_cast<long long>(s.worst), value(s.worst_arg), s.worst_exact, s.exact, s.total);
  return s;
}

const char* kDecl =
    "float sqrtf(float x); float recipf(float x); float sinf(float x); float cosf(float x);\n"
    "float expf(float x); float atan2f(float y, float x); float fabsf(float x);";

std::vector<uint32_t> run_unary(const std::string& fn, const std::vector<uint32_t>& a) {
  return run_calls(kDecl, fn + "(fa[i])", a, a);
}

const uint32_t kLargest = 0x7F7FFFFFu, kSmallest = 0x81000000u, kMostNegative = 0x7F800000u;
const uint32_t kLeastNegative = 0x81FFFFFFu, kZero = 0x80000000u;

}  // namespace

TEST_CASE("mathlib: sqrtf within 1 ulp over the whole exponent range, exact squares exact", "[runtime][mathlib]") {
  Lcg r{11};
  std::vector<uint32_t> a = {kSmallest, kLargest, single(1), single(2), single(4), single(0.25), 0x81400000u, 0x7F000000u};
  while (a.size() < 2500) a.push_back(random_single(r, -127, 128, false));
  for (int i = 0; i < 500; ++i) {  // squares of 12-bit numbers: sqrt is exact
    const double k = std::ldexp(static_cast<double>((r.next() & 0xFFF) | 1), static_cast<int>(r.next() % 100) - 50);
    a.push_back(single(k * k));
  }
  const auto q = run_unary("sqrtf", a);
  const Sweep s = check("sqrtf", a, q, [](double x) { return std::sqrt(x); }, 1);
  for (size_t i = 2500; i < a.size(); ++i) CHECK(q[i] == single(std::sqrt(value(a[i]))));
  CHECK(s.exact >= s.total * 99 / 100);  // the residual step: correctly rounded but for near-ties
}

TEST_CASE("mathlib: sqrtf of 0 is 0, of a negative number 0 (documented)", "[runtime][mathlib]") {
  const std::vector<uint32_t> a = {kZero, single(-1), single(-4), kMostNegative, kLeastNegative};
  const auto q = run_unary("sqrtf", a);
  for (uint32_t w : q) CHECK(w == kZero);
}

TEST_CASE("mathlib: recipf within 1 ulp, exact for powers of two, 1/0 is the largest single", "[runtime][mathlib]") {
  Lcg r{22};
  std::vector<uint32_t> a = {kSmallest, kLargest, kLeastNegative, single(3), single(-3), single(0.1), 0x7F000000u};
  while (a.size() < 2500) a.push_back(random_single(r, -127, 128, true));
  for (int e = -127; e <= 127; e += 7) { a.push_back(single(std::ldexp(1.0, e))); a.push_back(single(-std::ldexp(1.0, e))); }
  a.push_back(kZero);
  const auto q = run_unary("recipf", a);
  a.pop_back();
  CHECK(q.back() == kLargest);
  check("recipf", a, std::vector<uint32_t>(q.begin(), q.end() - 1), [](double x) { return 1 / x; }, 1);
  for (size_t i = 2500; i < a.size(); ++i) {  // the powers of two: 1/x is a single (or below 2^-127: 0)
    INFO(value(a[i]));
    CHECK(q[i] == single(1 / value(a[i])));
  }
}

TEST_CASE("mathlib: float division (__divf) within 1 ulp over a wide exponent range", "[runtime][mathlib]") {
  Lcg r{33};
  std::vector<uint32_t> a, b;
  while (a.size() < 2500) {
    a.push_back(random_single(r, -60, 60, true));
    b.push_back(random_single(r, -60, 60, true));
  }
  const auto q = run_calls(kDecl, "fa[i] / fb[i]", a, b);
  int64_t worst = 0;
  int exact = 0;
  double worst_exact = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double e = value(a[i]) / value(b[i]);
    const uint32_t want = single(e);
    const int64_t d = ulp_distance(q[i], want);
    INFO(value(a[i]) << " / " << value(b[i]) << " = " << value(q[i]) << ", exact " << value(want));
    CHECK(d <= 1);
    worst = std::max(worst, d);
    CHECK(ulps_from_exact(q[i], e) <= 1.0);
    worst_exact = std::max(worst_exact, ulps_from_exact(q[i], e));
    exact += d == 0;
  }
  std::printf("__divf: worst %lld ulp from the rounded quotient, %.3f ulp from the exact; %d of %zu correctly rounded\n",
              static_cast<long long>(worst), worst_exact, exact, a.size());
}

TEST_CASE("mathlib: float division at the ends of the range: saturation, flush to 0, division by 0", "[runtime][mathlib]") {
  struct Case { uint32_t a, b, want; };
  const Case cases[] = {
      {kLargest, kSmallest, kLargest},    {kLargest, single(0.5), kLargest},  {single(-4), single(1e-38), kMostNegative},
      {kSmallest, kLargest, kZero},       {kSmallest, single(3), kZero},      {single(1e-20), single(-1e30), kZero},
      {kSmallest, single(0.5), single(std::ldexp(1.0, -126))},               {kLargest, kLargest, single(1)},
      {kMostNegative, single(-2), 0x7F000000u /* 2^127 */},                  {single(3), kZero, kLargest},
      {single(-3), kZero, kMostNegative},   {kZero, kZero, kZero},              {kZero, single(-5), kZero},
  };
  std::vector<uint32_t> a, b;
  for (const auto& c : cases) { a.push_back(c.a); b.push_back(c.b); }
  const auto q = run_calls(kDecl, "fa[i] / fb[i]", a, b);
  for (size_t i = 0; i < a.size(); ++i) {
    INFO(value(a[i]) << " / " << value(b[i]) << " = " << value(q[i]) << " (0x" << std::hex << q[i] << ")");
    CHECK(q[i] == cases[i].want);
  }
}

TEST_CASE("mathlib: sinf and cosf within 1 ulp for |x| < 823550 (k < 2^19)", "[runtime][mathlib]") {
  Lcg r{44};
  std::vector<uint32_t> a = {kZero, single(1e-30), single(-1e-30), single(M_PI), single(-M_PI), single(M_PI / 2),
                             single(M_PI / 4), single(823549.0), single(-823549.0), kSmallest, kLeastNegative};
  while (a.size() < 1500) a.push_back(random_single(r, -20, 19.6, true));
  while (a.size() < 2800) a.push_back(single(20 * r.uniform() - 10));
  // the floats nearest k pi/2 (r small: the precision of the reduction shows)
  for (int k = 1; k < 200; ++k) a.push_back(single(k * M_PI / 2));
  for (int i = 0; i < 200; ++i) a.push_back(single((r.next() % (1u << 19)) * M_PI / 2));
  const auto s = run_unary("sinf", a);
  const auto c = run_unary("cosf", a);
  check("sinf", a, s, [](double x) { return std::sin(x); }, 1);
  check("cosf", a, c, [](double x) { return std::cos(x); }, 1);
}

TEST_CASE("mathlib: sinf and cosf for 823550 <= |x| < 1.3e7 (the 8-bit-piece reduction), 0 beyond", "[runtime][mathlib]") {
  Lcg r{45};
  std::vector<uint32_t> mid, huge = {kLargest, kMostNegative, single(1.32e7), single(-1e9), single(3e20)};
  while (mid.size() < 600) mid.push_back(random_single(r, 19.65, 23.6, true));
  for (int i = 0; i < 200; ++i) mid.push_back(single(((1u << 19) + r.next() % (7u << 20)) * M_PI / 2));
  const auto s = run_unary("sinf", mid), c = run_unary("cosf", mid);
  check("sinf (large x)", mid, s, [](double x) { return std::sin(x); }, 1);
  check("cosf (large x)", mid, c, [](double x) { return std::cos(x); }, 1);
  for (uint32_t w : run_unary("sinf", huge)) CHECK(w == kZero);
  for (uint32_t w : run_unary("cosf", huge)) CHECK(w == kZero);
}

TEST_CASE("mathlib: expf within 1 ulp, overflow saturates, underflow gives 0", "[runtime][mathlib]") {
  Lcg r{55};
  std::vector<uint32_t> a = {kZero, single(1), single(-1), single(1e-20), single(-1e-20), single(88.72), single(-87.3),
                             single(-88.0), single(0.5 * M_LN2), single(-0.5 * M_LN2)};
  while (a.size() < 1500) a.push_back(single(177 * r.uniform() - 88.3));
  while (a.size() < 3000) a.push_back(random_single(r, -30, 2, true));
  const auto q = run_unary("expf", a);
  check("expf", a, q, [](double x) { return std::exp(x); }, 1);
  const std::vector<uint32_t> big = {single(88.73), single(89), single(1000), kLargest};
  for (uint32_t w : run_unary("expf", big)) CHECK(w == kLargest);
  const std::vector<uint32_t> tiny = {single(-88.8), single(-100), single(-1000), kMostNegative};
  for (uint32_t w : run_unary("expf", tiny)) CHECK(w == kZero);
  CHECK(run_unary("expf", {kZero})[0] == single(1));
}

TEST_CASE("mathlib: atan2f within 1 ulp in all four quadrants, zeros and axes", "[runtime][mathlib]") {
  Lcg r{66};
  std::vector<uint32_t> y, x;
  const double axis[][2] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0}, {0, 0}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}, {3e38, 3e38},
                            {-3e38, 1e-38}, {1e-38, -3e38}};
  for (const auto& p : axis) { y.push_back(single(p[0])); x.push_back(single(p[1])); }
  while (y.size() < 2000) {  // ratios from 2^-30 to 2^30, every sign
    const double e = 40 * r.uniform() - 20;
    y.push_back(random_single(r, e - 15, e + 15, true));
    x.push_back(random_single(r, e - 15, e + 15, true));
  }
  while (y.size() < 3000) {  // near the octant boundaries |y| = |x| tan(k pi/8)
    const double t = std::tan((1 + (r.next() % 3)) * M_PI / 8) * (1 + (r.uniform() - 0.5) * 1e-5);
    const double xs = std::exp2(60 * r.uniform() - 30) * ((r.next() & 1) ? -1 : 1);
    y.push_back(single(xs * t * ((r.next() & 1) ? -1 : 1)));
    x.push_back(single(xs));
  }
  const auto q = run_calls(kDecl, "atan2f(fa[i], fb[i])", y, x);
  int64_t worst = 0;
  int exact = 0;
  double worst_exact = 0;
  for (size_t i = 0; i < y.size(); ++i) {
    const double yy = value(y[i]), xx = value(x[i]);
    const double e = std::atan2(yy, xx);
    const uint32_t want = single(e);
    const int64_t d = ulp_distance(q[i], want);
    INFO("atan2f(" << yy << ", " << xx << ") = " << value(q[i]) << ", libm " << value(want) << ": " << d << " ulp");
    CHECK(d <= 1);
    worst = std::max(worst, d);
    if (std::fabs(e) > 1e-37) {
      CHECK(ulps_from_exact(q[i], e) <= 1.0);
      worst_exact = std::max(worst_exact, ulps_from_exact(q[i], e));
    }
    exact += d == 0;
  }
  std::printf("atan2f: worst %lld ulp from the rounded libm value, %.3f ulp from the exact; %d of %zu correctly rounded\n",
              static_cast<long long>(worst), worst_exact, exact, y.size());
}

TEST_CASE("mathlib: fabsf is exact, -2^128 saturates to the largest single", "[runtime][mathlib]") {
  Lcg r{77};
  std::vector<uint32_t> a = {kZero, kSmallest, kLargest, kLeastNegative, single(-1), single(-2), single(-0.75)};
  while (a.size() < 500) a.push_back(r.next() | (r.next() & 1 ? 0 : 0x800000u));
  for (auto& w : a) if ((w >> 24) == 0x80u) w = kZero;
  a.push_back(kMostNegative);
  const auto q = run_unary("fabsf", a);
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    INFO(value(a[i]));
    CHECK(q[i] == single(std::fabs(value(a[i]))));
  }
  CHECK(q.back() == kLargest);
}

TEST_CASE("mathlib: the headers compile and link the library only when used", "[runtime][mathlib]") {
  const std::string with = "#include <math.h>\n#include <string.h>\nfloat f = 2.0;\n"
                           "int main(void) { return sqrtf(f) > 1.41 && sqrt(f) < 1.42 && fabs(-f) == 2 ? 0 : 1; }\n";
  c30::cc::Options o;
  auto b1 = c30::cc::build_program({{"with.c", with}}, o);
  for (const auto& d : b1.diagnostics.all()) UNSCOPED_INFO(c30::format_diagnostic(d));
  REQUIRE(b1.executable);
  CHECK(b1.executable->find_symbol("_sqrtf") != nullptr);
  CHECK(b1.executable->find_symbol("_fabsf") != nullptr);
  CHECK(b1.executable->find_symbol("_sinf") == nullptr);  // one module per function family
  CHECK(b1.executable->find_symbol("_memcpy") == nullptr);
  CHECK(run_c(with).exit_code == 0);
  auto b2 = c30::cc::build_program({{"without.c", "int main(void) { return 0; }\n"}}, o);
  REQUIRE(b2.executable);
  CHECK(b2.executable->find_symbol("_sqrtf") == nullptr);
}

TEST_CASE("mathlib: memcpy and memset touch exactly n words", "[runtime][mathlib]") {
  // each length: copy into a zeroed window with guards, fill another; main checks.
  const std::string src = R"(
typedef unsigned size_t;
void *memcpy(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);
int from[40], to[44], fill[44];
int main(void) {
  int lens[7] = {0, 1, 2, 3, 5, 17, 40};
  int k, i;
  for (i = 0; i < 40; i++) from[i] = 1000 + i * 7;
  for (k = 0; k < 7; k++) {
    int n = lens[k];
    for (i = 0; i < 44; i++) { to[i] = -1; fill[i] = -1; }
    if (memcpy(to + 2, from, n) != to + 2) return 100 + k;
    if (memset(fill + 2, 0x12345678, n) != fill + 2) return 200 + k;
    for (i = 0; i < 44; i++) {
      int in = i >= 2 && i < n + 2;
      if (to[i] != (in ? from[i - 2] : -1)) return 300 + k;
      if (fill[i] != (in ? 0x12345678 : -1)) return 400 + k;
    }
  }
  return 0;
}
)";
  for (int level : {0, 1, 2}) {
    const Outcome o = run_c(src, level);
    INFO(o.log);
    CHECK(o.built);
    CHECK(o.exit_code == 0);
  }
}
