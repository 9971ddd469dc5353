// libFuzzer target: read_image (OpenImageIO, as textures and environment maps use it) on
// arbitrary bytes. The first byte picks the file extension, which OpenImageIO tries first;
// the rest is the file. A std::runtime_error is the expected answer to a bad file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "image/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".png", ".exr", ".hdr", ".pfm", ".tga", ".ppm", ".jpg"};
  // OpenImageIO reads files by name; /dev/shm keeps them in memory.
  std::string path = "/dev/shm/entropic-fuzz-" + std::to_string(getpid()) +
                     kExtensions[data[0] % (sizeof kExtensions / sizeof *kExtensions)];
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1),
                                              std::streamsize(size - 1));
  try {
    entropic::read_image(path);
  } catch (const std::runtime_error&) {
  }
  unlink(path.c_str());
  return 0;
}
