// Loads a COFF executable into the emulated memory (what TI's evmload did):
// every loadable section's words at its load address.
#pragma once

#include <string>

#include "coff/coff.hpp"
#include "core/bus.hpp"

namespace c30::core {

struct LoadResult {
  bool ok = false;
  uint32_t entry = 0;      // from the optional header, else the reset vector
  bool has_entry = false;
  uint32_t words = 0;      // words written
  std::string error;       // the first word that could not be placed
};

// Why `file` cannot be run at all (an object file, not linked), or "" if it
// is an executable. load() refuses such a file with this message.
std::string not_runnable(const coff::File& file);

LoadResult load(const coff::File& file, Bus& bus);

}  // namespace c30::core
