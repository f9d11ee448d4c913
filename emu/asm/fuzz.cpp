#include "asm/fuzz.hpp"

#include <string>

#include "asm/assembler.hpp"
#include "asm/listing.hpp"
#include "asm/object_writer.hpp"

namespace c30::as {

int fuzz_assemble(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Options options;
  options.silicon_revision = 7;
  options.max_section_words = 1u << 16;  // keep every run fast
  // An include of any name sees the input itself once more (exercises cycle detection).
  options.loader = [&text](const std::string& path) -> std::optional<std::string> {
    if (path.find("fuzz") != std::string::npos) return text;
    return std::nullopt;
  };
  Result result = assemble_source(text, "fuzz.asm", options);
  const coff::File file = to_coff(result.program);
  (void)coff::write(file);
  (void)render_listing(result.program);
  for (const Diagnostic& d : result.diagnostics.all()) (void)format_diagnostic(d);
  // A single line through the fast path too.
  const auto newline = text.find('\n');
  (void)assemble_line(text.substr(0, newline), 0x100);
  return 0;
}

}  // namespace c30::as
