#pragma once
// Roof shapes for buildings OSM leaves untagged. Most of them are not flat: in central European
// towns the untagged house, terrace or apartment block of modest size has a pitched roof, and
// drawing all of them flat makes an old town look like an industrial estate. The rule is a
// plain, documented heuristic by building type, size and storeys; terraced houses (long side
// walls shared with neighbours) get their ridge across the long axis, parallel to the street.
// `--no-roof-inference` keeps the tags as they are.
#include <cstddef>
#include <vector>

#include "importers/building_record.hpp"

namespace polis {

struct RoofInferenceStats {
  std::size_t gabled = 0;
  std::size_t hipped = 0;
  std::size_t terraced = 0;   // of the gabled: long sides shared, ridge turned parallel to the street
  std::size_t kept_flat = 0;  // untagged, and the rule found no reason for a pitched roof
};

// Sets roof_shape on records without one. Parts are left alone: mappers who split a building
// into parts tag their roofs, and an untagged part is usually a flat section.
RoofInferenceStats inferMissingRoofShapes(std::vector<BuildingRecord>& records);

}  // namespace polis
