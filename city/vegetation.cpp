#include "city/vegetation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

namespace polis {
namespace {

// Bridson: candidates tried around each active point before it is retired.
constexpr int kCandidatesPerPoint = 20;
constexpr double kMinHeightM = 4, kMaxHeightM = 25;
constexpr double kDiameterToHeight = 20;
// Broadleaved trees below this height use the small model.
constexpr double kSmallTreeHeightM = 9;

bool insideRing(const Ring& ring, glm::dvec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const glm::dvec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

bool insidePolygon(const Polygon& polygon, glm::dvec2 p) {
  if (polygon.outer.size() < 3 || !insideRing(polygon.outer, p)) return false;
  for (const Ring& hole : polygon.holes)
    if (hole.size() >= 3 && insideRing(hole, p)) return false;
  return true;
}

// SplitMix64: turns element ids into well-spread seeds.
uint64_t mixSeed(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double unitRandom(uint64_t seed) { return (mixSeed(seed) >> 11) * 0x1.0p-53; }

bool isConifer(const std::string& genus) {
  static const std::array<const char*, 7> kConifers{"Pinus", "Picea", "Abies", "Larix",
                                                    "Pseudotsuga", "Taxus", "Cedrus"};
  return std::any_of(kConifers.begin(), kConifers.end(),
                     [&](const char* c) { return genus == c; });
}

double heightOf(const TreeTags& tags, uint64_t seed) {
  if (tags.height_m) return *tags.height_m;
  if (tags.circumference_m) return treeHeightFromCircumference(*tags.circumference_m);
  return 8 + 8 * unitRandom(seed);  // an untagged tree: 8-16 m
}

}  // namespace

double treeHeightFromCircumference(double circumference_m) {
  const double diameter = circumference_m / std::numbers::pi;
  return std::clamp(diameter * kDiameterToHeight, kMinHeightM, kMaxHeightM);
}

TreeModel treeModelFor(const TreeTags& tags, double height_m, bool in_row) {
  if (tags.leaf_type == LeafType::Needleleaved || isConifer(tags.genus))
    return height_m < kSmallTreeHeightM ? TreeModel::PineSmall : TreeModel::Pine;
  if (in_row) return TreeModel::Park;
  return height_m < kSmallTreeHeightM ? TreeModel::BroadleafSmall : TreeModel::BroadleafLarge;
}

std::vector<glm::dvec2> treeRowPositions(const std::vector<glm::dvec2>& line, double spacing_m) {
  std::vector<glm::dvec2> out;
  if (line.empty() || spacing_m <= 0) return out;
  out.push_back(line.front());
  double carried = 0;  // distance walked since the last tree
  for (std::size_t i = 1; i < line.size(); ++i) {
    const glm::dvec2 a = line[i - 1], b = line[i];
    const double length = glm::distance(a, b);
    double at = spacing_m - carried;
    while (at <= length) {
      out.push_back(a + (b - a) * (at / length));
      at += spacing_m;
    }
    carried = length - (at - spacing_m);
  }
  if (carried >= spacing_m / 2) out.push_back(line.back());
  return out;
}

std::vector<glm::dvec2> poissonDiskInPolygon(const Polygon& polygon, double radius_m,
                                             uint64_t seed, std::size_t max_count) {
  std::vector<glm::dvec2> points;
  if (polygon.outer.size() < 3 || radius_m <= 0 || max_count == 0) return points;
  glm::dvec2 lo = polygon.outer.front(), hi = lo;
  for (const glm::dvec2& p : polygon.outer) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  // A cell of radius/sqrt(2) holds at most one point, so 5x5 neighbouring cells cover radius.
  const double cell = radius_m / std::numbers::sqrt2;
  const int cols = std::max(1, static_cast<int>(std::ceil((hi.x - lo.x) / cell)));
  const int rows = std::max(1, static_cast<int>(std::ceil((hi.y - lo.y) / cell)));
  // Huge or degenerate areas would need a huge grid; the caps make more cells pointless.
  if (static_cast<double>(cols) * rows > 4e7) return points;
  std::vector<int32_t> grid(static_cast<std::size_t>(cols) * rows, -1);
  std::mt19937_64 rng(mixSeed(seed));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  auto cellOf = [&](glm::dvec2 p) {
    return glm::ivec2(std::clamp(static_cast<int>((p.x - lo.x) / cell), 0, cols - 1),
                      std::clamp(static_cast<int>((p.y - lo.y) / cell), 0, rows - 1));
  };
  auto fits = [&](glm::dvec2 p) {
    if (p.x < lo.x || p.y < lo.y || p.x > hi.x || p.y > hi.y || !insidePolygon(polygon, p))
      return false;
    const glm::ivec2 c = cellOf(p);
    for (int y = std::max(0, c.y - 2); y <= std::min(rows - 1, c.y + 2); ++y)
      for (int x = std::max(0, c.x - 2); x <= std::min(cols - 1, c.x + 2); ++x) {
        const int32_t other = grid[static_cast<std::size_t>(y) * cols + x];
        if (other >= 0 && glm::distance(points[other], p) < radius_m) return false;
      }
    return true;
  };
  auto add = [&](glm::dvec2 p, std::vector<int32_t>& active) {
    const glm::ivec2 c = cellOf(p);
    grid[static_cast<std::size_t>(c.y) * cols + c.x] = static_cast<int32_t>(points.size());
    active.push_back(static_cast<int32_t>(points.size()));
    points.push_back(p);
  };

  std::vector<int32_t> active;
  // Seed points: random tries over the bounding box until one lands inside (thin or holed
  // polygons may need several); later ones restart the growth in disconnected parts.
  for (int attempt = 0; attempt < 200 && points.size() < max_count; ++attempt) {
    const glm::dvec2 p(lo.x + uniform(rng) * (hi.x - lo.x), lo.y + uniform(rng) * (hi.y - lo.y));
    if (!fits(p)) continue;
    add(p, active);
    while (!active.empty() && points.size() < max_count) {
      const std::size_t pick = static_cast<std::size_t>(uniform(rng) * active.size()) % active.size();
      const glm::dvec2 centre = points[active[pick]];
      bool found = false;
      for (int k = 0; k < kCandidatesPerPoint && !found; ++k) {
        const double angle = uniform(rng) * 2 * std::numbers::pi;
        const double distance = radius_m * (1 + uniform(rng));
        const glm::dvec2 q = centre + distance * glm::dvec2(std::cos(angle), std::sin(angle));
        if (fits(q)) {
          add(q, active);
          found = true;
        }
      }
      if (!found) {
        active[pick] = active.back();
        active.pop_back();
      }
    }
  }
  return points;
}

std::vector<TreeInstance> placeVegetation(const std::vector<TreeRecord>& trees,
                                          const std::vector<TreeRowRecord>& rows,
                                          const std::vector<AreaRecord>& areas,
                                          const VegetationOptions& options,
                                          const GroundHeightFn& ground_height,
                                          VegetationStats* stats) {
  std::vector<TreeInstance> out;
  VegetationStats counts;
  auto place = [&](glm::dvec2 p, const TreeTags& tags, uint64_t seed, bool in_row) {
    if (out.size() >= options.max_total) {
      counts.capped = true;
      return false;
    }
    TreeInstance tree;
    const double height = heightOf(tags, seed);
    const double z = ground_height ? ground_height(p.x, p.y) : 0.0;
    tree.position = glm::vec3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(z));
    tree.height_m = static_cast<float>(height);
    tree.crown_scale = static_cast<float>(0.85 + 0.3 * unitRandom(seed ^ 0x5a5a));
    tree.rotation_rad = static_cast<float>(2 * std::numbers::pi * unitRandom(seed ^ 0xa5a5));
    tree.model = treeModelFor(tags, height, in_row);
    out.push_back(tree);
    return true;
  };
  for (const TreeRecord& tree : trees)
    counts.mapped += place(tree.position, tree.tags, static_cast<uint64_t>(tree.osm_id), false);
  for (const TreeRowRecord& row : rows) {
    const std::vector<glm::dvec2> points = treeRowPositions(row.points, options.row_spacing_m);
    for (std::size_t i = 0; i < points.size(); ++i)
      counts.in_rows += place(points[i], row.tags,
                              mixSeed(static_cast<uint64_t>(row.osm_id)) + i, true);
  }
  for (const AreaRecord& area : areas) {
    if (area.kind != AreaKind::Forest) continue;
    std::size_t in_area = 0;
    for (std::size_t k = 0; k < area.polygons.size(); ++k) {
      if (in_area >= options.max_per_area || out.size() >= options.max_total) {
        counts.capped = true;
        break;
      }
      const uint64_t seed = mixSeed(static_cast<uint64_t>(area.osm_id) * 2 +
                                    (area.osm_type == OsmType::Relation)) + k;
      const std::size_t budget = std::min(options.max_per_area - in_area,
                                          options.max_total - out.size());
      const std::vector<glm::dvec2> points =
          poissonDiskInPolygon(area.polygons[k], options.forest_radius_m, seed, budget);
      if (points.size() == budget) counts.capped = true;
      // Forests in Aachen's region are mixed; about one tree in four is a conifer.
      for (std::size_t i = 0; i < points.size(); ++i) {
        TreeTags tags;
        const uint64_t tree_seed = seed * 31 + i;
        tags.leaf_type = unitRandom(tree_seed ^ 0x77) < 0.25 ? LeafType::Needleleaved
                                                             : LeafType::Broadleaved;
        counts.in_forests += place(points[i], tags, tree_seed, false);
      }
      in_area += points.size();
    }
  }
  if (stats) *stats = counts;
  return out;
}

}  // namespace polis
