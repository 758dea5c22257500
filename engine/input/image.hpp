#pragma once
// An 8-bit RGBA image handed to the engine as a texture (the facade module's sign atlas).
#include <cstdint>
#include <vector>

namespace polis {

struct ImageRgba8 {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes, top row first, straight alpha
};

}  // namespace polis
