// Scene files on arbitrary TOML: a Scene or a SceneError naming the file and position.
#include "scene/scene_file.hpp"
#include "fuzz_temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = fuzzInputFile(data, size, ".toml");
  try {
    polis::loadScene(file);
  } catch (const polis::SceneError&) {
  }
  return 0;
}
