#include "diag/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace c30::diag {

std::string unreadable_reason(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec || !fs::exists(s)) return "no such file";
  if (fs::is_directory(s)) return "is a directory";
  if (!fs::is_regular_file(s) && !fs::is_fifo(s) && !fs::is_character_file(s)) return "not a regular file";
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::string("cannot read it: ") + std::strerror(errno);
  return "";
}

std::string same_file_conflict(const std::string& output, const std::vector<NamedPath>& others) {
  namespace fs = std::filesystem;
  if (output.empty() || output == "-") return "";
  std::error_code ec;
  const fs::path out_normal = fs::weakly_canonical(output, ec);
  for (const NamedPath& other : others) {
    if (other.path.empty() || other.path == "-") continue;
    std::error_code e1, e2;
    bool same = fs::exists(output, e1) && fs::exists(other.path, e2) && fs::equivalent(output, other.path, ec);
    if (!same) {
      std::error_code e3;
      const fs::path other_normal = fs::weakly_canonical(other.path, e3);
      same = !e3 && out_normal == other_normal;
    }
    if (same) return "'" + output + "' is also " + other.role + (other.path != output ? " ('" + other.path + "')" : "");
  }
  return "";
}

std::optional<std::string> read_input_file(const std::string& path, std::string& why) {
  why = unreadable_reason(path);
  if (!why.empty()) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();  // sets failbit instead of throwing on a read error
  if (in.bad()) {
    why = "cannot read it";
    return std::nullopt;
  }
  return text.str();
}

}  // namespace c30::diag
