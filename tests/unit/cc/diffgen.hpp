// Differential testing of c30cc: a seeded generator of random programs within
// the C subset (int and float arithmetic, arrays, loops, conditionals,
// switch, calls) and an oracle that runs the same program on the host with the
// C30's arithmetic (emu/arith). The oracle is an interpreter of the
// generator's own tree, not of c30cc's: the two share no code, so a bug in
// the compiler cannot hide in the reference.
//
// What the oracle models (docs/c-subset.md, "Float precision"):
//   * integers wrap at 32 bits; `/` and `%` truncate (divisors are kept positive);
//   * floats in registers are 40-bit extended values; every store to memory
//     (globals, arrays, and at -O0 every local) truncates to single (STF);
//     a float argument is pushed as a single (PUSHF);
//   * (int)f is `f >= 0 ? FIX(f) : -FIX(-f)`, (float)i is FLOAT (exact).
// The generator avoids what the subset leaves open: operations whose operands
// are all constants (c30cc folds those in IEEE single on the host), signed
// division by zero or by -1, out-of-range shift counts, unspecified evaluation
// order (functions called inside expressions write no global).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace c30::cc::diff {

struct Tree;  // the generated program as the oracle runs it (diffgen.cpp)

struct Generated {
  std::string source;  // the C program
  // Globals to compare after the run, with their word counts.
  std::vector<std::pair<std::string, int>> watched;
  uint64_t seed = 0;
  std::shared_ptr<const Tree> tree;
};

struct Model {
  bool locals_in_memory = false;  // -O0: every local variable lives in its frame slot
};

struct Expected {
  std::vector<std::vector<uint32_t>> words;  // per watched global
  int32_t exit_code = 0;
  bool ok = true;        // false: the oracle gave up (step budget)
  std::string error;
};

struct GenOptions {
  int functions = 4;     // helper functions besides main
  int max_stmts = 7;     // per block
  int max_depth = 4;     // expression depth
  std::string main_name = "main";  // another name when the program is wrapped (frozen tests)
};

Generated generate(uint64_t seed, const GenOptions& options = {});
Expected evaluate(const Generated& program, const Model& model);

// A self-checking tests/cc program: `g` (generated with main_name "gen_main")
// followed by a main that compares every watched word and gen_main's value
// with `want` and returns the number of the first mismatch.
std::string frozen_test(const Generated& g, const Expected& want);

}  // namespace c30::cc::diff
