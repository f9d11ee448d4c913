// Reading a whole input file, or saying why it cannot be read: the tools'
// common answer to a missing file, a directory or an unreadable one (a
// directory opens as a stream on Linux and then fails, or throws, mid-read).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace c30::diag {

// The file's bytes, or nullopt with `why` set ("no such file", "is a
// directory", "not a regular file", "cannot read it: <reason>").
std::optional<std::string> read_input_file(const std::string& path, std::string& why);

// Empty if `path` names a regular file that can be opened, else why not.
std::string unreadable_reason(const std::string& path);

// A file a tool reads or writes, and what it is to the tool ("the input").
struct NamedPath {
  std::string path;
  std::string role;
};
// Empty unless writing `output` would overwrite one of `others` (the same
// file: by identity when both exist, else by their normalised paths), else
// "'OUTPUT' is also ROLE": the tools refuse to write over their own inputs
// or to write two outputs into one file. Empty paths and "-" never clash.
std::string same_file_conflict(const std::string& output, const std::vector<NamedPath>& others);

}  // namespace c30::diag
