#include "image/exr_header.h"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace entropic {

namespace {

constexpr uint32_t kMagic = 20000630;        // 76 2f 31 01, little-endian
constexpr uint32_t kMultipartFlag = 0x1000;  // the version field's bit 12

bool read_u32(std::istream& in, uint32_t& value) {
  unsigned char bytes[4];
  if (!in.read(reinterpret_cast<char*>(bytes), 4)) return false;
  value = uint32_t(bytes[0]) | uint32_t(bytes[1]) << 8 | uint32_t(bytes[2]) << 16 |
          uint32_t(bytes[3]) << 24;
  return true;
}

// Reads a NUL-terminated string of at most 255 characters (OpenEXR's long-name limit).
bool read_name(std::istream& in, std::string& name) {
  name.clear();
  for (char ch; in.get(ch);) {
    if (ch == '\0') return true;
    if (name.size() == 255) return false;
    name += ch;
  }
  return false;
}

}  // namespace

void check_exr_attribute_sizes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;
  const std::streamoff file_size = in.tellg();
  in.seekg(0);
  uint32_t magic = 0, version = 0;
  if (!read_u32(in, magic) || magic != kMagic || !read_u32(in, version)) return;
  // A header is a list of attributes (name, type, byte count, value) ended by an empty name;
  // a multi-part file has one header per part, ended by an empty header.
  const bool multipart = version & kMultipartFlag;
  for (bool first_attribute = true;;) {
    std::string name, type;
    if (!read_name(in, name)) return;
    if (name.empty()) {
      if (!multipart || first_attribute) return;
      first_attribute = true;
      continue;
    }
    first_attribute = false;
    uint32_t size = 0;
    if (!read_name(in, type) || !read_u32(in, size)) return;
    const std::streamoff remaining = file_size - in.tellg();
    if (std::streamoff(size) > remaining)
      throw std::runtime_error(fmt::format(
          "cannot read image '{}': its OpenEXR attribute '{}' claims {} bytes, but only {} "
          "follow in the file",
          path, name, size, remaining));
    in.seekg(std::streamoff(size), std::ios::cur);
  }
}

}  // namespace entropic
