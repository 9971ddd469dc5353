// libFuzzer target: the MGF reader (entities, contexts, transforms, tessellation,
// triangulation) on arbitrary text; a SceneError is the expected answer to bad input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "mgf/mgf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    // Array instances are linear work up to a stated bound, not a hang; a lower bound keeps
    // the longest legal input well under the 1 s limit with the instrumentation's cost.
    entropic::MgfOptions options;
    options.max_array_instances = 1e4;
    entropic::read_mgf_string(std::string(reinterpret_cast<const char*>(data), size),
                              "fuzz.mgf", options);
  } catch (const entropic::SceneError&) {
  }
  return 0;
}
