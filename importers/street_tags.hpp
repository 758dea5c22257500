#pragma once
// OSM street tags -> record fields: the rules for classes, widths, lanes, oneway, speed limits
// and crossings (land use and waterways: area_tags.hpp). The string parsers are pure
// (unit-tested directly); the TagList functions are internal to the OSM importer.
#include <optional>
#include <osmium/osm/tag.hpp>
#include <string>
#include <string_view>

#include "importers/diagnostics.hpp"
#include "importers/street_record.hpp"

namespace polis {

// Plausibility limits; values outside are dropped with an "implausible-tag" warning and the
// default is used instead.
inline constexpr double kMaxStreetWidthM = 100.0;  // wider than any carriageway or river here
inline constexpr int kMaxLanes = 20;               // more than the widest toll plaza
inline constexpr double kMaxSpeedKmh = 300.0;

// highway=* value -> class; `link` set for *_link. nullopt for values that are not ways one
// travels on (proposed, construction without a class, platform, corridor, elevator, ...).
std::optional<RoadClass> roadClassOf(std::string_view highway, bool& link);

// "yes", "true", "1" -> Forward; "-1", "reverse" -> Backward; "no", "false", "0",
// "reversible", "alternating" -> No (both directions over a day). nullopt otherwise.
std::optional<Oneway> parseOneway(std::string_view value);
// Oneway when the tag is absent: motorways (and their links) and roundabouts are one way.
Oneway impliedOneway(RoadClass road_class, bool link, bool roundabout);

// maxspeed=* -> km/h: "50", "50 km/h", "30 mph", "10 knots", "DE:urban", "DE:zone30",
// "AT:rural", "GB:nsl_single", "walk"; "none" and "DE:motorway" give +infinity (no limit);
// "a;b" takes the first. nullopt when unparsable or variable ("signals", "variable").
std::optional<double> parseMaxspeed(std::string_view value);
// True for values that are legal but not a number: the limit changes (signals, variable).
bool isVariableMaxspeed(std::string_view value);

// Lane width by class (m): motorway/trunk 3.75, primary/secondary 3.5, tertiary 3.25,
// unclassified/residential/road 3.0, living street/service/busway 2.75, track 2.5.
double laneWidthM(RoadClass road_class);
// Lanes when untagged: all directions together for a two-way road, one direction for oneway.
int defaultLanes(RoadClass road_class, bool link, bool oneway);
// Tread width of paths when width=* is absent (footway 2, cycleway 2 or 1.6 one way, path 1.5,
// steps 2, bridleway 2, pedestrian street 6).
double defaultPathWidthM(RoadClass road_class, bool oneway);

// Fills every field of `way` except osm_id and nodes from the tags of a highway way whose
// class roadClassOf accepted. Unparsable values warn "bad-tag", out-of-range ones
// "implausible-tag", both naming `where`; the field then falls back to its default.
void applyStreetTags(const osmium::TagList& tags, StreetWay& way, const std::string& where,
                     Diagnostics& diagnostics);

// Crossing kind from crossing=* / crossing_ref=*; Zebra when neither says otherwise.
CrossingKind crossingKindOf(const osmium::TagList& tags);

}  // namespace polis
