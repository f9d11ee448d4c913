// Fuzz target: the assembler (emu/asm/), through its own entry point
// c30::as::fuzz_assemble (emu/asm/fuzz.hpp): arbitrary bytes are assembled as a
// source file (an include of a name containing "fuzz" sees the input again),
// the object and the listing are written, every diagnostic is formatted, and
// the first line goes through assemble_line(). None of it may crash, hang or
// trip a sanitizer.
//
// On top of that, this target checks one property across modules: when the
// source assembles without errors, the COFF object the assembler writes must
// be readable by c30::coff::read (the linker's and loader's reader), with as
// many sections as the program has, and its line information (.func/.line)
// must decode (coff/line_info.hpp).
//
// Known issue A1 (docs/reliability.md): fuzz_assemble's loader answers every
// include path containing "fuzz" with the input itself, and the source reader
// bounds the include depth (32) but not the number of includes, so a source
// with two includes of distinct "fuzz" paths (' .copy "a/fuzz"' and
// ' .copy "b/fuzz"') expands 2^31 files and hangs. With C30_FUZZ_SKIP_KNOWN=1
// in the environment, inputs with more than one .copy/.include skip
// fuzz_assemble (the check below, whose loader finds no files, still runs).
//
// Built only when the c30_asm library exists (tests/fuzz/CMakeLists.txt).
#include <cstddef>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "asm/assembler.hpp"
#include "asm/fuzz.hpp"
#include "asm/object_writer.hpp"
#include "coff/coff.hpp"
#include "coff/line_info.hpp"
#include "fuzz_check.hpp"

namespace {

bool skip_known_issues() {
  static const bool skip = [] {
    const char* v = std::getenv("C30_FUZZ_SKIP_KNOWN");
    return v != nullptr && *v != '\0' && *v != '0';
  }();
  return skip;
}

// A1: how many times ".copy" or ".include" occurs, in any letter case.
int include_directives(std::string_view text) {
  int n = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '.') continue;
    for (std::string_view word : {std::string_view(".copy"), std::string_view(".include")}) {
      if (text.size() - i < word.size()) continue;
      bool same = true;
      for (size_t k = 1; k < word.size() && same; ++k) same = std::tolower(static_cast<unsigned char>(text[i + k])) == word[k];
      if (same) ++n;
    }
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (!skip_known_issues() || include_directives(text) <= 1) c30::as::fuzz_assemble(data, size);

  c30::as::Options options;
  options.silicon_revision = 7;
  options.loader = [](const std::string&) -> std::optional<std::string> { return std::nullopt; };
  const c30::as::Result result = c30::as::assemble_source(text, "fuzz.asm", options);
  if (!result.ok()) return 0;
  const c30::coff::File file = c30::as::to_coff(result.program);
  const std::vector<uint8_t> bytes = c30::coff::write(file);
  const c30::coff::ReadResult back = c30::coff::read(bytes);
  FUZZ_CHECK(back.file.has_value(), "an error-free assembly writes an object that coff::read rejects: " +
                                        back.error.message + " (at byte " + std::to_string(back.error.offset) + ")");
  FUZZ_CHECK(back.file->sections.size() == file.sections.size(), "the object read back has a different section count");
  // Line directives that assembled give line information the decoder accepts, one function per .func with lines.
  const c30::coff::LineTableResult lines = c30::coff::read_line_table(*back.file);
  FUZZ_CHECK(lines.error.empty(), "an error-free assembly writes line information the decoder rejects: " + lines.error);
  FUZZ_CHECK(lines.table.functions.size() == result.program.functions.size(), "line information lost a function");
  return 0;
}
