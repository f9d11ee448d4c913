// A human-readable map of a linked executable: sections and symbols by address.
#pragma once

#include <ostream>

#include "coff/coff.hpp"

namespace c30::link {

void write_map(std::ostream& out, const coff::File& executable);

}  // namespace c30::link
