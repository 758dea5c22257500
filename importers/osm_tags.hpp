#pragma once
// OSM building tags -> BuildingRecord fields, with range checks. Internal to the OSM importer.
#include <osmium/osm/tag.hpp>
#include <string>

#include "importers/building_record.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

// Plausibility limits; values outside are dropped with an "implausible-tag" warning.
inline constexpr double kMaxHeightM = 1000.0;  // taller than any building on Earth
inline constexpr double kMaxLevels = 200.0;
inline constexpr double kMaxRoofLevels = 50.0;
inline constexpr double kMaxRoofHeightM = 300.0;

// True for objects tagged building=* or building:part=* (neither "no").
bool isBuildingOrPart(const osmium::TagList& tags);

// Fills the tag-derived fields of `record` (is_part, building_type, heights, levels, roof,
// colours, materials). Unparsable values warn "bad-tag", implausible ones "implausible-tag";
// both name `where` (e.g. "aachen.osm.pbf way 123") and leave the field unset.
void applyBuildingTags(const osmium::TagList& tags, BuildingRecord& record,
                       const std::string& where, Diagnostics& diagnostics);

}  // namespace polis
