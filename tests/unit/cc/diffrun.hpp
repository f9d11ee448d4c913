// Runs one generated program (diffgen.hpp) through c30cc and the emulator and
// compares every watched global word and main's value with the oracle's.
#pragma once

#include <cstdio>
#include <string>

#include "cc/compiler.hpp"
#include "diffgen.hpp"
#include "sim/machine.hpp"

namespace c30::cc::diff {

struct Verdict {
  bool pass = false;
  bool skipped = false;  // the oracle gave up (budget)
  std::string report;    // on failure: what differed, and the program
  uint64_t cycles = 0;
};

inline Verdict check(const Generated& g, int opt_level, uint64_t max_cycles = 400'000'000) {
  Verdict v;
  Model model;
  model.locals_in_memory = opt_level == 0;
  const Expected want = evaluate(g, model);
  if (!want.ok) { v.skipped = true; v.report = want.error; return v; }
  Options o;
  o.opt_level = opt_level;
  o.preprocess = false;
  o.source_comments = false;
  auto b = build_program({{"gen.c", g.source}}, o);
  auto fail = [&](const std::string& why) {
    v.report = "seed " + std::to_string(g.seed) + " -O" + std::to_string(opt_level) + ": " + why + "\n" + g.source;
    return v;
  };
  if (!b.executable) {
    std::string d;
    for (const auto& x : b.diagnostics.all()) d += format_diagnostic(x) + "\n";
    return fail("does not build:\n" + d);
  }
  sim::MachineConfig cfg;
  cfg.mode = sim::Mode::kFunctional;
  sim::Machine m(cfg);
  std::string error;
  if (!m.load(*b.executable, error)) return fail("does not load: " + error);
  const sim::RunEnd end = m.run_until(max_cycles);
  v.cycles = m.cycle();
  if (end != sim::RunEnd::kHalted) return fail("did not halt (run end " + std::to_string(static_cast<int>(end)) + ")");
  auto addr = [&](const std::string& name) {
    const coff::Symbol* s = b.executable->find_symbol(name);
    return s ? static_cast<uint32_t>(s->value) & 0xFFFFFFu : 0u;
  };
  std::string diffs;
  const auto rc = static_cast<int32_t>(m.bus().peek(addr("__c30_exit_code")));
  if (rc != want.exit_code) diffs += "main returned " + std::to_string(rc) + ", oracle " + std::to_string(want.exit_code) + "\n";
  for (size_t i = 0; i < g.watched.size(); ++i) {
    const uint32_t base = addr(g.watched[i].first);
    for (int k = 0; k < g.watched[i].second; ++k) {
      const uint32_t got = m.bus().peek(base + static_cast<uint32_t>(k));
      const uint32_t exp = want.words[i][static_cast<size_t>(k)];
      if (got != exp) {
        char line[160];
        std::snprintf(line, sizeof line, "%s[%d] = %08X, oracle %08X\n", g.watched[i].first.c_str(), k, got, exp);
        diffs += line;
      }
    }
  }
  if (!diffs.empty()) return fail(diffs + "assembly:\n" + b.assembly.front());
  v.pass = true;
  return v;
}

}  // namespace c30::cc::diff
