#include "asm/source_reader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "asm/lexer.hpp"

namespace c30::as {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kMaxIncludeDepth = 32;
// Includes can fan out (two .copy lines per file double the tree at every
// level): bound the total work, not only the depth.
constexpr size_t kMaxIncludedFiles = 1000;
constexpr size_t kMaxSourceLines = 1'000'000;

struct Reader {
  const std::vector<std::string>& include_dirs;
  const FileLoader& loader;
  DiagnosticList& diagnostics;
  SourceSet set;
  std::vector<std::string> stack;  // normalised paths of the files being read

  static std::string normalise(const std::string& path) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
    return ec ? fs::path(path).lexically_normal().string() : canonical.string();
  }

  // `.copy "name"` / `.include name` on this line: the file operand, or nullopt.
  static std::optional<std::pair<std::string, uint32_t>> include_operand(const std::string& line) {
    std::vector<Token> tokens;
    LexError error;
    if (!lex_line(line, tokens, error) || tokens.empty()) return std::nullopt;
    std::size_t i = 0;
    if (tokens[0].column == 1 && tokens[0].kind == TokenKind::kIdentifier && tokens[0].text[0] != '.') {
      i = 1;  // a label
      if (i < tokens.size() && tokens[i].is(":")) ++i;
    }
    if (i >= tokens.size() || tokens[i].kind != TokenKind::kIdentifier) return std::nullopt;
    if (!same_word(tokens[i].text, ".copy") && !same_word(tokens[i].text, ".include")) return std::nullopt;
    const uint32_t column = tokens[i].column;
    if (i + 1 >= tokens.size()) return std::make_pair(std::string(), column);
    const Token& operand = tokens[i + 1];
    if (operand.kind == TokenKind::kString) return std::make_pair(string_value(operand), operand.column);
    // An unquoted file name: everything up to the comment, trimmed.
    std::string name = line.substr(operand.column - 1);
    if (const auto semi = name.find(';'); semi != std::string::npos) name.erase(semi);
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.pop_back();
    return std::make_pair(name, operand.column);
  }

  std::optional<std::pair<std::string, std::string>> locate(const std::string& name, const std::string& includer) {
    std::vector<std::string> candidates;
    if (fs::path(name).is_absolute()) {
      candidates.push_back(name);
    } else {
      const fs::path dir = fs::path(includer).parent_path();
      candidates.push_back((dir / name).string());
      for (const auto& d : include_dirs) candidates.push_back((fs::path(d) / name).string());
      candidates.push_back(name);
    }
    for (const auto& c : candidates) {
      if (auto text = loader(c)) return std::make_pair(c, std::move(*text));
    }
    return std::nullopt;
  }

  void read(const std::string& path, std::string_view text, uint32_t depth) {
    const auto file = static_cast<uint32_t>(set.files.size());
    set.files.push_back(path);
    stack.push_back(normalise(path));
    uint32_t number = 0;
    for (std::string& line : split_lines(text)) {
      ++number;
      const auto operand = include_operand(line);
      set.lines.push_back({file, number, depth, std::move(line)});
      if (!operand) continue;
      const SourceLine& here = set.lines.back();
      const SourceLocation where{path, number, operand->second};
      if (operand->first.empty()) {
        diagnostics.error(where, "expected a file name after .copy/.include", here.text);
        continue;
      }
      auto found = locate(operand->first, path);
      if (!found) {
        diagnostics.error(where, "cannot open included file '" + operand->first + "'", here.text);
        continue;
      }
      const std::string normal = normalise(found->first);
      std::string chain;
      bool cycle = false;
      for (const auto& s : stack) {
        if (s == normal) cycle = true;
        if (cycle) chain += fs::path(s).filename().string() + " -> ";
      }
      if (cycle) {
        diagnostics.error(where, "include cycle: " + chain + fs::path(normal).filename().string(), here.text);
        continue;
      }
      if (depth + 1 >= kMaxIncludeDepth) {
        diagnostics.error(where, "includes nested more than " + std::to_string(kMaxIncludeDepth) + " deep", here.text);
        continue;
      }
      if (set.files.size() >= kMaxIncludedFiles || set.lines.size() >= kMaxSourceLines) {
        diagnostics.error(where, "more than " + std::to_string(kMaxIncludedFiles) + " included files or " +
                                     std::to_string(kMaxSourceLines) + " source lines in one assembly",
                          here.text);
        return;
      }
      read(found->first, found->second, depth + 1);
    }
    stack.pop_back();
  }
};

}  // namespace

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || text[i] == '\r') {
      lines.emplace_back(text.substr(start, i - start));
      if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      start = i + 1;
    }
  }
  if (start < text.size()) lines.emplace_back(text.substr(start));
  return lines;
}

FileLoader filesystem_loader() {
  return [](const std::string& path) -> std::optional<std::string> {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
}

SourceSet read_sources(const std::string& path, std::string_view text, const std::vector<std::string>& include_dirs,
                       const FileLoader& loader, DiagnosticList& diagnostics) {
  Reader reader{include_dirs, loader, diagnostics, {}, {}};
  reader.read(path, text, 0);
  return std::move(reader.set);
}

}  // namespace c30::as
