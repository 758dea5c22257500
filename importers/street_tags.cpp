#include "importers/street_tags.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "importers/tag_reading.hpp"
#include "importers/tag_values.hpp"

namespace polis {
namespace {

constexpr double kKmhPerMph = 1.609344;
constexpr double kKmhPerKnot = 1.852;
// "Schrittgeschwindigkeit" (walking pace) as German courts read it.
constexpr double kWalkKmh = 7.0;
constexpr double kDefaultSidewalkWidthM = 2.0;

bool isSpace(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return out;
}

// Legal speed limits by zone, km/h. Covers the neighbours of the data we test with; other
// countries' zones fall through to the "<CC>:zone<N>" pattern or warn.
struct ZoneLimit {
  std::string_view zone;
  double kmh;
};
constexpr ZoneLimit kZoneLimits[] = {
    {"de:urban", 50},
    {"de:rural", 100},
    {"de:living_street", kWalkKmh},
    {"de:walk", kWalkKmh},
    {"de:bicycle_road", 30},
    {"at:urban", 50},
    {"at:rural", 100},
    {"at:motorway", 130},
    {"at:trunk", 100},
    {"ch:urban", 50},
    {"ch:rural", 80},
    {"ch:trunk", 100},
    {"ch:motorway", 120},
    {"fr:urban", 50},
    {"fr:rural", 80},
    {"fr:motorway", 130},
    {"nl:urban", 50},
    {"nl:rural", 80},
    {"nl:trunk", 100},
    {"nl:motorway", 100},
    {"be:urban", 50},
    {"be-vlg:rural", 70},
    {"be-wal:rural", 90},
    {"be:motorway", 120},
    {"lu:urban", 50},
    {"lu:rural", 90},
    {"lu:motorway", 130},
    {"dk:urban", 50},
    {"dk:rural", 80},
    {"dk:motorway", 130},
    {"pl:urban", 50},
    {"pl:rural", 90},
    {"pl:motorway", 140},
    {"cz:urban", 50},
    {"cz:rural", 90},
    {"cz:motorway", 130},
    {"it:urban", 50},
    {"it:rural", 90},
    {"it:motorway", 130},
    {"es:urban", 50},
    {"es:rural", 90},
    {"es:motorway", 120},
    {"gb:nsl_single", 60 * kKmhPerMph},
    {"gb:nsl_dual", 70 * kKmhPerMph},
    {"gb:motorway", 70 * kKmhPerMph},
    {"gb:nsl_restricted", 30 * kKmhPerMph},
};

std::optional<double> leadingNumber(std::string_view& s) {
  double value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || !std::isfinite(value) || value < 0) return std::nullopt;
  s.remove_prefix(static_cast<std::size_t>(end - s.data()));
  return value;
}

std::optional<int> parseCount(const char* value) {
  const auto number = parseNumber(value);
  if (!number || *number != std::floor(*number)) return std::nullopt;
  return static_cast<int>(std::min(*number, 1e6));
}

// Lane count tag: bad-tag when unparsable, implausible-tag when 0 or above kMaxLanes.
std::optional<int> readLanes(const osmium::TagList& tags, const char* key, const std::string& where,
                             Diagnostics& diagnostics) {
  const char* value = tags.get_value_by_key(key);
  if (!value) return std::nullopt;
  const auto count = parseCount(value);
  if (!count) {
    diagnostics.warn("bad-tag", where,
                     std::string(key) + "=\"" + value + "\" is not a lane count; default used");
    return std::nullopt;
  }
  if (*count < 1 || *count > kMaxLanes) {
    diagnostics.warn("implausible-tag", where,
                     std::string(key) + "=" + value + " is outside 1.." +
                         std::to_string(kMaxLanes) + "; default used");
    return std::nullopt;
  }
  return count;
}

std::vector<std::string> splitLanes(const char* value) {
  std::vector<std::string> lanes;
  if (!value) return lanes;
  std::string_view rest(value);
  while (true) {
    const auto bar = rest.find('|');
    const std::string lane = lower(trim(rest.substr(0, bar)));
    lanes.push_back(lane.empty() ? "none" : lane);
    if (bar == std::string_view::npos) break;
    rest.remove_prefix(bar + 1);
  }
  return lanes;
}

// Applies one side value ("yes", "no", "separate", "lane", ...) to a side set.
Sides withSides(Sides current, Sides which, bool present) {
  const auto bits = static_cast<uint8_t>(which);
  const auto value = static_cast<uint8_t>(current);
  return static_cast<Sides>(present ? (value | bits) : (value & ~bits));
}

void applySidewalk(const osmium::TagList& tags, StreetWay& way, const std::string& where,
                   Diagnostics& diagnostics) {
  if (const char* value = tags.get_value_by_key("sidewalk")) {
    const std::string v = lower(value);
    if (v == "both" || v == "yes") {
      way.sidewalk = Sides::Both;
    } else if (v == "left") {
      way.sidewalk = Sides::Left;
    } else if (v == "right") {
      way.sidewalk = Sides::Right;
    } else if (v == "no" || v == "none" || v == "separate") {
      way.sidewalk = Sides::None;  // "separate": drawn from its own footway
    } else {
      diagnostics.warn("bad-tag", where, "sidewalk=\"" + std::string(value) + "\" not understood");
    }
  }
  const std::pair<const char*, Sides> keys[] = {{"sidewalk:both", Sides::Both},
                                                {"sidewalk:left", Sides::Left},
                                                {"sidewalk:right", Sides::Right}};
  for (const auto& [key, side] : keys) {
    if (const char* value = tags.get_value_by_key(key)) {
      way.sidewalk = withSides(way.sidewalk, side, is(value, "yes"));
    }
  }
  for (const char* key :
       {"sidewalk:width", "sidewalk:both:width", "sidewalk:right:width", "sidewalk:left:width"}) {
    if (const auto width = readWidth(tags, key, where, diagnostics)) {
      way.sidewalk_width_m = std::min(*width, 10.0);
      break;
    }
  }
}

void applyCycleway(const osmium::TagList& tags, StreetWay& way) {
  auto apply = [&](const char* value, Sides side) {
    if (!value) return;
    const std::string v = lower(value);
    const bool lane = v == "lane" || v == "opposite_lane" || v == "shared_lane";
    const bool track = v == "track" || v == "opposite_track";
    way.cycleway_lane = withSides(way.cycleway_lane, side, lane && v != "shared_lane");
    way.cycleway_track = withSides(way.cycleway_track, side, track);
  };
  apply(tags.get_value_by_key("cycleway"), Sides::Both);
  apply(tags.get_value_by_key("cycleway:both"), Sides::Both);
  apply(tags.get_value_by_key("cycleway:left"), Sides::Left);
  apply(tags.get_value_by_key("cycleway:right"), Sides::Right);
}

// Lanes per direction from the lane tags, the turn:lanes counts and the defaults.
void applyLanes(const osmium::TagList& tags, StreetWay& way, const std::string& where,
                Diagnostics& diagnostics) {
  const auto lanes = readLanes(tags, "lanes", where, diagnostics);
  auto forward = readLanes(tags, "lanes:forward", where, diagnostics);
  auto backward = readLanes(tags, "lanes:backward", where, diagnostics);
  if (way.oneway == Oneway::No) {
    way.turn_lanes_forward = splitLanes(tags.get_value_by_key("turn:lanes:forward"));
    way.turn_lanes_backward = splitLanes(tags.get_value_by_key("turn:lanes:backward"));
  } else {
    auto& turns = way.oneway == Oneway::Forward ? way.turn_lanes_forward : way.turn_lanes_backward;
    turns = splitLanes(tags.get_value_by_key("turn:lanes"));
  }
  const auto turn_count = [](const std::vector<std::string>& t) {
    return t.empty() ? std::optional<int>() : std::optional<int>(static_cast<int>(t.size()));
  };
  if (!forward) forward = turn_count(way.turn_lanes_forward);
  if (!backward) backward = turn_count(way.turn_lanes_backward);

  const bool oneway = way.oneway != Oneway::No;
  if (oneway) {
    const auto& own = way.oneway == Oneway::Forward ? forward : backward;
    const int n = lanes.value_or(own.value_or(defaultLanes(way.road_class, way.link, true)));
    way.lanes = n;
    way.lanes_forward = way.oneway == Oneway::Forward ? n : 0;
    way.lanes_backward = way.oneway == Oneway::Backward ? n : 0;
    return;
  }
  int total = lanes.value_or(defaultLanes(way.road_class, way.link, false));
  if (forward && backward) {
    way.lanes_forward = *forward;
    way.lanes_backward = *backward;
    if (!lanes) total = *forward + *backward;
  } else if (forward) {
    way.lanes_forward = *forward;
    way.lanes_backward = std::max(1, total - *forward);
  } else if (backward) {
    way.lanes_backward = *backward;
    way.lanes_forward = std::max(1, total - *backward);
  } else if (total == 1) {
    way.lanes_forward = way.lanes_backward = 1;  // one shared lane
  } else {
    way.lanes_forward = total - total / 2;
    way.lanes_backward = total / 2;
  }
  way.lanes = total == 1 ? 1 : std::max(total, way.lanes_forward + way.lanes_backward);
}

}  // namespace

std::optional<RoadClass> roadClassOf(std::string_view highway, bool& link) {
  link = false;
  if (highway.size() > 5 && highway.substr(highway.size() - 5) == "_link") {
    link = true;
    highway.remove_suffix(5);
  }
  static constexpr std::pair<std::string_view, RoadClass> kTable[] = {
      {"motorway", RoadClass::Motorway},
      {"trunk", RoadClass::Trunk},
      {"primary", RoadClass::Primary},
      {"secondary", RoadClass::Secondary},
      {"tertiary", RoadClass::Tertiary},
      {"unclassified", RoadClass::Unclassified},
      {"residential", RoadClass::Residential},
      {"living_street", RoadClass::LivingStreet},
      {"service", RoadClass::Service},
      {"track", RoadClass::Track},
      {"busway", RoadClass::Busway},
      {"bus_guideway", RoadClass::Busway},
      {"road", RoadClass::Road},
      {"pedestrian", RoadClass::Pedestrian},
      {"footway", RoadClass::Footway},
      {"cycleway", RoadClass::Cycleway},
      {"path", RoadClass::Path},
      {"steps", RoadClass::Steps},
      {"bridleway", RoadClass::Bridleway},
  };
  for (const auto& [value, road_class] : kTable) {
    if (value != highway) continue;
    // Links exist only for the classified road classes.
    if (link && road_class > RoadClass::Tertiary) return std::nullopt;
    return road_class;
  }
  return std::nullopt;
}

std::optional<Oneway> parseOneway(std::string_view value) {
  const std::string v = lower(trim(value));
  if (oneOf(v, {"yes", "true", "1"})) return Oneway::Forward;
  if (oneOf(v, {"-1", "reverse"})) return Oneway::Backward;
  if (oneOf(v, {"no", "false", "0", "reversible", "alternating"})) return Oneway::No;
  return std::nullopt;
}

Oneway impliedOneway(RoadClass road_class, bool link, bool roundabout) {
  return (road_class == RoadClass::Motorway || roundabout) ? Oneway::Forward : Oneway::No;
}

bool isVariableMaxspeed(std::string_view value) {
  return oneOf(lower(trim(value)), {"signals", "variable"});
}

std::optional<double> parseMaxspeed(std::string_view value) {
  std::string v = lower(trim(value.substr(0, value.find(';'))));
  if (v == "none" || v == "de:motorway" || v == "de:autobahn" || v == "unlimited") {
    return std::numeric_limits<double>::infinity();
  }
  if (v == "walk") return kWalkKmh;
  for (const auto& [zone, kmh] : kZoneLimits) {
    if (zone == v) return kmh;
  }
  std::string_view s(v);
  // "<CC>:zone30", "<CC>:zone:30", "<CC>:zone 30": the number is the limit.
  if (const auto colon = s.find(":zone"); colon != std::string_view::npos && colon <= 6) {
    s.remove_prefix(colon + 5);
    while (!s.empty() && (s.front() == ':' || isSpace(s.front()))) s.remove_prefix(1);
    const auto kmh = leadingNumber(s);
    if (!kmh || !trim(s).empty()) return std::nullopt;
    return kmh;
  }
  const auto number = leadingNumber(s);
  if (!number) return std::nullopt;
  const std::string_view unit = trim(s);
  if (unit.empty() || oneOf(unit, {"km/h", "kmh", "kph", "kmph"})) return number;
  if (unit == "mph") return *number * kKmhPerMph;
  if (unit == "knots" || unit == "kn") return *number * kKmhPerKnot;
  return std::nullopt;
}

double laneWidthM(RoadClass road_class) {
  switch (road_class) {
    case RoadClass::Motorway:
    case RoadClass::Trunk:
      return 3.75;
    case RoadClass::Primary:
    case RoadClass::Secondary:
      return 3.5;
    case RoadClass::Tertiary:
      return 3.25;
    case RoadClass::Unclassified:
    case RoadClass::Residential:
    case RoadClass::Road:
      return 3.0;
    case RoadClass::LivingStreet:
    case RoadClass::Service:
    case RoadClass::Busway:
      return 2.75;
    case RoadClass::Track:
      return 2.5;
    default:
      return 2.0;
  }
}

int defaultLanes(RoadClass road_class, bool link, bool oneway) {
  if (link) return 1;
  switch (road_class) {
    case RoadClass::Motorway:
      return oneway ? 2 : 4;
    case RoadClass::Trunk:
    case RoadClass::Primary:
      return 2;
    case RoadClass::Service:
    case RoadClass::Track:
      return 1;  // single lane shared by both directions
    default:
      return oneway ? 1 : 2;
  }
}

double defaultPathWidthM(RoadClass road_class, bool oneway) {
  switch (road_class) {
    case RoadClass::Pedestrian:
      return 6.0;
    case RoadClass::Cycleway:
      return oneway ? 1.6 : 2.0;
    case RoadClass::Path:
      return 1.5;
    default:
      return 2.0;  // footway, steps, bridleway
  }
}

void applyStreetTags(const osmium::TagList& tags, StreetWay& way, const std::string& where,
                     Diagnostics& diagnostics) {
  const char* highway = tags.get_value_by_key("highway", "");
  way.highway = highway;
  way.road_class = roadClassOf(highway, way.link).value_or(RoadClass::Road);
  const char* junction = tags.get_value_by_key("junction");
  way.roundabout = is(junction, "roundabout") || is(junction, "circular");

  way.oneway = impliedOneway(way.road_class, way.link, way.roundabout);
  if (const char* value = tags.get_value_by_key("oneway")) {
    if (const auto oneway = parseOneway(value)) {
      way.oneway = *oneway;
    } else {
      diagnostics.warn("bad-tag", where,
                       "oneway=\"" + std::string(value) + "\" not understood; taken as implied");
    }
  }

  if (const char* value = tags.get_value_by_key("lit")) {
    const std::string v = lower(value);
    if (v == "no" || v == "disused") {
      way.lit = Lit::No;
    } else if (v == "yes" || v == "24/7" || v == "automatic" || v == "limited" ||
               v == "interval" || v == "sunset-sunrise" || v == "dusk-dawn") {
      way.lit = Lit::Yes;
    } else {
      diagnostics.warn("bad-tag", where, "lit=\"" + std::string(value) + "\" not understood; ignored");
    }
  }

  const bool road = isVehicleRoad(way.road_class);
  if (road) applyLanes(tags, way, where, diagnostics);
  const auto width = readWidth(tags, "width", where, diagnostics);
  way.width_tagged = width.has_value();
  if (width) {
    way.width_m = *width;
  } else if (road) {
    way.width_m = std::max(way.lanes, 1) * laneWidthM(way.road_class);
  } else {
    way.width_m = defaultPathWidthM(way.road_class, way.oneway != Oneway::No);
  }

  if (const char* value = tags.get_value_by_key("maxspeed")) {
    const auto kmh = parseMaxspeed(value);
    if (kmh && *kmh > 0 && *kmh <= kMaxSpeedKmh) {
      way.maxspeed_kmh = kmh;
    } else if (kmh && std::isinf(*kmh)) {
      way.maxspeed_kmh = kmh;
    } else if (kmh) {
      diagnostics.warn("implausible-tag", where,
                       "maxspeed=" + std::string(value) + " is outside (0, 300] km/h; ignored");
    } else if (!isVariableMaxspeed(value)) {
      diagnostics.warn("bad-tag", where,
                       "maxspeed=\"" + std::string(value) + "\" is not a speed; ignored");
    }
  }

  way.sidewalk_width_m = kDefaultSidewalkWidthM;
  if (road) {
    applySidewalk(tags, way, where, diagnostics);
    applyCycleway(tags, way);
  }
  way.name = tags.get_value_by_key("name", "");
  way.surface = lower(tags.get_value_by_key("surface", ""));

  const char* bridge = tags.get_value_by_key("bridge");
  way.bridge = bridge && !is(bridge, "no");
  const char* tunnel = tags.get_value_by_key("tunnel");
  way.tunnel = tunnel && !is(tunnel, "no") && !is(tunnel, "building_passage");
  way.layer = way.bridge ? 1 : 0;
  if (const char* value = tags.get_value_by_key("layer")) {
    int layer = 0;
    const auto [end, ec] =
        std::from_chars(value + (value[0] == '+'), value + std::strlen(value), layer);
    if (ec != std::errc() || *end != '\0') {
      diagnostics.warn("bad-tag", where, "layer=\"" + std::string(value) + "\" is not an integer");
    } else if (layer < -5 || layer > 5) {
      diagnostics.warn("implausible-tag", where,
                       "layer=" + std::string(value) + " is outside -5..5; ignored");
    } else {
      way.layer = layer;
    }
  }

  way.crossing = is(tags.get_value_by_key("footway"), "crossing") ||
                 is(tags.get_value_by_key("cycleway"), "crossing") ||
                 is(tags.get_value_by_key("path"), "crossing");
  if (way.crossing) way.crossing_kind = crossingKindOf(tags);
}

CrossingKind crossingKindOf(const osmium::TagList& tags) {
  if (is(tags.get_value_by_key("crossing_ref"), "zebra")) return CrossingKind::Zebra;
  const char* crossing = tags.get_value_by_key("crossing");
  if (!crossing) return CrossingKind::Zebra;
  const std::string v = lower(crossing);
  if (v == "traffic_signals") return CrossingKind::TrafficSignals;
  if (v == "unmarked" || v == "no" || v == "informal" || v == "island") {
    return CrossingKind::Unmarked;
  }
  return CrossingKind::Zebra;
}


}  // namespace polis
