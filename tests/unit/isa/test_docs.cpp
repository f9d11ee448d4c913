// docs/isa.md carries generated tables; this test fails when they drift from
// the instruction table. Regenerate with: C30_ISA_WRITE_DOCS=1 test_isa "[docs]"
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "coverage_table.hpp"

namespace {

const std::string kDocPath = std::string(C30_SOURCE_DIR) + "/docs/isa.md";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replaces the text between "<!-- BEGIN name -->\n" and "<!-- END name -->";
// returns false if the markers are missing.
bool replace_section(std::string& doc, const std::string& name, const std::string& body) {
  const std::string begin = "<!-- BEGIN " + name + " -->\n";
  const std::string end = "<!-- END " + name + " -->";
  const auto b = doc.find(begin);
  const auto e = doc.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b) return false;
  doc.replace(b + begin.size(), e - b - begin.size(), body);
  return true;
}

}  // namespace

TEST_CASE("docs/isa.md tables are generated from the instruction table", "[docs]") {
  const std::string doc = read_file(kDocPath);
  REQUIRE(!doc.empty());
  std::string expected = doc;
  REQUIRE(replace_section(expected, "GENERATED ISA TABLE", c30::isa::test::render_coverage_table()));
  REQUIRE(replace_section(expected, "GENERATED CONDITION TABLE", c30::isa::test::render_condition_table()));
  REQUIRE(replace_section(expected, "GENERATED INDIRECT TABLE", c30::isa::test::render_indirect_table()));
  if (std::getenv("C30_ISA_WRITE_DOCS") != nullptr && expected != doc) {
    std::ofstream(kDocPath) << expected;
    WARN("rewrote " << kDocPath);
    return;
  }
  CHECK(expected == doc);
}
