// libFuzzer target: read_image (OpenImageIO, as textures and environment maps use it) on
// arbitrary bytes. The first byte picks the file extension, which OpenImageIO tries first;
// the rest is the file. A std::runtime_error is the expected answer to a bad file.
#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "image/image.h"

namespace {

const char* const kExtensions[] = {".png", ".exr", ".hdr", ".pfm", ".tga", ".ppm", ".jpg"};

// Writes `size` bytes as a file with extension `ext` and reads it as an image.
void read_as_image(const char* data, size_t size, const char* ext) {
  // OpenImageIO reads files by name; /dev/shm keeps them in memory.
  std::string path = "/dev/shm/entropic-fuzz-" + std::to_string(getpid()) + ext;
  std::ofstream(path, std::ios::binary).write(data, std::streamsize(size));
  try {
    entropic::read_image(path);
  } catch (const std::runtime_error&) {
  }
  unlink(path.c_str());
}

}  // namespace

// Reading an image costs time in proportion to the pixels its header claims, and a few bytes can
// claim gigabytes that the machine would allow; a bound of 1 MB (read_image's memory check)
// keeps each input's time about its bytes. The first read through each reader initialises it:
// that is start-up, done here, outside libFuzzer's per-input timeout.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("ENTROPIC_MEMORY_LIMIT_MB", "1", 1);
  const char text[] = "not an image\n";
  for (const char* ext : kExtensions) read_as_image(text, sizeof text - 1, ext);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  read_as_image(reinterpret_cast<const char*>(data + 1), size - 1,
                kExtensions[data[0] % (sizeof kExtensions / sizeof *kExtensions)]);
  return 0;
}
