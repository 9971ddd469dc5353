// Refusing work that cannot fit: sizes that come from input files (a film's resolution, an
// image's header) are checked against the machine's memory before anything is allocated, so
// that the error names the estimate instead of "std::bad_alloc".
#pragma once

#include <optional>
#include <string>

namespace entropic {

// This machine's physical memory in bytes, 0 where it cannot be read.
double physical_memory_bytes();

// Nothing when `bytes` fits (in 80% of the physical memory, leaving room for the rest of the
// process); otherwise "about X GiB, more than this machine's Y GiB allow", for an error that
// says what needed it.
std::optional<std::string> memory_shortfall(double bytes);

}  // namespace entropic
