#pragma once
// Live traffic counts from an HTTP JSON endpoint (traffic/way_counts.hpp's JSON form), feeding
// the same calibration as a counts file. Bounded in time; every good answer is cached, so a
// source that is down, slow or answers garbage gives a warning naming the URL and what was
// wrong, and the last good answer is used instead (nullopt when there is none).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "importers/diagnostics.hpp"
#include "support/http_get.hpp"
#include "traffic/way_counts.hpp"

namespace polis {

struct LiveCountsOptions {
  HttpGetOptions http{2000, 5000, 4 << 20};
  std::filesystem::path cache_dir;  // empty: no cache
};

// Where the last good answer of `url` is kept.
std::filesystem::path liveCountsCacheFile(const std::filesystem::path& cache_dir, const std::string& url);

std::optional<std::vector<WayCount>> fetchLiveCounts(const std::string& url, const LiveCountsOptions& options,
                                                     Diagnostics& diagnostics);

}  // namespace polis
