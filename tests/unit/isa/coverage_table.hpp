// Renders the instruction table as the Markdown coverage table of docs/isa.md,
// so the document is generated from the one table and cannot drift from it.
#pragma once

#include <string>

namespace c30::isa::test {

std::string render_coverage_table();
std::string render_condition_table();
std::string render_indirect_table();

}  // namespace c30::isa::test
