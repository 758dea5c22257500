// The <location> element of a SUMO network as the simulation reads it: a UTM projection with
// its offset, or nullopt with a reason; never a crash.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "traffic/net_projection.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string element(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto location = polis::parseNetLocation(element, error);
  if (!location && error.empty()) std::abort();
  if (location && (location->utm_zone < 1 || location->utm_zone > 60)) std::abort();
  return 0;
}
