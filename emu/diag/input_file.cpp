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
