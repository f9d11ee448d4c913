#include "asm/listing.hpp"

#include <cstdio>

namespace c30::as {
namespace {

void row(std::string& out, const char* number, char include_mark, const char* offset, const char* word, char mark,
         const std::string& text) {
  char prefix[64];
  std::snprintf(prefix, sizeof prefix, "%5s%c %6s %8s%c ", number, include_mark, offset, word, mark);
  std::string line = prefix;
  line += text;
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
  out += line;
  out += '\n';
}

}  // namespace

std::string render_listing(const Program& program) {
  std::string out = "c30as listing of " + (program.files.empty() ? std::string("<input>") : program.files[0]);
  if (!program.title.empty()) out += ": " + program.title;
  out += "\n\n";
  out += " LINE  OFFSET WORD       SOURCE\n";
  for (const ListingRow& r : program.listing) {
    if (!r.listed) continue;
    char number[16], offset[16], word[16];
    std::snprintf(number, sizeof number, "%u", r.line);
    const char include_mark = r.file != 0 ? '+' : ' ';
    if (r.has_offset) std::snprintf(offset, sizeof offset, "%06X", r.offset & 0xFFFFFFu);
    else offset[0] = '\0';
    if (r.words.empty()) {
      row(out, number, include_mark, offset, "", ' ', r.text);
      continue;
    }
    for (std::size_t i = 0; i < r.words.size(); ++i) {
      std::snprintf(word, sizeof word, "%08X", r.words[i]);
      const char mark = r.relocated[i] ? '\'' : ' ';
      if (i == 0) {
        row(out, number, include_mark, offset, word, mark, r.text);
      } else {
        std::snprintf(offset, sizeof offset, "%06X", (r.offset + static_cast<uint32_t>(i)) & 0xFFFFFFu);
        row(out, "", ' ', offset, word, mark, "");
      }
    }
  }
  return out;
}

}  // namespace c30::as
