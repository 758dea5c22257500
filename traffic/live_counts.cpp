#include "traffic/live_counts.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/atomic_file.hpp"
#include "support/fnv1a.hpp"

namespace polis {
namespace fs = std::filesystem;
fs::path liveCountsCacheFile(const fs::path& dir, const std::string& url) {
  const uint64_t hash = fnv1a(url);  // one file per source
  char name[48];
  std::snprintf(name, sizeof name, "live-counts-%016llx.json", static_cast<unsigned long long>(hash));
  return dir / name;
}

std::optional<std::vector<WayCount>> fetchLiveCounts(const std::string& url, const LiveCountsOptions& options,
                                                     Diagnostics& diagnostics) {
  const HttpResult answer = httpGet(url, options.http);
  std::string problem = answer.error;
  if (answer.ok) {
    Diagnostics records;  // the answer's own problems, reported once it is known usable
    if (auto counts = parseWayCountsJson(answer.body, url, records)) {
      for (const Diagnostic& d : records.all()) diagnostics.warn(d.kind, d.where, d.message);
      if (!options.cache_dir.empty()) {
        std::error_code ec;
        fs::create_directories(options.cache_dir, ec);
        if (std::string error = writeFileAtomically(liveCountsCacheFile(options.cache_dir, url), answer.body); !error.empty())
          diagnostics.warn("traffic-live", url, "answer not cached: " + error);
      }
      return counts;
    }
    problem = records.count() ? records.all().front().message : "no usable count";
  }
  const fs::path cached = options.cache_dir.empty() ? fs::path() : liveCountsCacheFile(options.cache_dir, url);
  std::ifstream in(cached, std::ios::binary);
  if (!in) {
    diagnostics.warn("traffic-live", url, problem + "; no cached answer: demand not calibrated");
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  Diagnostics ignored;
  auto counts = parseWayCountsJson(text.str(), cached.string(), ignored);
  diagnostics.warn("traffic-live", url,
                   problem + (counts ? "; the last good answer (" + cached.string() + ") used instead"
                                     : "; the cached answer is unusable too: demand not calibrated"));
  return counts;
}

}  // namespace polis
