// Source locations and the one error type that reaches the user: `file:line:col: error: ...`.
#pragma once

#include <fmt/format.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace entropic {

struct SourceFile;

// A position in a scene file. The file is shared among all tokens of that file.
struct FileLoc {
  std::shared_ptr<const SourceFile> file;  // null for the command line and defaults
  int line = 0;    // 1-based; 0 means "no position" (command line, defaults)
  int column = 0;  // 1-based

  std::string to_string() const;  // "file:line:col", "file:line", "file" or "<command line>"
};

// A file being read and where it was named, so that messages can show how it was reached.
struct SourceFile {
  std::string path;
  FileLoc included_from;  // the Include/Import or MGF `i`; no file for the main file
};

// Made once per file read (a file included twice gets two), then shared by its locations.
std::shared_ptr<const SourceFile> source_file(std::string path, FileLoc included_from = {});

// Anything wrong with the user's input. main() prints what() and exits with status 1: the
// "file:line:col: error: message" line, then one "  included from file:line:col" line per
// enclosing file, innermost first.
class SceneError : public std::runtime_error {
 public:
  SceneError(const FileLoc& loc, const std::string& message);
  const FileLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }

 private:
  FileLoc loc_;
  std::string message_;
};

// A word from an input file as a message shows it: control bytes (and DEL) as \xNN, so that
// a binary file's bytes cannot garble the terminal or hide in the message.
std::string printable_word(const std::string& word);

template <typename... Args>
[[noreturn]] void throw_error(const FileLoc& loc, fmt::format_string<Args...> f, Args&&... args) {
  throw SceneError(loc, fmt::format(f, std::forward<Args>(args)...));
}

// Prints "file:line:col: warning: message" and the include chain as SceneError does, on
// stderr (once per distinct text, and no more after kMaxDistinctWarnings texts).
inline constexpr size_t kMaxDistinctWarnings = 10000;
void warning(const FileLoc& loc, const std::string& message);

template <typename... Args>
void warn(const FileLoc& loc, fmt::format_string<Args...> f, Args&&... args) {
  warning(loc, fmt::format(f, std::forward<Args>(args)...));
}

}  // namespace entropic
