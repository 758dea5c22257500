#include "city/street_lamps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace polis {
namespace {

constexpr double kGridCellM = 20;
constexpr float kDegToRad = float(std::numbers::pi / 180);

// Lamp positions bucketed in square cells: "is there one within r?" reads a few cells.
class PointGrid {
 public:
  void add(glm::dvec2 p) { m_cells[key(cellOf(p.x), cellOf(p.y))].push_back(p); }
  bool anyWithin(glm::dvec2 p, double r) const {
    const int x0 = cellOf(p.x - r), x1 = cellOf(p.x + r), y0 = cellOf(p.y - r), y1 = cellOf(p.y + r);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const auto it = m_cells.find(key(x, y));
        if (it == m_cells.end()) continue;
        for (const glm::dvec2& q : it->second)
          if (glm::dot(p - q, p - q) < r * r) return true;
      }
    return false;
  }

 private:
  static int cellOf(double v) { return static_cast<int>(std::floor(v / kGridCellM)); }
  static int64_t key(int x, int y) { return (static_cast<int64_t>(x) << 32) ^ static_cast<uint32_t>(y); }
  std::unordered_map<int64_t, std::vector<glm::dvec2>> m_cells;
};

bool wayIsLit(const StreetWay& way) {
  if (way.lit == Lit::No) return false;
  if (way.lit == Lit::Yes) return true;
  return roadLighting(way.road_class).lit_by_default;
}

}  // namespace

RoadLighting roadLighting(RoadClass c) {
  switch (c) {
    case RoadClass::Motorway:
    case RoadClass::Trunk:
      return {false, 40, 10};  // lit only where tagged: most are not, outside junctions
    case RoadClass::Primary:
      return {true, 30, 9};
    case RoadClass::Secondary:
      return {true, 32, 8};
    case RoadClass::Tertiary:
      return {true, 35, 7};
    case RoadClass::Unclassified:
    case RoadClass::Residential:
    case RoadClass::Road:
    case RoadClass::Busway:
      return {true, 38, 6};
    case RoadClass::LivingStreet:
      return {true, 30, 5};
    case RoadClass::Pedestrian:
      return {true, 25, 5};
    case RoadClass::Service:
      return {false, 40, 5};
    default:
      return {false, 30, 4.5};  // tracks, footways, cycleways, paths, steps: lit=yes only
  }
}

LightSource streetLampHead(glm::vec3 position, glm::vec3 direction, LightKind kind) {
  LightSource light;
  light.position = position;
  light.direction = glm::normalize(direction);
  light.colour = {1.0f, 0.80f, 0.58f};  // warm white (about 3,000 K), as most city LEDs now
  light.intensity = 40;
  light.range_m = 26;
  light.spot_outer_deg = 75;
  light.spot_inner_deg = 45;
  light.kind = kind;
  light.min_night = 0.3f;
  light.glow_radius_m = 0.18f;
  return light;
}

std::vector<LightSource> mappedLampLights(const std::vector<FurnitureRecord>& records,
                                          const std::vector<FurnitureInstance>& instances,
                                          const FurnitureStyle& lamp_style,
                                          StreetLampStats* stats,
                                          std::vector<std::size_t>* head_records) {
  std::vector<LightSource> lights;
  const std::size_t n = std::min(records.size(), instances.size());
  for (std::size_t i = 0; i < n; ++i) {
    const FurnitureRecord& record = records[i];
    if (record.kind != FurnitureKind::StreetLamp) continue;
    const FurnitureInstance& instance = instances[i];
    const LampTags& tags = record.lamp;
    // The model faces the road after its rotation less the catalogue's own turn.
    const float facing = instance.rotation_rad - lamp_style.yaw_deg * kDegToRad;
    glm::vec3 to_road(std::sin(facing), -std::cos(facing), 0.0f);
    float height = tags.height_m.value_or(std::max(lamp_style.height_m - 0.3f, 2.0f));
    float reach = 0.5f;  // head beside the mast's top
    glm::vec3 down(0, 0, -1);
    switch (tags.mount) {
      case LampMount::BentMast: reach = 1.5f; break;
      case LampMount::Wall:
        height = tags.height_m.value_or(4.5f);
        reach = 0.4f;
        break;
      case LampMount::SuspensionWire:
        height = tags.height_m.value_or(7.0f);
        reach = 0.0f;
        break;
      case LampMount::Ground:
        height = tags.height_m.value_or(0.3f);
        reach = 0.0f;
        down = {0, 0, 1};  // an uplight
        break;
      default: break;
    }
    if (tags.direction_deg) {
      const float d = *tags.direction_deg * kDegToRad;  // compass: 0 north, clockwise
      to_road = {std::sin(d), std::cos(d), 0.0f};
    }
    const int heads = std::max<int>(tags.light_count, 1);
    for (int h = 0; h < heads; ++h) {
      // Several heads spread evenly around the mast, the first towards the road.
      const float a = 2.0f * float(std::numbers::pi) * float(h) / float(heads);
      const glm::vec3 out(to_road.x * std::cos(a) - to_road.y * std::sin(a),
                          to_road.x * std::sin(a) + to_road.y * std::cos(a), 0.0f);
      const glm::vec3 position = instance.position + out * reach + glm::vec3(0, 0, height);
      // Tilted slightly outwards: lamps aim at the road, not the mast's foot.
      const glm::vec3 direction = down.z > 0 ? down : glm::vec3(out * 0.35f + down);
      LightSource light = streetLampHead(position, direction, LightKind::MappedLamp);
      if (tags.colour) {
        const float m = std::max({tags.colour->r, tags.colour->g, tags.colour->b});
        if (m > 0) light.colour = *tags.colour / m;
      }
      // Taller lamps light wider and need more power for the same light on the ground.
      light.intensity *= (height * height) / 36.0f;
      light.range_m = std::max(light.range_m, height * 4.0f);
      lights.push_back(light);
      if (head_records) head_records->push_back(i);
    }
  }
  if (stats) stats->mapped_heads = lights.size();
  return lights;
}

std::vector<LightSource> generateRoadLamps(const std::vector<StreetWay>& streets,
                                           const std::vector<StreetNode>& nodes,
                                           const std::vector<LightSource>& existing,
                                           const GroundHeightFn& ground_height,
                                           StreetLampStats* stats) {
  StreetLampStats counts;
  PointGrid mapped, generated;
  for (const LightSource& light : existing) mapped.add({light.position.x, light.position.y});
  std::vector<LightSource> lights;
  for (const StreetWay& way : streets) {
    if (way.tunnel || way.bridge || way.nodes.size() < 2) continue;
    if (!wayIsLit(way)) {
      ++counts.unlit_ways;
      continue;
    }
    ++counts.lit_ways;
    const RoadLighting style = roadLighting(way.road_class);
    const bool both = way.width_m >= kBothSidesWidthM;
    const double setback = way.width_m * 0.5 + 0.8;  // at the kerb, on the sidewalk
    const double cover = style.spacing_m * kLampCoverShare;
    // Stations every spacing along the way, starting half a spacing in, so that ways meeting at
    // a junction do not put two lamps on its corner.
    double next = style.spacing_m * 0.5;
    double along = 0;
    for (std::size_t i = 0; i + 1 < way.nodes.size(); ++i) {
      const glm::dvec2 a = nodes[way.nodes[i]].position, b = nodes[way.nodes[i + 1]].position;
      const double length = glm::distance(a, b);
      if (length < 1e-6) continue;
      const glm::dvec2 dir = (b - a) / length;
      const glm::dvec2 right(dir.y, -dir.x);
      while (next <= along + length) {
        const glm::dvec2 centre = a + dir * (next - along);
        next += style.spacing_m;
        for (int side = 0; side < (both ? 2 : 1); ++side) {
          const glm::dvec2 normal = side == 0 ? right : -right;
          const glm::dvec2 foot = centre + normal * setback;
          if (mapped.anyWithin(foot, cover)) {
            ++counts.suppressed;
            continue;
          }
          // Lamps of ways sharing the street (dual carriageways, overlapping ways).
          if (generated.anyWithin(foot, style.spacing_m * 0.5)) {
            ++counts.suppressed;
            continue;
          }
          generated.add(foot);
          const double z = ground_height ? ground_height(foot.x, foot.y) : 0.0;
          const glm::dvec2 head = foot - normal * 1.0;  // the arm reaches over the road
          const glm::vec3 position(float(head.x), float(head.y), float(z + style.height_m));
          const glm::vec3 aim(float(-normal.x * 0.35), float(-normal.y * 0.35), -1.0f);
          LightSource light = streetLampHead(position, aim, LightKind::GeneratedLamp);
          light.intensity *= float(style.height_m * style.height_m / 36.0);
          light.range_m = std::max(light.range_m, float(style.height_m * 4.0));
          lights.push_back(light);
        }
      }
      along += length;
    }
  }
  counts.generated = lights.size();
  if (stats) {
    stats->generated = counts.generated;
    stats->suppressed = counts.suppressed;
    stats->lit_ways = counts.lit_ways;
    stats->unlit_ways = counts.unlit_ways;
  }
  return lights;
}

}  // namespace polis
