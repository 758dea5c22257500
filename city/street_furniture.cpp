#include "city/street_furniture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace polis {
namespace {

constexpr double kCellM = 25;

struct Segment {
  glm::dvec2 a, b;  // along the way's node order
  bool vehicle;
};

// Segments bucketed by the grid cells their bounding boxes touch: a lookup reads the cells
// within reach instead of every street of the city.
class SegmentGrid {
 public:
  explicit SegmentGrid(std::vector<Segment> segments) : m_segments(std::move(segments)) {
    for (uint32_t i = 0; i < m_segments.size(); ++i) {
      const Segment& s = m_segments[i];
      const glm::ivec2 lo = cell(glm::min(s.a, s.b)), hi = cell(glm::max(s.a, s.b));
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) m_cells[key(x, y)].push_back(i);
    }
  }

  // Nearest segment within `reach` (vehicle roads only when asked), with the closest point.
  const Segment* nearest(glm::dvec2 p, double reach, bool vehicle_only, glm::dvec2& closest) const {
    const glm::ivec2 lo = cell(p - reach), hi = cell(p + reach);
    const Segment* best = nullptr;
    double best_d2 = reach * reach;
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const auto it = m_cells.find(key(x, y));
        if (it == m_cells.end()) continue;
        for (uint32_t i : it->second) {
          const Segment& s = m_segments[i];
          if (vehicle_only && !s.vehicle) continue;
          const glm::dvec2 ab = s.b - s.a;
          const double len2 = glm::dot(ab, ab);
          const double t = len2 > 0 ? std::clamp(glm::dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
          const glm::dvec2 q = s.a + ab * t;
          const double d2 = glm::dot(p - q, p - q);
          // Ties (a segment listed in several cells, or two meeting at a node) keep the first.
          if (d2 < best_d2) {
            best_d2 = d2;
            best = &s;
            closest = q;
          }
        }
      }
    return best;
  }

 private:
  static glm::ivec2 cell(glm::dvec2 p) {
    return {static_cast<int>(std::floor(p.x / kCellM)), static_cast<int>(std::floor(p.y / kCellM))};
  }
  static int64_t key(int x, int y) {
    return (static_cast<int64_t>(x) << 32) ^ static_cast<uint32_t>(y);
  }
  std::vector<Segment> m_segments;
  std::unordered_map<int64_t, std::vector<uint32_t>> m_cells;
};

std::vector<Segment> segmentsOf(const std::vector<StreetWay>& streets,
                                const std::vector<StreetNode>& nodes) {
  std::vector<Segment> segments;
  for (const StreetWay& way : streets) {
    // Bridges and tunnels pass over or under what stands on the ground.
    if (way.bridge || way.tunnel) continue;
    const bool vehicle = isVehicleRoad(way.road_class);
    for (std::size_t i = 0; i + 1 < way.nodes.size(); ++i)
      segments.push_back({nodes[way.nodes[i]].position, nodes[way.nodes[i + 1]].position, vehicle});
  }
  return segments;
}

}  // namespace

FurnitureStyles defaultFurnitureStyles() {
  using O = FurnitureOrientation;
  FurnitureStyles styles;
  auto set = [&](FurnitureKind kind, float height, O orientation) {
    styles[static_cast<std::size_t>(kind)] = {height, orientation, 0};
  };
  set(FurnitureKind::StreetLamp, 5.0f, O::FaceRoad);
  set(FurnitureKind::TrafficSignals, 3.5f, O::AlongRoad);
  set(FurnitureKind::Bench, 0.9f, O::FaceRoad);
  set(FurnitureKind::PostBox, 1.3f, O::FaceRoad);
  set(FurnitureKind::Telephone, 2.3f, O::FaceRoad);
  set(FurnitureKind::WasteBasket, 0.9f, O::FaceRoad);
  set(FurnitureKind::Bollard, 1.0f, O::Free);
  set(FurnitureKind::FireHydrant, 0.8f, O::Free);
  set(FurnitureKind::BusStop, 2.6f, O::FaceRoad);
  set(FurnitureKind::BusShelter, 2.6f, O::FaceRoad);
  return styles;
}

float rotationFacing(glm::dvec2 heading) {
  // Turning by r takes the front (0, -1) to (sin r, -cos r); that equals the heading's unit
  // vector (cos h, sin h) for r = h + pi/2.
  return static_cast<float>(std::atan2(heading.y, heading.x) + std::numbers::pi / 2);
}

std::vector<FurnitureInstance> placeFurniture(const std::vector<FurnitureRecord>& records,
                                              const std::vector<StreetWay>& streets,
                                              const std::vector<StreetNode>& street_nodes,
                                              const FurnitureStyles& styles,
                                              const GroundHeightFn& ground_height,
                                              FurnitureStats* stats) {
  FurnitureStats counts;
  std::vector<FurnitureInstance> out;
  out.reserve(records.size());
  const SegmentGrid grid(segmentsOf(streets, street_nodes));
  for (const FurnitureRecord& record : records) {
    const FurnitureStyle& style = styles[static_cast<std::size_t>(record.kind)];
    FurnitureInstance instance;
    instance.kind = record.kind;
    instance.height_m = style.height_m;
    const double z = ground_height ? ground_height(record.position.x, record.position.y) : 0.0;
    instance.position = glm::vec3(glm::dvec3(record.position, z));
    if (style.orientation != FurnitureOrientation::Free) {
      const bool along = style.orientation == FurnitureOrientation::AlongRoad;
      glm::dvec2 closest(0);
      const Segment* road = grid.nearest(record.position, kFurnitureRoadReachM, along, closest);
      if (!road) {
        ++counts.without_road;
      } else if (along) {
        // A signal faces the traffic it stops: drivers going along the node order see it from
        // ahead, so it looks back against that order; backward signals serve the other way.
        const glm::dvec2 forward = road->b - road->a;
        instance.rotation_rad =
            rotationFacing(record.direction == NodeDirection::Backward ? forward : -forward);
      } else {
        glm::dvec2 to_road = closest - record.position;
        // On the centre line itself: face across the road, to its left.
        if (glm::dot(to_road, to_road) < 1e-6) {
          const glm::dvec2 d = road->b - road->a;
          to_road = {-d.y, d.x};
        }
        instance.rotation_rad = rotationFacing(to_road);
      }
    }
    instance.rotation_rad += static_cast<float>(style.yaw_deg * std::numbers::pi / 180);
    ++counts.per_kind[static_cast<std::size_t>(record.kind)];
    out.push_back(instance);
  }
  if (stats) *stats = counts;
  return out;
}

}  // namespace polis
