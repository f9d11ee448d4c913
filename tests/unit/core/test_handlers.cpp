// Every instruction-table row has exactly one execution handler.
#include <catch2/catch.hpp>

#include "core/handlers/exec_context.hpp"
#include "isa/instruction_table.hpp"

TEST_CASE("every semantics key has exactly one handler", "[core]") {
  for (const auto& row : c30::isa::instruction_table()) {
    INFO(row.mnemonic);
    CHECK(c30::core::handler_for(row.semantics) != nullptr);
    CHECK(c30::core::handler_binding_count(row.semantics) == 1u);
  }
  for (size_t k = 0; k < c30::isa::kSemanticsCount; ++k) {
    INFO(c30::isa::semantics_name(static_cast<c30::isa::Semantics>(k)));
    CHECK(c30::core::handler_binding_count(static_cast<c30::isa::Semantics>(k)) == 1u);
  }
}
