#include "importers/tag_reading.hpp"

#include <algorithm>
#include <cstring>

#include "importers/street_tags.hpp"
#include "importers/tag_values.hpp"

namespace polis {

bool is(const char* value, const char* expected) {
  return value && std::strcmp(value, expected) == 0;
}

bool oneOf(std::string_view value, std::initializer_list<std::string_view> options) {
  return std::find(options.begin(), options.end(), value) != options.end();
}

std::optional<double> readWidth(const osmium::TagList& tags, const char* key,
                                const std::string& where, Diagnostics& diagnostics) {
  const char* value = tags.get_value_by_key(key);
  if (!value) return std::nullopt;
  const auto width = parseLength(value);
  if (!width) {
    diagnostics.warn("bad-tag", where,
                     std::string(key) + "=\"" + value + "\" is not a length; default used");
    return std::nullopt;
  }
  if (*width <= 0 || *width > kMaxStreetWidthM) {
    diagnostics.warn("implausible-tag", where,
                     std::string(key) + "=" + value + " is outside (0, 100] m; default used");
    return std::nullopt;
  }
  return width;
}

}  // namespace polis
