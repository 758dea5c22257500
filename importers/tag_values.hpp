#pragma once
// Tolerant parsing of OSM tag values. Each returns std::nullopt for anything it cannot read;
// callers turn that into a warning naming the element and tag.
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>

namespace polis {

// "12", "12.5", "12 m", "12,5", "40'", "40 ft", "12'6\"", "1200 cm", "3 km" -> metres.
std::optional<double> parseLength(std::string_view value);
// "3", "3.5", "3,5" -> count (non-negative).
std::optional<double> parseNumber(std::string_view value);
// "45", "NE", "north", "NNW" -> compass degrees in [0, 360).
std::optional<double> parseDirection(std::string_view value);
// CSS / OSM colour names ("red", "lightgrey", "brown") and "#rgb"/"#rrggbb" -> linear RGB.
std::optional<glm::vec3> parseColour(std::string_view value);

float srgbToLinear(float c);

}  // namespace polis
