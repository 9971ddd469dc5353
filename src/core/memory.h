// Refusing work that cannot fit: sizes that come from input files (a film's resolution, an
// image's header) are checked against the machine's memory before anything is allocated, so
// that the error names the estimate instead of "std::bad_alloc".
#pragma once

#include <new>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace entropic {

// This machine's physical memory in bytes, 0 where it cannot be read.
double physical_memory_bytes();

// Nothing when `bytes` fits (in 80% of the physical memory, leaving room for the rest of the
// process, or in ENTROPIC_MEMORY_LIMIT_MB megabytes when that is set: a job's share of a
// cluster node, or the fuzz targets' bound); otherwise "about X GiB, more than this machine's
// Y GiB allow", for an error that says what needed it. Throws std::runtime_error when
// ENTROPIC_MEMORY_LIMIT_MB is not a positive number.
std::optional<std::string> memory_shortfall(double bytes);

// Runs `make`; an allocation that fails in it (std::bad_alloc, or std::length_error from a
// container asked for more than it can hold) becomes "out of memory while WHAT" at `loc`, the
// directive that asked for the work.
[[noreturn]] void throw_out_of_memory(const FileLoc& loc, const std::string& what);
template <typename F>
auto reporting_out_of_memory(const FileLoc& loc, const std::string& what, F&& make) {
  try {
    return make();
  } catch (const std::bad_alloc&) {
    throw_out_of_memory(loc, what);
  } catch (const std::length_error&) {
    throw_out_of_memory(loc, what);
  }
}

}  // namespace entropic
