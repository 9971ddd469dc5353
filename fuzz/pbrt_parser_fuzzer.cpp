// libFuzzer target: the pbrt tokenizer, parser and scene builder on arbitrary text. A
// SceneError is the expected answer to bad input; anything else (a crash, a sanitizer report,
// another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "parser/scene_builder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    entropic::read_scene_string(std::string(reinterpret_cast<const char*>(data), size),
                                "fuzz.pbrt");
  } catch (const entropic::SceneError&) {
  }
  return 0;
}
