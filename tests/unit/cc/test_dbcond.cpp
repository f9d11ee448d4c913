// -O2 counted branching loops as DB (decrement_branches, firmware/cc/loops.cpp):
// `for (i = c0; i < c1; i++)` that RPTB refuses (an RPTB loop inside, a call)
// counts down an AR with DBD instead of i's compare and branch. Each case
// checks the emitted assembly and the program's result on the emulator.
#include "cc_test.hpp"

using namespace c30::cc::test;

namespace {


}  // namespace

TEST_CASE("dbcond: the outer loop around a RPTB loop counts down an AR", "[opt][dbcond]") {
  const char* src =
      "float m[4][4], v[4], mv[4];\n"
      "void matvec(void) { int i, j; for (i = 0; i < 4; i++) { float s = 0.0f; for (j = 0; j < 4; j++) s += m[i][j] * v[j]; mv[i] = s; } }\n"
      "int main(void) { int i, j; for (i = 0; i < 4; i++) { v[i] = (float)(i + 1); for (j = 0; j < 4; j++) m[i][j] = (float)(i - j); }\n"
      "  matvec(); return (mv[0] == -20.0f && mv[1] == -10.0f && mv[2] == 0.0f && mv[3] == 10.0f) ? 0 : 1; }\n";
  const std::string f = function_text(assembly_of(src, 2), "_matvec");
  INFO(f);
  CHECK(has(f, "\tLDI\t3,AR"));   // trips - 1
  CHECK(has(f, "\tDBD\tAR"));
  CHECK(!has(f, "CMPI"));         // i's compare is gone, and i with it (the pointers step)
  CHECK(!has(f, "\tBLT"));
  check_runs(src);
  // -O1 keeps the compare and branch
  const std::string f1 = function_text(assembly_of(src, 1), "_matvec");
  CHECK(!has(f1, "\tDB"));
  check_runs(src, {1});
}

TEST_CASE("dbcond: a loop with a call counts in a saved AR, its index stays right", "[opt][dbcond]") {
  // the body reads i, and i is read after the loop: both must see the index
  const char* src =
      "int acc[8];\n"
      "int f(int x) { return x * 3 + 1; }\n"
      "int main(void) { int i, s = 0;\n"
      "  for (i = 0; i < 8; i++) { acc[i] = f(i); s += i; }\n"
      "  if (i != 8) return 1; if (s != 28) return 2;\n"
      "  i = 0; while (i < 8) { if (acc[i] != i * 3 + 1) return 3 + i; i++; } return 0; }\n";
  const std::string f = function_text(assembly_of(src, 2), "_main");
  INFO(f);
  const size_t db = f.find("\tDBD\tAR");
  REQUIRE(db != std::string::npos);
  const std::string ar = f.substr(db + 5, 3);
  CHECK((ar == "AR4" || ar == "AR5" || ar == "AR6" || ar == "AR7"));  // live across the call: callee-saved
  CHECK(has(f, "\tPUSH\t" + ar + "\n"));
  CHECK(has(f, "\tLDI\t7," + ar + "\n"));
  const size_t top = f.rfind("\nL", db);  // the loop's label: no compare from there to the DB
  REQUIRE(top != std::string::npos);
  CHECK(!has(f.substr(top, db - top), "CMPI"));
  check_runs(src);
}

TEST_CASE("dbcond: break, continue and return leave a counted loop correctly", "[opt][dbcond]") {
  const char* src =
      "int n;\n"
      "void tick(void) { n++; }\n"
      "int first_big(int *p) { int i; for (i = 0; i < 6; i++) { tick(); if (p[i] > 10) return i; } return -1; }\n"
      "int main(void) { int i, a[6];\n"
      "  for (i = 0; i < 6; i++) a[i] = i * 5;\n"
      "  for (i = 0; i < 6; i++) { if (i == 4) break; tick(); }\n"
      "  if (n != 4 || i != 4) return 1;\n"
      "  for (i = 0; i < 6; i++) { if (i & 1) continue; tick(); }\n"
      "  if (n != 7 || i != 6) return 2;\n"
      "  if (first_big(a) != 3 || n != 11) return 3;\n"
      "  return 0; }\n";
  const std::string a = assembly_of(src, 2);
  INFO(a);
  CHECK(count(function_text(a, "_main"), "\tDB") >= 2);
  CHECK(has(function_text(a, "_first_big"), "\tDB"));
  check_runs(src);
}

TEST_CASE("dbcond: loops it must leave alone keep the compare", "[opt][dbcond]") {
  // i changed in the body; i's address taken; a bound known only at run time;
  // no trip at all
  const char* src =
      "int n, lim = 5;\n"
      "void tick(void) { n++; }\n"
      "void bump(int *p) { *p += 1; }\n"
      "int main(void) { int i, j;\n"
      "  for (i = 0; i < 8; i++) { tick(); i++; }\n"
      "  if (n != 4) return 1;\n"
      "  for (j = 0; j < 8; j++) { tick(); bump(&j); }\n"
      "  if (n != 8 || j != 8) return 2;\n"
      "  for (i = 0; i < lim; i++) tick();\n"
      "  if (n != 13) return 3;\n"
      "  lim = 0; for (i = 0; i < lim; i++) tick();\n"
      "  for (i = 3; i < 3; i++) tick();\n"
      "  if (n != 13) return 4;\n"
      "  return 0; }\n";
  const std::string f = function_text(assembly_of(src, 2), "_main");
  INFO(f);
  CHECK(!has(f, "\tDB"));
  CHECK(has(f, "CMPI\t8,R"));
  check_runs(src);
}

TEST_CASE("dbcond: with no AR free the count lives in the frame (SUBI, BGE)", "[opt][dbcond]") {
  // five loops around a call: four counters take AR4-AR7, the outermost the frame
  const char* src =
      "int n;\n"
      "void tick(void) { n++; }\n"
      "int main(void) { int a, b, c, d, e;\n"
      "  for (a = 0; a < 2; a++) for (b = 0; b < 3; b++) for (c = 0; c < 2; c++)\n"
      "    for (d = 0; d < 2; d++) for (e = 0; e < 3; e++) tick();\n"
      "  return n == 72 ? 0 : 1; }\n";
  const std::string f = function_text(assembly_of(src, 2), "_main");
  INFO(f);
  CHECK(count(f, "\tDB\tAR") == 4);
  CHECK(has(f, "\tSUBI\t1,R0\n\tCMPI\t0,R0\n\tBGE"));
  check_runs(src);
}
