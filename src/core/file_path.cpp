#include "core/file_path.h"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

namespace entropic {

std::string resolve_path(const std::string& search_directory, const std::string& name) {
  std::filesystem::path p(name);
  if (p.is_absolute() || search_directory.empty()) return name;
  return (std::filesystem::path(search_directory) / p).lexically_normal().string();
}

std::string temporary_path(const std::string& path) {
  std::filesystem::path p(path);
  return (p.parent_path() /
          fmt::format("{}.tmp-{}{}", p.stem().string(), getpid(), p.extension().string()))
      .string();
}

}  // namespace entropic
