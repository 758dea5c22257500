// Open-Meteo answers as the live weather client receives them: a report, or nullopt with a
// reason; never a crash or an exception.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "environment/open_meteo.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view json(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto report = polis::parseOpenMeteo(json, error);
  if (!report && error.empty()) std::abort();  // a refusal must say why
  return 0;
}
