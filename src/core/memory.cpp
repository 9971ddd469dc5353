#include "core/memory.h"

#include <fmt/format.h>
#include <unistd.h>

namespace entropic {

double physical_memory_bytes() {
  long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page_size > 0 ? double(pages) * double(page_size) : 0;
}

std::optional<std::string> memory_shortfall(double bytes) {
  constexpr double kUsable = 0.8, kGiB = double(1 << 30);
  double available = physical_memory_bytes();
  if (available <= 0 || bytes <= kUsable * available) return std::nullopt;
  return fmt::format("about {:.1f} GiB, more than this machine's {:.1f} GiB allow", bytes / kGiB,
                     available / kGiB);
}

void throw_out_of_memory(const FileLoc& loc, const std::string& what) {
  throw_error(loc, "out of memory while {}", what);
}

}  // namespace entropic
