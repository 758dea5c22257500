// Traffic counts files (SUMO edgedata XML) as a user hands them to `polis sim calibrate`:
// counts, or nullopt with a diagnostic; never a crash, and no count that is not a finite number.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "traffic/calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  polis::Diagnostics diagnostics;
  const auto counts = polis::parseEdgeCounts(std::string_view(reinterpret_cast<const char*>(data), size),
                                             "fuzz.xml", diagnostics);
  if (!counts && diagnostics.count() == 0) std::abort();  // a refusal must say why
  if (counts)
    for (const polis::EdgeCount& e : counts->edges)
      if (!std::isfinite(e.count) || e.count < 0 || e.edge.empty()) std::abort();
  return 0;
}
