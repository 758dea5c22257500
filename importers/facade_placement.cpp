#include "importers/facade_placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <limits>
#include <optional>
#include <unordered_map>

#include "importers/footprint_geometry.hpp"

namespace polis {
namespace {

// Most buildings cover one or two cells, and a cell holds a handful of footprints or shops.
constexpr double kCellM = 64.0;
// Boxes spanning more cells than this (broken outlines across the extract) are kept in one
// list that every query scans, so one bad record cannot fill the grid.
constexpr int64_t kMaxCellsPerBox = 1024;
// Cells of the shop grid at most (4 MiB of cell starts): cells grow for region-sized extracts.
constexpr double kMaxShopCells = 1 << 20;
// Outlines contain their parts up to the tolerance the part replacement uses.
constexpr double kPartInOutlineM = 0.05;

struct Box {
  glm::dvec2 lo{std::numeric_limits<double>::max()};
  glm::dvec2 hi{-std::numeric_limits<double>::max()};
  void extend(glm::dvec2 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool overlaps(const Box& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y;
  }
};

int64_t cellOf(double v) { return static_cast<int64_t>(std::floor(v / kCellM)); }
uint64_t cellKey(int64_t x, int64_t y) {
  return (static_cast<uint64_t>(x) << 32) ^ (static_cast<uint64_t>(y) & 0xffffffffu);
}

Box boxOf(const BuildingRecord& record, double margin) {
  Box box;
  for (const Polygon& polygon : record.polygons)
    for (glm::dvec2 p : polygon.outer) box.extend(p);
  box.lo -= glm::dvec2(margin);
  box.hi += glm::dvec2(margin);
  return box;
}

// Buildings by the grid cells their (margin-grown) boxes cover.
class BoxGrid {
 public:
  BoxGrid(const std::vector<BuildingRecord>& buildings, double margin, bool parts_only)
      : m_boxes(buildings.size()), m_stamp(buildings.size(), 0) {
    for (std::size_t i = 0; i < buildings.size(); ++i) {
      if (buildings[i].polygons.empty() || (parts_only && !buildings[i].is_part)) continue;
      const Box box = m_boxes[i] = boxOf(buildings[i], margin);
      const int64_t x0 = cell(box.lo.x), x1 = cell(box.hi.x);
      const int64_t y0 = cell(box.lo.y), y1 = cell(box.hi.y);
      if ((x1 - x0 + 1) * (y1 - y0 + 1) > kMaxCellsPerBox) {
        m_large.push_back(static_cast<uint32_t>(i));
        continue;
      }
      for (int64_t y = y0; y <= y1; ++y)
        for (int64_t x = x0; x <= x1; ++x) m_cells[key(x, y)].push_back(static_cast<uint32_t>(i));
    }
  }

  // Calls visit(index) once for each building whose box overlaps `query`.
  template <typename Visit>
  void visit(const Box& query, Visit&& visit) {
    ++m_round;
    auto offer = [&](uint32_t i) {
      if (m_stamp[i] == m_round || !m_boxes[i].overlaps(query)) return;
      m_stamp[i] = m_round;
      visit(i);
    };
    for (int64_t y = cell(query.lo.y); y <= cell(query.hi.y); ++y) {
      for (int64_t x = cell(query.lo.x); x <= cell(query.hi.x); ++x) {
        const auto it = m_cells.find(key(x, y));
        if (it == m_cells.end()) continue;
        for (uint32_t i : it->second) offer(i);
      }
    }
    for (uint32_t i : m_large) offer(i);
  }

 private:
  static int64_t cell(double v) { return cellOf(v); }
  static uint64_t key(int64_t x, int64_t y) { return cellKey(x, y); }

  std::vector<Box> m_boxes;
  std::vector<uint32_t> m_stamp;  // m_round when last visited: each building once per query
  uint32_t m_round = 0;
  std::unordered_map<uint64_t, std::vector<uint32_t>> m_cells;
  std::vector<uint32_t> m_large;
};

Box pointBox(glm::dvec2 p) { return Box{p, p}; }

double distanceToWalls(const BuildingRecord& record, glm::dvec2 p) {
  double best = std::numeric_limits<double>::max();
  for (const Polygon& polygon : record.polygons) {
    best = std::min(best, distanceToRing(polygon.outer, p));
    for (const Ring& hole : polygon.holes) best = std::min(best, distanceToRing(hole, p));
  }
  return best;
}

bool hasEntrance(const BuildingRecord& record, int64_t node_id) {
  return std::any_of(record.entrances.begin(), record.entrances.end(),
                     [&](const EntranceRecord& e) { return e.osm_node_id == node_id; });
}

bool standsOnGround(const BuildingRecord& record) {
  return record.min_height_m.value_or(0) <= 0 && record.min_level.value_or(0) <= 0;
}

double baseHeight(const BuildingRecord& record) {
  if (record.min_height_m) return *record.min_height_m;
  return record.min_level.value_or(0) * 3.0;  // as building_spec's storey height
}

double footprintArea(const BuildingRecord& record) {
  double area = 0;
  for (const Polygon& polygon : record.polygons) area += std::abs(signedArea(polygon.outer));
  return area;
}

void inheritHints(const BuildingRecord& outline, BuildingRecord& part) {
  if (part.building_use.empty()) part.building_use = outline.building_use;
  if (part.amenity.empty()) part.amenity = outline.amenity;
  if (part.religion.empty()) part.religion = outline.religion;
  if (part.outline_type.empty()) part.outline_type = outline.building_type;
  if (part.shop_kind == 0 && standsOnGround(part)) part.shop_kind = outline.shop_kind;
}

}  // namespace

std::size_t inheritFromReplacedOutlines(const std::vector<BuildingRecord>& outlines,
                                        std::vector<BuildingRecord>& buildings) {
  if (outlines.empty()) return 0;
  BoxGrid parts(buildings, kEntrancePartWallM, /*parts_only=*/true);
  std::vector<std::optional<glm::dvec2>> interior(buildings.size());
  std::vector<bool> interior_done(buildings.size(), false);
  std::size_t moved = 0;
  for (const BuildingRecord& outline : outlines) {
    for (const EntranceRecord& entrance : outline.entrances) {
      std::size_t best = buildings.size();
      double best_m = kEntrancePartWallM;
      parts.visit(pointBox(entrance.position), [&](uint32_t i) {
        const double d = distanceToWalls(buildings[i], entrance.position);
        if (d <= best_m) best = i, best_m = d;
      });
      if (best == buildings.size() || hasEntrance(buildings[best], entrance.osm_node_id)) continue;
      buildings[best].entrances.push_back(entrance);
      ++moved;
    }
    parts.visit(boxOf(outline, kPartInOutlineM), [&](uint32_t i) {
      if (!interior_done[i]) {
        for (const Polygon& polygon : buildings[i].polygons) {
          if ((interior[i] = interiorPoint(polygon))) break;
        }
        interior_done[i] = true;
      }
      if (!interior[i]) return;
      for (const Polygon& polygon : outline.polygons) {
        if (pointInPolygon(polygon, *interior[i], kPartInOutlineM)) {
          inheritHints(outline, buildings[i]);
          return;
        }
      }
    });
  }
  return moved;
}

std::size_t placeShops(const std::vector<ShopRecord>& shops,
                       std::vector<BuildingRecord>& buildings) {
  if (shops.empty() || buildings.empty()) return 0;
  // A dense grid (cell lists in one array) over the shops' extent, which are few and lie in
  // a city's centres: each building looks up the cells its box covers, most of them empty,
  // with no hashing and no allocation per building.
  Box extent;
  for (const ShopRecord& shop : shops) extent.extend(shop.position);
  const glm::dvec2 size = extent.hi - extent.lo;
  // Coarser cells where the shops spread over a region, so the grid stays about a megabyte.
  const double cell_m = std::max(kCellM, std::sqrt(size.x * size.y / double(kMaxShopCells)));
  const auto nx = static_cast<int64_t>(size.x / cell_m) + 1;
  const auto ny = static_cast<int64_t>(size.y / cell_m) + 1;
  auto cellIndex = [&](int64_t x, int64_t y) { return static_cast<std::size_t>(y * nx + x); };
  auto column = [&](double v) {
    return static_cast<int64_t>(std::floor((v - extent.lo.x) / cell_m));
  };
  auto row = [&](double v) { return static_cast<int64_t>(std::floor((v - extent.lo.y) / cell_m)); };
  std::vector<uint32_t> cell_start(static_cast<std::size_t>(nx * ny) + 1, 0);
  std::vector<uint32_t> cell_shops(shops.size());
  for (const ShopRecord& shop : shops)
    ++cell_start[cellIndex(column(shop.position.x), row(shop.position.y)) + 1];
  for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
  {
    std::vector<uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t s = 0; s < shops.size(); ++s)
      cell_shops[fill[cellIndex(column(shops[s].position.x), row(shops[s].position.y))]++] =
          static_cast<uint32_t>(s);
  }

  struct Best {
    std::size_t building;
    double base_m, area_m2;
  };
  std::vector<Best> best(shops.size(), Best{buildings.size(), 0, 0});
  auto consider = [&](std::size_t i, const Box& box, uint32_t s, double& area) {
    const glm::dvec2 p = shops[s].position;
    if (!box.overlaps(pointBox(p))) return;
    const BuildingRecord& record = buildings[i];
    const bool inside =
        std::any_of(record.polygons.begin(), record.polygons.end(), [&](const Polygon& polygon) {
          return pointInPolygon(polygon, p, kShopFootprintToleranceM);
        });
    if (!inside) return;
    const double base = baseHeight(record);
    if (area < 0) area = footprintArea(record);
    Best& b = best[s];
    if (b.building == buildings.size() || base < b.base_m || (base == b.base_m && area < b.area_m2))
      b = {i, base, area};
  };
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    if (buildings[i].polygons.empty()) continue;
    const Box box = boxOf(buildings[i], kShopFootprintToleranceM);
    const int64_t x0 = std::max<int64_t>(column(box.lo.x), 0);
    const int64_t x1 = std::min<int64_t>(column(box.hi.x), nx - 1);
    const int64_t y0 = std::max<int64_t>(row(box.lo.y), 0);
    const int64_t y1 = std::min<int64_t>(row(box.hi.y), ny - 1);
    double area = -1;  // computed once, for buildings that contain a shop
    for (int64_t y = y0; y <= y1; ++y) {
      for (int64_t x = x0; x <= x1; ++x) {
        const std::size_t c = cellIndex(x, y);
        for (uint32_t k = cell_start[c]; k < cell_start[c + 1]; ++k)
          consider(i, box, cell_shops[k], area);
      }
    }
  }
  std::size_t placed = 0;
  for (std::size_t s = 0; s < shops.size(); ++s) {
    if (best[s].building == buildings.size()) continue;
    buildings[best[s].building].shops.push_back(shops[s]);
    ++placed;
  }
  return placed;
}

}  // namespace polis
