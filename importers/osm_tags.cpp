#include "importers/osm_tags.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <initializer_list>
#include <optional>
#include <string_view>

#include "importers/tag_values.hpp"

namespace polis {
namespace {

bool isNo(const char* value) { return value != nullptr && std::strcmp(value, "no") == 0; }

std::string normalisedWord(std::string_view value) {
  while (!value.empty() && value.front() == ' ') value.remove_prefix(1);
  while (!value.empty() && value.back() == ' ') value.remove_suffix(1);
  std::string out(value);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

class TagReader {
 public:
  TagReader(const osmium::TagList& tags, const std::string& where, Diagnostics& diagnostics)
      : m_tags(tags), m_where(where), m_diagnostics(diagnostics) {}

  const char* value(const char* key) const { return m_tags.get_value_by_key(key); }

  // First key present wins: lets US spellings ("colour" vs "color") act as fallbacks.
  const char* firstValue(std::initializer_list<const char*> keys, const char** found) const {
    for (const char* key : keys) {
      if (const char* v = value(key)) {
        *found = key;
        return v;
      }
    }
    return nullptr;
  }

  template <typename Parse>
  auto parsed(const char* key, const char* v, Parse&& parse, const char* what)
      -> decltype(parse(std::string_view{})) {
    auto result = parse(std::string_view(v));
    if (!result) badTag(key, v, std::string("is not ") + what);
    return result;
  }

  // A length in [min_m, max_m] (lower bound exclusive when `min_exclusive`).
  std::optional<double> length(const char* key, double min_m, bool min_exclusive, double max_m) {
    const char* v = value(key);
    if (!v) return std::nullopt;
    auto metres = parsed(key, v, parseLength, "a length");
    if (!metres) return std::nullopt;
    return checkRange(key, v, *metres, min_m, min_exclusive, max_m, " m");
  }

  std::optional<double> count(const char* key, double max) {
    const char* v = value(key);
    if (!v) return std::nullopt;
    auto n = parsed(key, v, parseNumber, "a non-negative number");
    if (!n) return std::nullopt;
    return checkRange(key, v, *n, 0.0, false, max, "");
  }

  std::optional<double> checkRange(const char* key, const char* v, double x, double min,
                                   bool min_exclusive, double max, const char* unit) {
    if (x < 0) {
      implausible(key, v, "is negative");
      return std::nullopt;
    }
    if (x < min || (min_exclusive && x <= min)) {
      implausible(key, v, "is not above " + format(min) + unit);
      return std::nullopt;
    }
    if (x > max) {
      implausible(key, v, "exceeds " + format(max) + unit);
      return std::nullopt;
    }
    return x;
  }

  void badTag(const char* key, const char* v, const std::string& why) {
    m_diagnostics.warn("bad-tag", m_where, quoted(key, v) + " " + why + "; ignored");
  }
  void implausible(const char* key, const char* v, const std::string& why) {
    m_diagnostics.warn("implausible-tag", m_where, quoted(key, v) + " " + why + "; ignored");
  }
  void implausibleDropped(const std::string& message) {
    m_diagnostics.warn("implausible-tag", m_where, message);
  }

  static std::string quoted(const char* key, const char* v) {
    return std::string(key) + "=\"" + v + "\"";
  }
  static std::string format(double x) {
    std::string s = std::to_string(x);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

 private:
  const osmium::TagList& m_tags;
  const std::string& m_where;
  Diagnostics& m_diagnostics;
};

std::optional<glm::vec3> colour(TagReader& tags, std::initializer_list<const char*> keys) {
  const char* key = nullptr;
  const char* v = tags.firstValue(keys, &key);
  if (!v) return std::nullopt;
  return tags.parsed(key, v, parseColour, "a colour");
}

}  // namespace

bool isBuildingOrPart(const osmium::TagList& tags) {
  const char* building = tags.get_value_by_key("building");
  const char* part = tags.get_value_by_key("building:part");
  return (building && !isNo(building)) || (part && !isNo(part));
}

void applyBuildingTags(const osmium::TagList& tags, BuildingRecord& record,
                       const std::string& where, Diagnostics& diagnostics) {
  TagReader reader(tags, where, diagnostics);
  const char* part = reader.value("building:part");
  record.is_part = part != nullptr && !isNo(part);
  const char* type = record.is_part ? part : reader.value("building");
  record.building_type = type ? normalisedWord(type) : std::string("yes");

  record.height_m = reader.length("height", 0.0, true, kMaxHeightM);
  record.min_height_m = reader.length("min_height", 0.0, false, kMaxHeightM);
  if (record.height_m && record.min_height_m && *record.min_height_m >= *record.height_m) {
    reader.implausibleDropped(
        TagReader::quoted("min_height", reader.value("min_height")) + " is not below " +
        TagReader::quoted("height", reader.value("height")) + "; min_height ignored");
    record.min_height_m.reset();
  }

  record.levels = reader.count("building:levels", kMaxLevels);
  record.min_level = reader.count("building:min_level", kMaxLevels);
  if (record.levels && record.min_level && *record.min_level > *record.levels) {
    reader.implausibleDropped(
        TagReader::quoted("building:min_level", reader.value("building:min_level")) + " is above " +
        TagReader::quoted("building:levels", reader.value("building:levels")) +
        "; building:min_level ignored");
    record.min_level.reset();
  }
  record.roof_levels = reader.count("roof:levels", kMaxRoofLevels);

  record.roof_height_m = reader.length("roof:height", 0.0, false, kMaxRoofHeightM);
  if (record.roof_height_m && record.height_m &&
      *record.roof_height_m > *record.height_m - record.min_height_m.value_or(0.0)) {
    reader.implausibleDropped(TagReader::quoted("roof:height", reader.value("roof:height")) +
                              " exceeds the building's height; roof:height ignored");
    record.roof_height_m.reset();
  }

  if (const char* shape = reader.value("roof:shape")) record.roof_shape = normalisedWord(shape);

  if (const char* direction = reader.value("roof:direction")) {
    record.roof_direction_deg =
        reader.parsed("roof:direction", direction, parseDirection, "a direction");
  }
  if (const char* orientation = reader.value("roof:orientation")) {
    const std::string word = normalisedWord(orientation);
    if (word == "along") {
      record.roof_orientation = RoofOrientation::Along;
    } else if (word == "across") {
      record.roof_orientation = RoofOrientation::Across;
    } else {
      reader.badTag("roof:orientation", orientation, "is not \"along\" or \"across\"");
    }
  }

  // Parts often carry a plain colour=* instead of building:colour=*.
  record.building_colour =
      record.is_part ? colour(reader, {"building:colour", "building:color", "colour", "color"})
                     : colour(reader, {"building:colour", "building:color"});
  record.roof_colour = colour(reader, {"roof:colour", "roof:color"});

  if (const char* m = reader.value("building:material"))
    record.building_material = normalisedWord(m);
  if (const char* m = reader.value("roof:material")) record.roof_material = normalisedWord(m);
  for (const char* key : {"heritage", "historic"})
    if (const char* v = reader.value(key); v && normalisedWord(v) != "no") record.heritage = true;
}

}  // namespace polis
