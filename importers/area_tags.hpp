#pragma once
// OSM land use, water and waterway tags -> area and waterway records: which closed ways and
// multipolygons are drawn on the ground and as what, and the widths of waterway lines.
#include <optional>
#include <osmium/osm/tag.hpp>
#include <string>
#include <string_view>

#include "importers/area_record.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

// Ground kind of a closed way or multipolygon (see AreaKind for the tag table); nullopt for
// anything not drawn on the ground (buildings, underground or multi-storey parking, ...).
// A closed highway way is a surface only with area=yes (else it is a loop); a multipolygon
// relation (`multipolygon` true) always is.
std::optional<AreaKind> areaKindOf(const osmium::TagList& tags, bool multipolygon);

// waterway=* value -> kind; nullopt for non-lines (riverbank, dam, weir, lock_gate, ...).
std::optional<WaterwayKind> waterwayKindOf(std::string_view waterway);
// River 12, canal 10, stream 2.5, ditch and drain 1.5 m.
double defaultWaterwayWidthM(WaterwayKind kind);
// Fills kind, width and tunnel of a waterway line whose kind waterwayKindOf accepted.
void applyWaterwayTags(const osmium::TagList& tags, WaterwayRecord& waterway,
                       const std::string& where, Diagnostics& diagnostics);

}  // namespace polis
