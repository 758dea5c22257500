#pragma once
// Small readers of OSM tag lists shared by the street and area tag rules.
#include <initializer_list>
#include <optional>
#include <osmium/osm/tag.hpp>
#include <string>
#include <string_view>

#include "importers/diagnostics.hpp"

namespace polis {

// Whether a tag value (nullptr when the tag is absent) is exactly `expected`.
bool is(const char* value, const char* expected);
bool oneOf(std::string_view value, std::initializer_list<std::string_view> options);
// A width tag in metres: bad-tag when it is no length, implausible-tag outside
// (0, kMaxStreetWidthM]; nullopt (the caller's default) in both cases and when absent.
std::optional<double> readWidth(const osmium::TagList& tags, const char* key,
                                const std::string& where, Diagnostics& diagnostics);

}  // namespace polis
