#include "importers/osm_facade_tags.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "grammar/shop_kinds.hpp"
#include "importers/facade_placement.hpp"

namespace polis {
namespace {

// A closed shop way larger than this across is a mall or a market square, not a shop front.
constexpr double kMaxShopAreaSpanM = 120.0;
constexpr double kMetresPerDegree = 111'320.0;

}  // namespace

// The values facades read, found in one pass over the tags: every node and way of the file
// passes through here, and one lookup per key would scan the tag list once per key.
struct FacadeTagValues {
  const char* entrance = nullptr;
  const char* door = nullptr;
  const char* shop = nullptr;
  const char* amenity = nullptr;
  const char* building = nullptr;
  const char* building_part = nullptr;
  const char* building_use = nullptr;
  const char* religion = nullptr;
  const char* opening_hours = nullptr;

  explicit FacadeTagValues(const osmium::TagList& tags) {
    for (const osmium::Tag& tag : tags) {
      if (const char** slot = slotFor(tag.key())) *slot = tag.value();
    }
  }

  bool isBuildingOrPart() const {
    return (building && std::strcmp(building, "no") != 0) ||
           (building_part && std::strcmp(building_part, "no") != 0);
  }

  // shop=* first (a cafe tagged shop=coffee is that shop), then the amenities that have a
  // shop front. 0 when neither applies.
  uint32_t shopKind() const {
    if (shop) {
      if (const uint32_t kind = grammar::shopKindFromOsmShop(shop)) return kind;
    }
    return amenity ? grammar::shopKindFromOsmAmenity(amenity) : 0;
  }

 private:
  // Inline and stopping at the first difference: most keys differ from `literal` within a
  // character or two, and a strcmp call costs more than that.
  template <std::size_t N>
  static bool is(const char* k, const char (&literal)[N]) {
    for (std::size_t i = 0; i < N; ++i)
      if (k[i] != literal[i]) return false;
    return true;
  }
  template <std::size_t N>
  static bool startsWith(const char* k, const char (&literal)[N]) {
    for (std::size_t i = 0; i + 1 < N; ++i)
      if (k[i] != literal[i]) return false;
    return true;
  }

  const char** slotFor(const char* k) {
    switch (k[0]) {  // the first letter rules out almost every key with one comparison
      case 'a':
        if (is(k, "amenity")) return &amenity;
        break;
      case 'b':
        if (!startsWith(k, "building")) break;
        if (k[8] == '\0') return &building;
        if (is(k + 8, ":part")) return &building_part;
        if (is(k + 8, ":use")) return &building_use;
        break;
      case 'd':
        if (is(k, "door")) return &door;
        break;
      case 'e':
        if (is(k, "entrance")) return &entrance;
        break;
      case 'o':
        if (is(k, "opening_hours")) return &opening_hours;
        break;
      case 'r':
        if (is(k, "religion")) return &religion;
        break;
      case 's':
        if (is(k, "shop")) return &shop;
        break;
      default:
        break;
    }
    return nullptr;
  }
};

namespace {

std::string orEmpty(const char* value) { return value ? std::string(value) : std::string(); }

}  // namespace

std::optional<EntranceKind> entranceKindFromOsm(std::string_view value) {
  if (value.empty() || value == "no") return std::nullopt;
  if (value == "main") return EntranceKind::Main;
  // Doors the public does not use: the facade draws them plainer.
  for (std::string_view service :
       {"service", "emergency", "garage", "parking", "delivery", "rescue_service", "exit"}) {
    if (value == service) return EntranceKind::Service;
  }
  return EntranceKind::Other;  // yes, home, staircase, secondary, shop, ...
}

uint64_t OsmFacadeHandler::key(bool from_way, int64_t id) {
  return (static_cast<uint64_t>(id) << 1) | (from_way ? 0u : 1u);
}

uint64_t OsmFacadeHandler::filterBit(uint64_t value) {
  return (value * 0x9E3779B97F4A7C15ull) >> (64 - kFilterBits);
}

bool OsmFacadeHandler::testBit(const std::vector<uint64_t>& filter, uint64_t value) {
  if (filter.empty()) return false;
  const uint64_t bit = filterBit(value);
  return (filter[bit / 64] >> (bit % 64)) & 1u;
}

void OsmFacadeHandler::setBit(std::vector<uint64_t>& filter, uint64_t value) {
  if (filter.empty()) filter.assign((std::size_t{1} << kFilterBits) / 64, 0);
  const uint64_t bit = filterBit(value);
  filter[bit / 64] |= uint64_t{1} << (bit % 64);
}

void OsmFacadeHandler::node(const osmium::Node& node) {
  const osmium::TagList& tags = node.tags();
  if (tags.empty() || !node.location().valid()) return;
  const double lat = node.location().lat_without_check();
  const double lon = node.location().lon_without_check();

  const FacadeTagValues values(tags);
  std::optional<EntranceKind> kind;
  if (values.entrance) {
    kind = entranceKindFromOsm(values.entrance);
  } else if (values.door) {
    // door=* describes how the door opens (hinged, sliding, ...), never its use.
    if (values.door[0] != '\0' && std::strcmp(values.door, "no") != 0) kind = EntranceKind::Other;
  }
  if (kind) {
    if (!m_entrances.empty() && m_entrances.back().node_id >= node.id()) m_entrances_sorted = false;
    m_entrances.push_back({node.id(), lat, lon, *kind});
    setBit(m_entrance_filter, static_cast<uint64_t>(node.id()));
  }
  if (const uint32_t shop = values.shopKind())
    m_shops.push_back({lat, lon, shop, node.id(), false,
                       values.opening_hours ? values.opening_hours : ""});
}

void OsmFacadeHandler::way(const osmium::Way& way) {
  const osmium::TagList& tags = way.tags();
  // Buildings and shop areas are closed; open ways (streets, most of the rest) are not read.
  // The size first: is_closed() reads the first and last node, which a way without nodes lacks.
  if (tags.empty() || way.nodes().size() < 4 || !way.is_closed()) return;
  const FacadeTagValues values(tags);
  if (values.isBuildingOrPart()) {
    // The area assembled from this way has the same nodes and tags; reading them here saves
    // scanning the tags twice.
    AreaHints hints;
    hints.area_key = key(true, way.id());
    collectEntrances(way.nodes(), hints);
    keepHints(values, std::move(hints));
    return;
  }
  const uint32_t shop = values.shopKind();
  if (shop == 0) return;
  // The centre of the ring's vertices (closing node left out) is close enough for a shop
  // that only needs to pick the building and the wall nearest to it.
  double lat_min = 90, lat_max = -90, lon_min = 180, lon_max = -180, lat_sum = 0, lon_sum = 0;
  const std::size_t n = way.nodes().size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const osmium::Location location = way.nodes()[i].location();
    if (!location.valid()) return;  // missing nodes: nothing reliable to place
    const double lat = location.lat_without_check(), lon = location.lon_without_check();
    lat_min = std::min(lat_min, lat), lat_max = std::max(lat_max, lat);
    lon_min = std::min(lon_min, lon), lon_max = std::max(lon_max, lon);
    lat_sum += lat, lon_sum += lon;
  }
  const double lat_centre = lat_sum / static_cast<double>(n);
  const double span_m =
      kMetresPerDegree *
      std::max(lat_max - lat_min, (lon_max - lon_min) * std::cos(lat_centre * M_PI / 180.0));
  if (span_m > kMaxShopAreaSpanM) return;
  m_shops.push_back({lat_centre, lon_sum / static_cast<double>(n), shop, way.id(), true,
                     values.opening_hours ? values.opening_hours : ""});
}

void OsmFacadeHandler::area(const osmium::Area& area) {
  if (area.from_way()) return;  // read in way()
  const FacadeTagValues values(area.tags());
  if (!values.isBuildingOrPart()) return;
  AreaHints hints;
  hints.area_key = key(false, area.orig_id());
  for (const auto& outer : area.outer_rings()) {
    collectEntrances(outer, hints);
    for (const auto& inner : area.inner_rings(outer)) collectEntrances(inner, hints);  // courtyards
  }
  keepHints(values, std::move(hints));
}

const OsmFacadeHandler::GeoEntrance* OsmFacadeHandler::findEntrance(int64_t node_id) {
  if (!m_entrances_sorted) {
    // Hand-edited files may list nodes out of order; sort once, on the first lookup.
    std::stable_sort(
        m_entrances.begin(), m_entrances.end(),
        [](const GeoEntrance& a, const GeoEntrance& b) { return a.node_id < b.node_id; });
    m_entrances_sorted = true;
  }
  const auto it = std::lower_bound(m_entrances.begin(), m_entrances.end(), node_id,
                                   [](const GeoEntrance& e, int64_t id) { return e.node_id < id; });
  return it != m_entrances.end() && it->node_id == node_id ? &*it : nullptr;
}

void OsmFacadeHandler::collectEntrances(const osmium::NodeRefList& ring, AreaHints& hints) {
  if (m_entrances.empty()) return;
  const std::size_t first = m_hint_entrances.size() - hints.entrance_count;
  for (const osmium::NodeRef& nr : ring) {
    // Nearly every node is no entrance: the filter says so without a search.
    if (!testBit(m_entrance_filter, static_cast<uint64_t>(nr.ref())) || !findEntrance(nr.ref()))
      continue;
    // Rings repeat their first node at the end; shared nodes appear once per building.
    const auto begin = m_hint_entrances.begin() + static_cast<std::ptrdiff_t>(first);
    if (std::find(begin, m_hint_entrances.end(), nr.ref()) != m_hint_entrances.end()) continue;
    if (hints.entrance_count == 0) hints.first_entrance = static_cast<uint32_t>(first);
    m_hint_entrances.push_back(nr.ref());
    ++hints.entrance_count;
  }
}

void OsmFacadeHandler::keepHints(const FacadeTagValues& values, AreaHints&& hints) {
  hints.shop_kind = values.shopKind();
  if (hints.entrance_count == 0 && hints.shop_kind == 0 && !values.building_use &&
      !values.amenity && !values.religion) {
    return;
  }
  hints.building_use = orEmpty(values.building_use);
  hints.amenity = orEmpty(values.amenity);
  hints.religion = orEmpty(values.religion);
  setBit(m_hint_filter, hints.area_key);
  m_hints.push_back(std::move(hints));
}

void OsmFacadeHandler::finish(const LocalFrame& frame, std::vector<BuildingRecord>& buildings,
                              std::vector<BuildingRecord>& replaced_outlines,
                              FacadeTagCounts& counts) {
  // Way keys arrive in file order, relation keys whenever a relation completes: sort an index.
  std::vector<std::pair<uint64_t, uint32_t>> by_key(m_hints.size());
  for (std::size_t i = 0; i < m_hints.size(); ++i)
    by_key[i] = {m_hints[i].area_key, static_cast<uint32_t>(i)};
  std::sort(by_key.begin(), by_key.end());
  auto attach = [&](BuildingRecord& record) {
    const uint64_t k = key(record.osm_type == OsmType::Way, record.osm_id);
    if (!testBit(m_hint_filter, k)) return;
    const auto it =
        std::lower_bound(by_key.begin(), by_key.end(), std::pair<uint64_t, uint32_t>{k, 0});
    if (it == by_key.end() || it->first != k) return;
    const AreaHints& hints = m_hints[it->second];
    for (uint32_t i = 0; i < hints.entrance_count; ++i) {
      const int64_t id = m_hint_entrances[hints.first_entrance + i];
      const GeoEntrance& e = *findEntrance(id);
      record.entrances.push_back({frame.toLocal2d(e.lat_deg, e.lon_deg), e.kind, id});
    }
    record.shop_kind = hints.shop_kind;
    record.building_use = hints.building_use;
    record.amenity = hints.amenity;
    record.religion = hints.religion;
  };
  for (BuildingRecord& record : buildings) attach(record);
  for (BuildingRecord& record : replaced_outlines) attach(record);
  counts.entrances_moved_to_parts = inheritFromReplacedOutlines(replaced_outlines, buildings);

  std::vector<ShopRecord> shops;
  shops.reserve(m_shops.size());
  for (const GeoShop& s : m_shops) {
    shops.push_back(
        {frame.toLocal2d(s.lat_deg, s.lon_deg), s.kind, s.osm_id, s.from_way, s.opening_hours});
  }
  counts.shop_points = shops.size();
  counts.shops_in_buildings = placeShops(shops, buildings);

  counts.entrance_nodes = m_entrances.size();
  std::vector<int64_t> placed;
  for (const BuildingRecord& record : buildings) {
    for (const EntranceRecord& e : record.entrances) placed.push_back(e.osm_node_id);
    counts.buildings_with_entrances += !record.entrances.empty();
    counts.buildings_with_shop_tag += record.shop_kind != 0;
    counts.buildings_with_shops += record.shop_kind != 0 || !record.shops.empty();
  }
  std::sort(placed.begin(), placed.end());
  counts.entrances_on_buildings =
      static_cast<std::size_t>(std::unique(placed.begin(), placed.end()) - placed.begin());
  *this = OsmFacadeHandler();
}

std::string facadeSummary(const FacadeTagCounts& c) {
  char line[320];
  std::snprintf(line, sizeof line,
                "facades: entrances %zu of %zu nodes on %zu buildings (%zu moved from outlines "
                "to parts); shops %zu of %zu in buildings, %zu buildings tagged shop, %zu with "
                "a shop\n",
                c.entrances_on_buildings, c.entrance_nodes, c.buildings_with_entrances,
                c.entrances_moved_to_parts, c.shops_in_buildings, c.shop_points,
                c.buildings_with_shop_tag, c.buildings_with_shops);
  return line;
}

}  // namespace polis
