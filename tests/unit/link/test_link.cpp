// The linker: command-file parsing, placement, symbol resolution and every
// relocation type of the convention in emu/link/linker.hpp. Objects are built
// by hand here so the linker is tested apart from the assembler; expected
// words are worked out from the convention.
#include <catch2/catch.hpp>

#include "link/command_file.hpp"
#include "link/linker.hpp"

namespace coff = c30::coff;
namespace lk = c30::link;

namespace {

coff::Section section(const std::string& name, std::vector<uint32_t> data, uint32_t type = coff::kStyText) {
  coff::Section s;
  s.name = name;
  s.size = static_cast<uint32_t>(data.size());
  s.data = std::move(data);
  s.flags = type;
  return s;
}

coff::Symbol sym(const std::string& name, int32_t value, int16_t sec, uint8_t cls = coff::kClassExternal) {
  return coff::Symbol{name, value, sec, 0, cls, {}, {}};
}

const char* kMap = R"(
/* a small map */
MEMORY {
  VECS: origin = 0, length = 0x40
  PROG (RX): org = 0x1000, len = 0x100
  RAM0: o = 0x809800, l = 0x400
}
SECTIONS {
  .text: > PROG
  .data: {} > RAM0
  .bss:  > RAM0
  .vectors: > 0x0
}
)";

const coff::Section* find(const coff::File& f, const std::string& name) {
  for (const auto& s : f.sections) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("command file parsing", "[link]") {
  c30::DiagnosticList d;
  const auto cf = lk::parse_command_file(kMap, "map.cmd", d);
  REQUIRE_FALSE(d.has_errors());
  REQUIRE(cf.memory.size() == 3);
  CHECK(cf.memory[1].name == "PROG");
  CHECK(cf.memory[1].origin == 0x1000u);
  CHECK(cf.memory[1].length == 0x100u);
  REQUIRE(cf.sections.size() == 4);
  CHECK(cf.sections[0].region == "PROG");
  CHECK(cf.sections[3].address == 0u);
}

TEST_CASE("command file errors say file:line:col", "[link]") {
  c30::DiagnosticList d;
  lk::parse_command_file("MEMORY {\n  RAM: origin = 0x10 length = 4\n}\n", "bad.cmd", d);
  REQUIRE(d.has_errors());
  const auto& e = d.all().front();
  CHECK(e.where.file == "bad.cmd");
  CHECK(e.where.line == 2u);
  CHECK(e.where.column == 22u);
  CHECK(e.message.find("expected ','") != std::string::npos);

  c30::DiagnosticList d2;
  lk::parse_command_file("SECTIONS { .text: > NOWHERE }", "x.cmd", d2);
  REQUIRE(d2.has_errors());
  CHECK(d2.all().front().message.find("unknown region 'NOWHERE'") != std::string::npos);
}

TEST_CASE("two objects: placement, globals and every relocation type", "[link]") {
  // a.obj: .text = [BR far, LDP table, LDI @table,R0, BU local_b(other obj), .word table+2]
  coff::File a;
  a.sections = {section(".text", {0x60000000, 0x50700000, 0x08200000, 0x6A00FFFC, 0x00000002})};
  a.sections[0].relocations = {
      {0, 1, coff::kRelRel24},      // BR far          -> far's address
      {1, 2, coff::kRelPartMs8},    // LDP table       -> bits 23-16 of table
      {2, 2, coff::kRelPartLs16},   // @table          -> low 16 bits
      {3, 1, coff::kRelPcrWord},    // BU far: field = -(3 + 1) = 0xFFFC
      {4, 2, coff::kRelLong},       // .word table+2
  };
  a.symbols = {sym("start", 0, 1), sym("far", 0, coff::kSectionUndefined), sym("table", 0, coff::kSectionUndefined)};
  // b.obj: .text = [NOP, NOP, far: NOP], .data = [table: 1, 2, 3]
  coff::File b;
  b.sections = {section(".text", {0x0C800000, 0x0C800000, 0x0C800000}),
                section(".data", {1, 2, 3}, coff::kStyData)};
  b.symbols = {sym("far", 2, 1), sym("table", 0, 2)};

  lk::Options opt;
  opt.command_file = kMap;
  auto r = lk::link({{"a.obj", a}, {"b.obj", b}}, opt);
  for (const auto& d : r.diagnostics.all()) UNSCOPED_INFO(c30::format_diagnostic(d));
  REQUIRE(r.executable);
  const coff::File& exe = *r.executable;
  const coff::Section* text = find(exe, ".text");
  const coff::Section* data = find(exe, ".data");
  REQUIRE(text);
  REQUIRE(data);
  CHECK(text->run_address == 0x1000u);  // a's .text at 0x1000..0x1004, b's at 0x1005..0x1007
  CHECK(data->run_address == 0x809800u);
  // far = 0x1005 + 2 = 0x1007; table = 0x809800.
  CHECK(text->data[0] == 0x60001007u);
  CHECK(text->data[1] == 0x50700080u);
  CHECK(text->data[2] == 0x08209800u);
  // BU at 0x1003 to 0x1007: 0x1007 - (0x1003 + 1) = 3.
  CHECK(text->data[3] == 0x6A000003u);
  CHECK(text->data[4] == 0x00809802u);
  CHECK(text->data[5] == 0x0C800000u);
  CHECK(data->data == std::vector<uint32_t>{1, 2, 3});
  REQUIRE(exe.optional_header);
  CHECK(exe.optional_header->entry == 0x1000u);  // "start"
  CHECK(exe.find_symbol("far")->value == 0x1007);
}

TEST_CASE("link errors are reported, not written", "[link]") {
  coff::File a;
  a.sections = {section(".text", {0x60000000})};
  a.sections[0].relocations = {{0, 0, coff::kRelRel24}};
  a.symbols = {sym("missing", 0, coff::kSectionUndefined)};
  lk::Options opt;
  opt.command_file = kMap;
  auto r = lk::link({{"a.obj", a}}, opt);
  CHECK_FALSE(r.executable);
  REQUIRE(r.diagnostics.has_errors());
  CHECK(r.diagnostics.all().front().message.find("undefined symbol 'missing'") != std::string::npos);

  coff::File big;
  big.sections = {section(".text", std::vector<uint32_t>(0x101, 0))};
  auto r2 = lk::link({{"big.obj", big}}, opt);
  CHECK_FALSE(r2.executable);
  CHECK(r2.diagnostics.all().front().message.find("does not fit in region 'PROG'") != std::string::npos);

  coff::File d1, d2;
  d1.sections = d2.sections = {section(".text", {0})};
  d1.symbols = d2.symbols = {sym("dup", 0, 1)};
  auto r3 = lk::link({{"d1.obj", d1}, {"d2.obj", d2}}, opt);
  CHECK_FALSE(r3.executable);
  CHECK(r3.diagnostics.all().front().message.find("'dup' is defined here and in d1.obj") != std::string::npos);

  coff::File far;
  far.sections = {section(".text", {0x6A000000 | 0xFFFF})};
  far.sections[0].relocations = {{0, 0, coff::kRelPcrWord}};
  far.symbols = {sym("there", 0, coff::kSectionUndefined)};
  coff::File there;
  there.sections = {section(".data", {0}, coff::kStyData)};
  there.symbols = {sym("there", 0, 1)};
  auto r4 = lk::link({{"far.obj", far}, {"there.obj", there}}, opt);  // 0x1000 -> 0x809800
  CHECK_FALSE(r4.executable);
  CHECK(r4.diagnostics.all().front().message.find("does not fit in 16 bits") != std::string::npos);

  // Two regions over the same words: a warning at the second; the sections placed in them
  // collide, an error at the rule of the later one, naming both regions.
  coff::File two;
  two.sections = {section(".text", {0x0C800000}), section(".data", {1}, coff::kStyData)};
  lk::Options overlap;
  overlap.command_file_name = "o.cmd";
  overlap.command_file =
      "MEMORY {\n  ROM: origin = 0x809800, length = 0x100\n  RAM: origin = 0x809800, length = 0x400\n}\n"
      "SECTIONS {\n  .text: > ROM\n  .data: > RAM\n}\n";
  auto r5 = lk::link({{"two.obj", two}}, overlap);
  CHECK_FALSE(r5.executable);
  std::vector<std::string> said;
  for (const auto& d : r5.diagnostics.all()) said.push_back(c30::format_diagnostic(d));
  CHECK(said == std::vector<std::string>{
                    "o.cmd:3:3: warning: region 'RAM' overlaps region 'ROM' (defined at o.cmd:2)",
                    "o.cmd:7:3: error: sections '.text' (in region 'ROM') and '.data' (in region 'RAM') overlap at "
                    "0x809800"});
}

TEST_CASE("a section placed twice in SECTIONS is an error at the second rule", "[link]") {
  c30::DiagnosticList d;
  lk::parse_command_file("MEMORY { RAM: origin = 0x809800, length = 0x400 }\nSECTIONS {\n  .text: > RAM\n"
                         "  .text: > RAM\n}\n",
                         "twice.cmd", d);
  REQUIRE(d.has_errors());
  CHECK(c30::format_diagnostic(d.all().front()) == "twice.cmd:4:3: error: section '.text' is already placed at twice.cmd:3");
}

TEST_CASE("default map and entry rules", "[link]") {
  coff::File a;
  a.sections = {section(".text", {0x0C800000, 0x0C800000}), section(".bss", {}, coff::kStyBss)};
  a.sections[1].size = 8;
  a.symbols = {sym("_c_int00", 1, 1), sym("start", 0, 1), sym("buf", 0, 2, coff::kClassStatic)};
  auto r = lk::link({{"a.obj", a}}, {});
  REQUIRE(r.executable);
  CHECK(find(*r.executable, ".text")->run_address == 0x40u);
  CHECK(find(*r.executable, ".bss")->run_address == 0x809C00u);
  CHECK(r.executable->optional_header->entry == 0x41u);  // _c_int00 wins over start
  CHECK(r.executable->find_symbol("buf")->value == 0x809C00);

  lk::Options opt;
  opt.entry = "nosuch";
  auto r2 = lk::link({{"a.obj", a}}, opt);
  CHECK_FALSE(r2.executable);
}

TEST_CASE("command-file numbers stay inside the 24-bit address space", "[link]") {
  // origin = 0x40 + 0xFFFFFFFF wrapped to 0x3F and placed .text there (found by a fuzzing review).
  const auto first_error = [](const std::string& text) {
    c30::DiagnosticList d;
    lk::parse_command_file(text, "w.cmd", d);
    std::vector<std::string> said;
    for (const auto& e : d.all()) said.push_back(c30::format_diagnostic(e));
    return said;
  };
  const std::string msg = "error: value outside the 24-bit address space (an address, length or alignment from 0 to 0x1000000)";
  CHECK(first_error("MEMORY { A: origin = 0x40+0xFFFFFFFF, length = 100 }\nSECTIONS { .text: > A }") ==
        std::vector<std::string>{"w.cmd:1:22: " + msg});  // one error: the rest is still read
  CHECK(first_error("MEMORY { A: origin = 0x40-0x41, length = 100 }\nSECTIONS { .text: > A }") ==
        std::vector<std::string>{"w.cmd:1:22: " + msg});
  CHECK(first_error("MEMORY { A: origin = 0x40, length = 100 }\nSECTIONS { .text: > A, align = 0x80000000 }") ==
        std::vector<std::string>{"w.cmd:2:32: " + msg});
  CHECK(first_error("SECTIONS { .text: > 0x1000040 }") == std::vector<std::string>{"w.cmd:1:21: " + msg});
  CHECK(first_error("MEMORY { A: origin = 0x809800 + 0x100, length = 0x1000000 - 0x809900 }\nSECTIONS { .text: > A }").empty());
}

TEST_CASE("sections without a rule follow a fixed-address .text rule", "[link]") {
  // With '.text: > 0x100' every unnamed section was placed at 0x100 too (overlap errors).
  coff::File two;
  two.sections = {section(".text", {0x0C800000, 0x0C800000}), section(".data", {1, 2, 3}, coff::kStyData),
                  section(".bss", {}, coff::kStyBss)};
  two.sections[2].size = 4;
  lk::Options fixed;
  fixed.command_file = "SECTIONS { .text: > 0x100 }";
  const auto r = lk::link({{"two.obj", two}}, fixed);
  REQUIRE(r.executable);
  CHECK(find(*r.executable, ".text")->run_address == 0x100u);
  CHECK(find(*r.executable, ".data")->run_address == 0x102u);
  CHECK(find(*r.executable, ".bss")->run_address == 0x105u);
}
