#include "importers/building_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <limits>
#include <unordered_map>

#include "importers/footprint_geometry.hpp"

namespace polis {
namespace {

// Typical building:part is 5-50 m across; one cell holds a handful of part points.
constexpr double kGridCellM = 64.0;

struct Box {
  glm::dvec2 min{std::numeric_limits<double>::infinity()};
  glm::dvec2 max{-std::numeric_limits<double>::infinity()};
  void extend(glm::dvec2 p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  bool contains(glm::dvec2 p, double margin) const {
    return p.x >= min.x - margin && p.x <= max.x + margin && p.y >= min.y - margin &&
           p.y <= max.y + margin;
  }
};

class PointGrid {
 public:
  void insert(glm::dvec2 p) {
    m_cells[key(cell(p.x), cell(p.y))].push_back(p);
    m_points.push_back(p);
  }

  // Calls `visit(point)` for every stored point in cells overlapping `box`; stops when it
  // returns true. Returns whether it stopped.
  template <typename Visit>
  bool anyIn(const Box& box, double margin, Visit&& visit) const {
    const int64_t x0 = cell(box.min.x - margin), x1 = cell(box.max.x + margin);
    const int64_t y0 = cell(box.min.y - margin), y1 = cell(box.max.y + margin);
    const double cells = double(x1 - x0 + 1) * double(y1 - y0 + 1);
    if (cells > double(m_points.size())) {
      // A huge outline (or a broken one spanning the extract): scanning all points is cheaper.
      return std::any_of(m_points.begin(), m_points.end(),
                         [&](glm::dvec2 p) { return box.contains(p, margin) && visit(p); });
    }
    for (int64_t y = y0; y <= y1; ++y) {
      for (int64_t x = x0; x <= x1; ++x) {
        const auto it = m_cells.find(key(x, y));
        if (it == m_cells.end()) continue;
        for (glm::dvec2 p : it->second) {
          if (box.contains(p, margin) && visit(p)) return true;
        }
      }
    }
    return false;
  }

 private:
  static int64_t cell(double v) { return static_cast<int64_t>(std::floor(v / kGridCellM)); }
  static uint64_t key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) << 32) ^ (static_cast<uint64_t>(y) & 0xffffffffu);
  }

  std::unordered_map<uint64_t, std::vector<glm::dvec2>> m_cells;
  std::vector<glm::dvec2> m_points;
};

}  // namespace

std::size_t removeOutlinesReplacedByParts(std::vector<BuildingRecord>& buildings,
                                          std::vector<BuildingRecord>* removed) {
  PointGrid part_points;
  for (const auto& record : buildings) {
    if (!record.is_part) continue;
    for (const auto& polygon : record.polygons) {
      if (const auto p = interiorPoint(polygon)) part_points.insert(*p);
    }
  }

  std::vector<bool> replaced(buildings.size(), false);
  std::size_t count = 0;
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    const auto& record = buildings[i];
    if (record.is_part) continue;
    for (const auto& polygon : record.polygons) {
      Box box;
      for (glm::dvec2 p : polygon.outer) box.extend(p);
      const bool has_part = part_points.anyIn(box, kPartContainmentToleranceM, [&](glm::dvec2 p) {
        return pointInPolygon(polygon, p, kPartContainmentToleranceM);
      });
      if (has_part) {
        replaced[i] = true;
        ++count;
        break;
      }
    }
  }
  if (count == 0) return 0;

  std::size_t out = 0;
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    if (!replaced[i]) {
      if (out != i) buildings[out] = std::move(buildings[i]);
      ++out;
    } else if (removed) {
      removed->push_back(std::move(buildings[i]));
    }
  }
  buildings.resize(out);
  return count;
}

}  // namespace polis
