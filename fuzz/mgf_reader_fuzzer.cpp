// libFuzzer target: the MGF reader (entities, contexts, transforms, tessellation,
// triangulation) on arbitrary text; a SceneError is the expected answer to bad input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "mgf/mgf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    entropic::read_mgf_string(std::string(reinterpret_cast<const char*>(data), size),
                              "fuzz.mgf", entropic::MgfOptions{});
  } catch (const entropic::SceneError&) {
  }
  return 0;
}
