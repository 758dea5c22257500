#include "apps/city_loader.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace polis {

namespace {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label)
      : m_label(std::move(label)), m_enabled(isatty(STDERR_FILENO)),
        m_start(std::chrono::steady_clock::now()) {}
  ~ProgressLine() {
    if (m_shown) std::fprintf(stderr, "\r%s: done%20s\n", m_label.c_str(), "");
  }
  void update(double fraction) {
    if (!m_enabled) return;
    // Short imports stay quiet: a line that flashes for 200 ms is noise.
    if (std::chrono::steady_clock::now() - m_start < std::chrono::seconds(1)) return;
    m_shown = true;
    std::fprintf(stderr, "\r%s: %3d%%", m_label.c_str(), static_cast<int>(fraction * 100));
    std::fflush(stderr);
  }

 private:
  std::string m_label;
  bool m_enabled;
  bool m_shown = false;
  std::chrono::steady_clock::time_point m_start;
};

}  // namespace

LoadedCity loadCity(const std::filesystem::path& osm, std::optional<GeoPoint> origin,
                    Diagnostics& diagnostics, const CityOptions& city_options) {
  LoadedCity city;
  {
    ProgressLine progress("importing " + osm.filename().string());
    OsmImportOptions options;
    options.origin = origin;
    options.progress = [&](double f) { progress.update(f); };
    city.import = importOsmBuildings(osm, options, diagnostics);
  }
  const auto t0 = std::chrono::steady_clock::now();
  city.estimated_heights = estimateMissingHeights(city.import.buildings);
  if (city_options.infer_roofs) city.inferred_roofs = inferMissingRoofShapes(city.import.buildings);
  city.mesh = buildCity(city.import.buildings, osm.filename().string(), diagnostics, &city.stats);
  city.geometry_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return city;
}

std::string generationSummary(const LoadedCity& city) {
  char line[256];
  std::snprintf(line, sizeof line,
                "generated: %zu buildings, %zu heights estimated from neighbours, roofs inferred: "
                "%zu gabled, %zu hipped; %zu roof fallbacks\n",
                city.mesh.buildings.size(), city.estimated_heights, city.inferred_roofs.gabled,
                city.inferred_roofs.hipped, city.stats.roof_fallbacks);
  return line;
}

}  // namespace polis
