#include "core/error.h"

#include <fmt/core.h>

#include <mutex>
#include <set>

namespace entropic {

namespace {

// "loc: kind: message" and the include chain below it.
std::string diagnostic(const FileLoc& loc, const char* kind, const std::string& message) {
  std::string text = fmt::format("{}: {}: {}", loc.to_string(), kind, message);
  for (const SourceFile* f = loc.file.get(); f && f->included_from.file;
       f = f->included_from.file.get())
    text += "\n  included from " + f->included_from.to_string();
  return text;
}

}  // namespace

std::string FileLoc::to_string() const {
  if (!file) return "<command line>";
  if (line <= 0) return file->path;
  if (column <= 0) return fmt::format("{}:{}", file->path, line);
  return fmt::format("{}:{}:{}", file->path, line, column);
}

std::string printable_word(const std::string& word) {
  std::string shown;
  for (char c : word) {
    auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) shown += fmt::format("\\x{:02x}", u);
    else shown += c;
  }
  return shown;
}

std::shared_ptr<const SourceFile> source_file(std::string path, FileLoc included_from) {
  return std::make_shared<const SourceFile>(SourceFile{std::move(path), std::move(included_from)});
}

SceneError::SceneError(const FileLoc& loc, const std::string& message)
    : std::runtime_error(diagnostic(loc, "error", message)), loc_(loc), message_(message) {}

void warning(const FileLoc& loc, const std::string& message) {
  static std::mutex mutex;
  static std::set<std::string> seen;
  std::string text = diagnostic(loc, "warning", message);
  std::lock_guard lock(mutex);
  // The texts shown are remembered to show each once; a bound keeps their memory (and the
  // terminal) bounded when a generated scene warns at every line, or a long-lived process (a
  // fuzzer) reads millions of inputs.
  if (seen.size() == kMaxDistinctWarnings) return;
  if (!seen.insert(text).second) return;
  fmt::print(stderr, "{}\n", text);
  if (seen.size() == kMaxDistinctWarnings)
    fmt::print(stderr, "warning: {} different warnings shown; no more will be\n",
               kMaxDistinctWarnings);
}

}  // namespace entropic
