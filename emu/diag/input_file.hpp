// Reading a whole input file, or saying why it cannot be read: the tools'
// common answer to a missing file, a directory or an unreadable one (a
// directory opens as a stream on Linux and then fails, or throws, mid-read).
#pragma once

#include <optional>
#include <string>

namespace c30::diag {

// The file's bytes, or nullopt with `why` set ("no such file", "is a
// directory", "not a regular file", "cannot read it: <reason>").
std::optional<std::string> read_input_file(const std::string& path, std::string& why);

// Empty if `path` names a regular file that can be opened, else why not.
std::string unreadable_reason(const std::string& path);

}  // namespace c30::diag
