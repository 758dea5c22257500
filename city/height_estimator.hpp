#pragma once
// Heights for buildings OSM gives none (neither height nor building:levels): the dominant
// height of their neighbourhood, as in the Bratislava block model — a weighted median of known
// heights nearby, favouring the same building type and similar footprint size — plus a
// deterministic ±1 storey variation from the element id, clamped to what the type allows.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "importers/building_record.hpp"

namespace polis {

struct HeightSample {
  int64_t id = 0;
  glm::dvec2 centroid{0};
  double footprint_m2 = 0;
  std::string type;
};

struct HeightEstimatorOptions {
  double radius_m = 120;     // neighbourhood searched first
  std::size_t min_neighbours = 4;  // fewer than this: search twice the radius
  std::size_t max_neighbours = 32;
  bool storey_jitter = true;  // ±1 storey variation so blocks do not look extruded flat
};

// Total height (roof included) the tags state, or std::nullopt when they state none.
std::optional<double> taggedTotalHeight(const BuildingRecord& record);
HeightSample heightSample(const BuildingRecord& record);

class HeightEstimator {
 public:
  HeightEstimator(std::vector<HeightSample> known, std::vector<double> heights_m,
                  HeightEstimatorOptions options = {});
  // Pure function of (known set, query): the same input always gives the same height.
  double estimate(const HeightSample& query) const;

 private:
  long cellKey(long cx, long cy) const;
  std::vector<HeightSample> m_known;
  std::vector<double> m_heights;
  HeightEstimatorOptions m_options;
  double m_cell_m;
  std::vector<std::pair<long, uint32_t>> m_grid;  // (cell key, sample index), sorted by key
};

// The height estimateMissingHeights gives `record` (no height, no levels): the estimate, kept
// above a tagged min_height or roof height.
double estimatedHeight(const HeightEstimator& estimator, const BuildingRecord& record);

// Fills height_m of every record without height and levels; returns how many were estimated.
std::size_t estimateMissingHeights(std::vector<BuildingRecord>& records,
                                   HeightEstimatorOptions options = {});

// Allowed total height range per building type, used to clamp estimates.
std::pair<double, double> heightRangeForType(const std::string& type);

}  // namespace polis
