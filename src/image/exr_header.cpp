#include "image/exr_header.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace entropic {

namespace {

constexpr uint32_t kMagic = 20000630;        // 76 2f 31 01, little-endian
constexpr uint32_t kTiledFlag = 0x200;       // the version field's bit 9 (a single-part file)
constexpr uint32_t kMultipartFlag = 0x1000;  // the version field's bit 12

int32_t little_endian_i32(const unsigned char* bytes) {
  return int32_t(uint32_t(bytes[0]) | uint32_t(bytes[1]) << 8 | uint32_t(bytes[2]) << 16 |
                 uint32_t(bytes[3]) << 24);
}

bool read_u32(std::istream& in, uint32_t& value) {
  unsigned char bytes[4];
  if (!in.read(reinterpret_cast<char*>(bytes), 4)) return false;
  value = uint32_t(little_endian_i32(bytes));
  return true;
}

// Reads a NUL-terminated string of at most 255 characters (OpenEXR's long-name limit): false
// at the end of the file; a longer name is an error (OpenEXR's core library reports it and
// reads on from a byte inside it, where a mutated file can make any size of the next bytes).
bool read_name(std::istream& in, std::string& name, const std::string& path) {
  name.clear();
  for (char ch; in.get(ch);) {
    if (ch == '\0') return true;
    if (name.size() == 255)
      throw std::runtime_error(fmt::format(
          "cannot read image '{}': its OpenEXR header has a name or type longer than 255 "
          "characters", path));
    name += ch;
  }
  return false;
}

// The standard attributes' types and byte counts (0: any count), as OpenEXR's C++ library
// checks them: OpenImageIO's reader over the core library trusts them (a displayWindow of
// another type ended in a division by zero).
struct StandardAttribute {
  const char* name;
  const char* type;
  uint32_t size;
};
constexpr StandardAttribute kStandardAttributes[] = {
    {"channels", "chlist", 0},           {"compression", "compression", 1},
    {"dataWindow", "box2i", 16},         {"displayWindow", "box2i", 16},
    {"lineOrder", "lineOrder", 1},       {"pixelAspectRatio", "float", 4},
    {"screenWindowCenter", "v2f", 8},    {"screenWindowWidth", "float", 4},
    {"tiles", "tiledesc", 9},
};

// Scanlines per chunk for each compression code (NONE, RLE, ZIPS, ZIP, PIZ, PXR24, B44, B44A,
// DWAA, DWAB).
constexpr int kLinesPerChunk[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};

// What a part's chunk count follows from: its data window, tiles and compression.
struct ChunkLayout {
  int64_t width = 0, height = 0, tile_width = 0, tile_height = 0;
  int lines_per_chunk = 1;

  int64_t chunks() const {
    if (tile_width > 0)
      return ((width + tile_width - 1) / tile_width) * ((height + tile_height - 1) / tile_height);
    return (height + lines_per_chunk - 1) / lines_per_chunk;
  }
};

// Takes a standard attribute's value into `layout`; returns why the value cannot be used
// (a window whose maximum is below its minimum or wider than an int, a tile of no pixels),
// empty when it can.
std::string take_standard_value(const std::string& name, const unsigned char* value,
                                ChunkLayout& layout) {
  auto i32 = [&](int k) { return int64_t(little_endian_i32(value + 4 * k)); };
  if (name == "dataWindow" || name == "displayWindow") {
    int64_t width = i32(2) - i32(0) + 1, height = i32(3) - i32(1) + 1;
    if (width < 1 || height < 1 || width > INT32_MAX || height > INT32_MAX)
      return fmt::format("a window of {} x {} pixels", width, height);
    if (name == "dataWindow") {
      layout.width = width;
      layout.height = height;
    }
  } else if (name == "tiles") {
    if (i32(0) < 1 || i32(1) < 1) return fmt::format("tiles of {} x {} pixels", i32(0), i32(1));
    layout.tile_width = i32(0);
    layout.tile_height = i32(1);
  } else if (name == "compression" && value[0] < std::size(kLinesPerChunk)) {
    layout.lines_per_chunk = kLinesPerChunk[value[0]];
  }
  return "";
}

// Why a channel list cannot be read (empty when it can): entries of a NUL-terminated name of
// 1 to 255 characters, a pixel type (0 uint, 1 half, 2 float), a linear flag, three reserved
// bytes and x/y sampling of at least 1; the list ends with an empty name at its last byte.
// OpenEXR's C++ library checks this; its core library, which OpenImageIO reads through, takes
// mangled lists into allocations of hundreds of megabytes.
std::string channel_list_problem(const std::vector<unsigned char>& list) {
  size_t at = 0;
  for (int channel = 1;; ++channel) {
    const auto name_end = std::find(list.begin() + at, list.end(), '\0');
    if (name_end == list.end()) return "has no end";
    const size_t name_length = size_t(name_end - list.begin()) - at;
    if (name_length == 0)
      return at + 1 == list.size() ? "" : "has bytes after its end";
    if (name_length > 255) return fmt::format("has a channel name of {} characters", name_length);
    at += name_length + 1;
    if (list.size() - at < 16) return fmt::format("ends inside channel {}", channel);
    const int32_t pixel_type = little_endian_i32(&list[at]);
    const int32_t x_sampling = little_endian_i32(&list[at + 8]);
    const int32_t y_sampling = little_endian_i32(&list[at + 12]);
    if (pixel_type < 0 || pixel_type > 2)
      return fmt::format("gives channel {} the pixel type {}", channel, pixel_type);
    if (x_sampling < 1 || y_sampling < 1)
      return fmt::format("gives channel {} a sampling of {} x {}", channel, x_sampling, y_sampling);
    at += 16;
  }
}

}  // namespace

void check_exr_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;
  const std::streamoff file_size = in.tellg();
  in.seekg(0);
  uint32_t magic = 0, version = 0;
  if (!read_u32(in, magic) || magic != kMagic || !read_u32(in, version)) return;
  // A header is a list of attributes (name, type, byte count, value) ended by an empty name;
  // a multi-part file has one header per part, ended by an empty header.
  const bool multipart = version & kMultipartFlag;
  ChunkLayout layout;
  // The attributes a part's layout follows from, which OpenEXR requires of every header (its C++
  // library fills in defaults; its core library computes no chunking without a compression, and
  // OpenImageIO's reader over it then divides by zero).
  const char* const kRequired[] = {"channels", "compression", "dataWindow"};
  std::vector<std::string> missing(std::begin(kRequired), std::end(kRequired));
  for (bool first_attribute = true;;) {
    std::string name, type;
    if (!read_name(in, name, path)) return;
    if (name.empty()) {
      if (!first_attribute && !missing.empty())
        throw std::runtime_error(fmt::format(
            "cannot read image '{}': its OpenEXR header has no '{}' attribute, which OpenEXR "
            "requires", path, missing.front()));
      missing.assign(std::begin(kRequired), std::end(kRequired));
      if (!multipart && layout.height > 0) {
        // The chunk offset table (8 bytes a chunk) follows the header: the chunks the windows
        // and tiles imply must fit in the file (OpenEXR allocates the table from them).
        // (Up to 2^62 chunks, whose bytes may not fit in 64 bits.)
        const int64_t chunks = layout.chunks();
        const std::streamoff remaining = file_size - in.tellg();
        if (chunks > remaining / 8)
          throw std::runtime_error(fmt::format(
              "cannot read image '{}': its OpenEXR header implies {} chunks, whose offsets alone "
              "need {} bytes, but only {} follow the header",
              path, chunks,
              chunks > INT64_MAX / 8 ? std::string("more than 2^63") : std::to_string(8 * chunks),
              remaining));
      }
      if (!multipart || first_attribute) return;
      first_attribute = true;
      continue;
    }
    first_attribute = false;
    missing.erase(std::remove(missing.begin(), missing.end(), name), missing.end());
    uint32_t size = 0;
    if (!read_name(in, type, path) || !read_u32(in, size)) return;
    auto fail = [&](const std::string& why) {
      throw std::runtime_error(
          fmt::format("cannot read image '{}': its OpenEXR attribute '{}' {}", path, name, why));
    };
    const std::streamoff remaining = file_size - in.tellg();
    if (std::streamoff(size) > remaining)
      fail(fmt::format("claims {} bytes, but only {} follow in the file", size, remaining));
    const StandardAttribute* standard =
        std::find_if(std::begin(kStandardAttributes), std::end(kStandardAttributes),
                     [&](const StandardAttribute& a) { return name == a.name; });
    if (standard != std::end(kStandardAttributes)) {
      // OpenEXR's C++ library reads such a file as scanlines and ignores the tiles; its core
      // library takes them for tiles, and OpenImageIO's reader over it then reads scanlines in
      // chunks of no scanlines (a division by zero).
      if (name == "tiles" && !multipart && !(version & kTiledFlag))
        fail("describes tiles, but the file's version field says it has scanlines");
      if (type != standard->type || (standard->size != 0 && size != standard->size))
        fail(standard->size == 0
                 ? fmt::format("is not a {}", standard->type)
                 : fmt::format("is not a {} of {} bytes", standard->type, standard->size));
      if (standard->size != 0) {  // a fixed-size value, read here
        unsigned char value[16];
        if (!in.read(reinterpret_cast<char*>(value), size)) return;
        if (std::string problem = take_standard_value(name, value, layout); !problem.empty())
          fail("gives " + problem);
        continue;
      }
    }
    if (type == "chlist") {  // any attribute of this type, as OpenEXR parses them all
      std::vector<unsigned char> list(size);
      if (!in.read(reinterpret_cast<char*>(list.data()), size)) return;
      if (std::string problem = channel_list_problem(list); !problem.empty())
        fail("is a channel list that " + problem);
      continue;
    }
    in.seekg(std::streamoff(size), std::ios::cur);
  }
}

}  // namespace entropic
