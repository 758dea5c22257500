// Radial roofs: dome, onion, cone and pyramidal about the footprint's centroid.
//
// Rings of points are made by scaling every outline vertex toward the centroid along a
// profile, so the roof's base matches the outline exactly (no gaps to the walls) and a round
// tower gets a round dome while a square one gets a square-based dome. Valid when the outline
// is star-shaped about its centroid; otherwise the caller uses the straight skeleton.
#include <cmath>
#include <glm/geometric.hpp>

#include "city/footprint.hpp"
#include "city/roof_geometry.hpp"

namespace polis::roof {
namespace {

constexpr int kDomeRings = 8;

struct RingStep {
  double scale;  // horizontal distance from the centroid, as a share of the outline's
  double rise;   // height above the eaves, as a share of the roof height
};

std::vector<RingStep> profileFor(RoofShape shape) {
  switch (shape) {
    case RoofShape::Dome: {
      std::vector<RingStep> steps;
      for (int k = 0; k < kDomeRings; ++k) {
        const double phi = (3.14159265358979323846 / 2) * k / kDomeRings;
        steps.push_back({std::cos(phi), std::sin(phi)});
      }
      return steps;
    }
    case RoofShape::Onion:
      // Bulges past the drum, then draws in to a pointed tip.
      return {{1.00, 0.00}, {1.12, 0.08}, {1.20, 0.20}, {1.18, 0.32}, {1.05, 0.45},
              {0.82, 0.58}, {0.55, 0.70}, {0.32, 0.80}, {0.16, 0.88}, {0.06, 0.95}};
    default:
      return {{1.0, 0.0}};  // cone, pyramidal: straight to the apex
  }
}

}  // namespace

bool buildRadialRoof(const RoofInput& input, std::vector<Surface>& out) {
  const Polygon& polygon = *input.polygon;
  if (!polygon.holes.empty()) {
    throw RoofError(std::string(roofShapeName(input.shape)) +
                    " roofs need a footprint without inner rings");
  }
  const Ring& ring = polygon.outer;
  const glm::dvec2 centre = footprint::areaCentroid(ring);
  if (!footprint::isStarShapedAbout(ring, centre)) return false;

  const double eaves = input.wall_top_m;
  const double height = input.roof_top_m - input.wall_top_m;
  const glm::dvec3 apex(centre.x, centre.y, input.roof_top_m);
  const auto n = static_cast<uint32_t>(ring.size());

  if (input.shape == RoofShape::Pyramidal) {
    // Planar triangles, one surface each so every face keeps its own normal.
    for (uint32_t i = 0; i < n; ++i) {
      const glm::dvec2 a = ring[i], b = ring[(i + 1) % n];
      Surface face;
      face.vertices = {{a.x, a.y, eaves}, {b.x, b.y, eaves}, apex};
      face.triangles = {{0, 1, 2}};
      out.push_back(std::move(face));
    }
    return true;
  }

  const std::vector<RingStep> steps = profileFor(input.shape);
  Surface roof;
  roof.smooth = true;
  for (const RingStep& step : steps) {
    for (const auto& p : ring) {
      const glm::dvec2 q = centre + (p - centre) * step.scale;
      roof.vertices.emplace_back(q.x, q.y, eaves + height * step.rise);
    }
  }
  const auto apex_index = static_cast<uint32_t>(roof.vertices.size());
  roof.vertices.push_back(apex);
  const auto rings = static_cast<uint32_t>(steps.size());
  for (uint32_t k = 0; k + 1 < rings; ++k) {
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t j = (i + 1) % n;
      const uint32_t a = k * n + i, b = k * n + j, c = (k + 1) * n + j, d = (k + 1) * n + i;
      // Counter-clockwise seen from outside: along the outline, then up.
      roof.triangles.push_back({a, b, c});
      roof.triangles.push_back({a, c, d});
    }
  }
  const uint32_t top = (rings - 1) * n;
  for (uint32_t i = 0; i < n; ++i)
    roof.triangles.push_back({top + i, top + (i + 1) % n, apex_index});
  out.push_back(std::move(roof));
  return true;
}

}  // namespace polis::roof
