// Loading an executable: what the machine refuses instead of loading it wrongly.
#include <catch2/catch.hpp>

#include "coff/coff.hpp"
#include "sim/machine.hpp"

using namespace c30;

namespace {

coff::File image(uint32_t address, size_t words, uint32_t entry) {
  coff::File f;
  f.flags |= coff::kExecutable;
  coff::Section s;
  s.name = ".text";
  s.flags = coff::kStyText;
  s.load_address = s.run_address = address;
  s.data.assign(words, 0x0C800000u);  // NOP
  s.size = static_cast<uint32_t>(words);
  f.sections.push_back(s);
  f.optional_header = coff::OptionalHeader{};
  f.optional_header->entry = entry;
  return f;
}

std::string load_error(const coff::File& f) {
  sim::Machine m{sim::MachineConfig{}};
  std::string error;
  return m.load(f, error) ? "" : error;
}

}  // namespace

TEST_CASE("a section or entry point outside the 24-bit address space is refused, not masked", "[sim][load]") {
  // c30run ran such an image with its addresses masked (found by a fuzzing review).
  CHECK(load_error(image(0x000040, 10, 0x40)).empty());
  CHECK(load_error(image(0x1000040, 10, 0x40)) ==
        "section .text (0x1000040, 10 words) lies outside the C30's 24-bit address space");
  CHECK(load_error(image(0xFFFFFE, 10, 0x40)) ==  // would wrap to address 0
        "section .text (0xFFFFFE, 10 words) lies outside the C30's 24-bit address space");
  CHECK(load_error(image(0x000040, 10, 0x1000040)) == "entry point 0x1000040 lies outside the C30's 24-bit address space");
  CHECK(load_error(image(0x000040, 10, 0xFFFFFFFF)) == "entry point 0xFFFFFFFF lies outside the C30's 24-bit address space");
}
