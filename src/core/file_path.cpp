#include "core/file_path.h"

#include "core/gzip.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>

namespace entropic {

std::string resolve_path(const std::string& search_directory, const std::string& name) {
  std::filesystem::path p(name);
  if (p.is_absolute() || search_directory.empty()) return name;
  return (std::filesystem::path(search_directory) / p).lexically_normal().string();
}

namespace {
std::mutex input_files_mutex;  // meshes and textures load in parallel
// Each path once: a texture or include read many times (or a fuzzer's input file read millions
// of times) is one entry.
std::set<std::string>& input_file_set() {
  static std::set<std::string> set;
  return set;
}
}  // namespace

void note_input_file(const std::string& path) {
  std::lock_guard<std::mutex> lock(input_files_mutex);
  input_file_set().insert(path);
}

std::vector<std::string> input_files() {
  std::lock_guard<std::mutex> lock(input_files_mutex);
  return {input_file_set().begin(), input_file_set().end()};
}

std::string read_file(const std::string& path) {
  note_input_file(path);
  auto fail = [](const std::string& reason) { throw FileReadError(reason); };
  // A directory opens as a stream on Linux and fails only on the first read, with a message
  // from the library that names neither the file nor the cause.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail("it is a directory");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail(std::strerror(errno));
  std::streamoff size = in.tellg();
  if (size < 0) fail("its size cannot be read");
  std::string text(size_t(size), '\0');
  in.seekg(0);
  if (!in.read(text.data(), std::streamsize(size))) fail("the read stopped early");
  if (is_gzip_name(path)) return gunzip(text);
  return text;
}

std::string temporary_path(const std::string& path) {
  std::filesystem::path p(path);
  return (p.parent_path() /
          fmt::format("{}.tmp-{}{}", p.stem().string(), getpid(), p.extension().string()))
      .string();
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string temp = temporary_path(path);
  std::error_code ec;
  {
    std::ofstream out(temp, std::ios::binary);
    if (out && out.write(text.data(), std::streamsize(text.size())) && out.flush()) {
      out.close();
      std::filesystem::rename(temp, path, ec);
      if (!ec) return;
    }
  }
  const std::string reason = ec ? ec.message() : std::strerror(errno);
  std::filesystem::remove(temp, ec);
  throw std::runtime_error(fmt::format("cannot write '{}': {}", path, reason));
}

void check_folder_writable(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  std::string reason;
  if (!std::filesystem::is_directory(folder, ec))
    reason = fmt::format("the folder '{}' does not exist", folder.string());
  else if (access(folder.c_str(), W_OK) != 0)
    reason = fmt::format("the folder '{}' is not writable", folder.string());
  else
    return;
  throw std::runtime_error(fmt::format("cannot write '{}': {}", path, reason));
}

}  // namespace entropic
