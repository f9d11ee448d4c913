// Per-line attribution (profile/profiler.hpp, c30run --profile-lines) on a
// program whose instruction counts per line are known by hand.
#include <catch2/catch.hpp>

#include <map>
#include <sstream>

#include "../core/run_program.hpp"
#include "coff/line_info.hpp"
#include "profile/profiler.hpp"

namespace {

// _work: line 10 once (2), the loop lines 11 (2) and 12 (1) four times each,
// line 13 once; `tail` follows it without lines, so it counts as _work's "(no line)".
const char* kProgram = R"(
        .global start, _work
        .text
start:  ldp   stk
        ldi   @stk, sp
        call  _work
        call  tail
        br    $
stk:    .word 0809f00h
        .file "w.c"
        .func _work
_work:
        .line 10
        ldi   0, r0
        ldi   4, r1
        .line 11
loop:   addi  2, r0
        subi  1, r1
        .line 12
        bnz   loop
        .line 13
        rets
        .endfunc
tail:   ldi   7, r2
        rets
)";

}  // namespace

TEST_CASE("per-line costs follow the code and add up to the function table", "[profile][lines]") {
  const auto mode = GENERATE(c30::sim::Mode::kFunctional, c30::sim::Mode::kCycle);
  const c30::coff::File exe = c30::test::build(kProgram);
  const auto decoded = c30::coff::read_line_table(exe);
  REQUIRE(decoded.error.empty());
  c30::sim::MachineConfig cfg;
  cfg.mode = mode;
  c30::sim::Machine m(cfg);
  c30::profile::Profiler profiler(exe, m, false);
  profiler.set_lines(decoded.table);
  m.set_observer(&c30::profile::Profiler::observe, &profiler);
  const auto run = c30::test::run(m, exe);
  REQUIRE(run.end == c30::sim::RunEnd::kHalted);
  REQUIRE(run.state.r[0].mantissa == 8);

  std::map<std::string, c30::profile::FunctionStats> rows;  // "line function"
  for (const auto& r : profiler.line_rows()) rows[r.line + " " + r.function] = r.stats;
  CHECK(rows.at("w.c:10 _work").instructions == 2);
  CHECK(rows.at("w.c:11 _work").instructions == 8);
  CHECK(rows.at("w.c:12 _work").instructions == 4);
  CHECK(rows.at("w.c:13 _work").instructions == 1);
  CHECK(rows.at("(no line) _work").instructions == 2);
  CHECK(rows.at("(no line) start").instructions >= 5);
  // Each function's rows add up to its function-table row.
  for (const auto& [name, f] : profiler.functions()) {
    c30::profile::FunctionStats sum;
    for (const auto& r : profiler.line_rows()) {
      if (r.function != name) continue;
      sum.cycles += r.stats.cycles;
      sum.instructions += r.stats.instructions;
      sum.stalls += r.stats.stalls;
    }
    INFO(name);
    CHECK(sum.cycles == f.cycles);
    CHECK(sum.instructions == f.instructions);
    CHECK(sum.stalls == f.stalls);
  }
  // The printed table has the rows in the same order.
  std::ostringstream out;
  profiler.write_line_profile(out);
  CHECK(out.str().rfind("line ", 0) == 0);
  CHECK(out.str().find("\nw.c:11 ") != std::string::npos);

  profiler.reset_counts();
  CHECK(profiler.line_rows().empty());
}
