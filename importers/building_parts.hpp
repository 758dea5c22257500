#pragma once
// Simple 3D Buildings: a building outline that contains building:part areas is drawn by its
// parts alone, so the outline is removed to avoid drawing the volume twice.
#include <cstddef>
#include <vector>

#include "importers/building_record.hpp"

namespace polis {

// How far (metres) a part's interior point may lie outside an outline and still count as inside:
// parts are often traced separately and overshoot the outline by a few centimetres.
inline constexpr double kPartContainmentToleranceM = 0.05;

// Removes every outline (is_part == false) whose footprint contains at least one part's interior
// point (inside its outer ring, not in its holes, within kPartContainmentToleranceM). Parts and
// all other outlines keep their relative order. Returns the number of outlines removed.
// Uses a uniform grid over the parts' interior points: O(outlines + parts) for city extracts.
// `removed`, when given, receives the removed outlines (their entrances and use tags still
// matter to the parts).
std::size_t removeOutlinesReplacedByParts(std::vector<BuildingRecord>& buildings,
                                          std::vector<BuildingRecord>* removed = nullptr);

}  // namespace polis
