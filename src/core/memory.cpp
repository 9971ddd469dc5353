#include "core/memory.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>

namespace entropic {

double physical_memory_bytes() {
  long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page_size > 0 ? double(pages) * double(page_size) : 0;
}

std::optional<std::string> memory_shortfall(double bytes) {
  constexpr double kUsable = 0.8, kGiB = double(1 << 30), kMiB = double(1 << 20);
  if (const char* limit = std::getenv("ENTROPIC_MEMORY_LIMIT_MB")) {
    char* end = nullptr;
    double megabytes = std::strtod(limit, &end);
    if (end == limit || *end != '\0' || !(megabytes > 0) || !std::isfinite(megabytes))
      throw std::runtime_error(fmt::format(
          "ENTROPIC_MEMORY_LIMIT_MB='{}' is not a positive number of megabytes", limit));
    if (bytes <= megabytes * kMiB) return std::nullopt;
    return fmt::format("about {:.1f} GiB, more than the {:.1f} GiB ENTROPIC_MEMORY_LIMIT_MB allows",
                       bytes / kGiB, megabytes * kMiB / kGiB);
  }
  double available = physical_memory_bytes();
  if (available <= 0 || bytes <= kUsable * available) return std::nullopt;
  return fmt::format("about {:.1f} GiB, more than this machine's {:.1f} GiB allow", bytes / kGiB,
                     available / kGiB);
}

void throw_out_of_memory(const FileLoc& loc, const std::string& what) {
  throw_error(loc, "out of memory while {}", what);
}

}  // namespace entropic
