// Traffic counts by OSM way as a user or a live source hands them over (CSV, JSON): counts, or
// nullopt with a diagnostic; never a crash, and no count outside what the readers promise.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "traffic/way_counts.hpp"

namespace {

void check(const std::optional<std::vector<polis::WayCount>>& counts, const polis::Diagnostics& diagnostics) {
  if (!counts && diagnostics.count() == 0) std::abort();  // a refusal must say why
  if (!counts) return;
  if (counts->empty()) std::abort();
  for (const polis::WayCount& c : *counts)
    if (c.way <= 0 || c.hour < 0 || c.hour > 23 || !std::isfinite(c.count) || c.count < 0 || c.where.empty())
      std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  polis::Diagnostics csv, json;
  check(polis::parseWayCountsCsv(text, "fuzz.csv", csv), csv);
  check(polis::parseWayCountsJson(text, "fuzz.json", json), json);
  return 0;
}
