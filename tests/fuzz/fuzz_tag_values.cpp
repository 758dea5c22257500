// Every tolerant tag parser on arbitrary bytes: must return a value or nullopt, never crash,
// and never return a non-finite number.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "importers/tag_values.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto finite = [](std::optional<double> v) {
    if (v && !std::isfinite(*v)) std::abort();
  };
  finite(polis::parseLength(text));
  finite(polis::parseNumber(text));
  finite(polis::parseDirection(text));
  if (auto c = polis::parseColour(text))
    for (int i = 0; i < 3; ++i)
      if (!((*c)[i] >= 0.0f && (*c)[i] <= 1.0f)) std::abort();
  return 0;
}
