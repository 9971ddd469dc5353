// libFuzzer target: the PLY reader (header, ASCII and binary bodies) on arbitrary bytes; a
// PlyError is the expected answer to bad input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "shapes/ply_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    entropic::parse_ply(std::string(reinterpret_cast<const char*>(data), size), "fuzz.ply");
  } catch (const entropic::PlyError&) {
  }
  return 0;
}
