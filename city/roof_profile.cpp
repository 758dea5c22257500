// Ridge-axis roofs: gabled, skillion, saltbox, gambrel, round and half-hipped.
//
// The roof height over the footprint is the minimum of a few planes (a concave, piecewise
// linear function). The footprint triangulation is cut along every line where two planes meet,
// so each triangle lies on one plane; vertical gable walls then follow the outline from the
// eaves up to the roof. Because the function is concave, its restriction to any outline edge
// is concave too, so each gable wall is a convex polygon and a fan triangulates it. This works
// on any footprint, holes included, and can never produce inverted or crossing faces.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "city/footprint.hpp"
#include "city/roof_geometry.hpp"
#include "city/slice_mesh.hpp"

namespace polis::roof {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Gable points lower than this above the eaves coincide with the wall top (metres).
constexpr double kFlatGableM = 1e-6;
constexpr int kRoundSegments = 12;  // even, so one breakpoint sits on the crown

struct Plane {
  glm::dvec2 gradient{0};
  double offset = 0;
  double at(glm::dvec2 p) const { return offset + glm::dot(gradient, p); }
};

struct Cut {
  glm::dvec2 normal;
  double offset;
};

struct PlaneRoof {
  std::vector<Plane> planes;
  std::vector<Cut> cuts;  // every line where two planes of the roof surface meet
  double height = 0;      // roof top above the eaves
};

// `across` is the direction in which the profile coordinate grows; for skillion roofs the
// slope descends along it (it faces roof:direction), for the others the ridge runs across it.
struct Axes {
  glm::dvec2 across;
  glm::dvec2 ridge;
};

Axes chooseAxes(const RoofInput& input, const footprint::OrientedBox& box) {
  if (input.direction_deg) {
    const glm::dvec2 a = compassVector(*input.direction_deg);
    return {a, glm::dvec2(-a.y, a.x)};
  }
  // Ridge along the longer side unless roof:orientation=across says otherwise.
  glm::dvec2 ridge = box.long_axis;
  if (input.orientation == RoofOrientation::Across) ridge = box.short_axis;
  return {glm::dvec2(ridge.y, -ridge.x), ridge};
}

void range(const Ring& ring, glm::dvec2 axis, double& lo, double& hi) {
  lo = std::numeric_limits<double>::max();
  hi = -lo;
  for (const auto& p : ring) {
    lo = std::min(lo, glm::dot(axis, p));
    hi = std::max(hi, glm::dot(axis, p));
  }
}

// Planes of a profile given as breakpoints (d, z) along `across`, d increasing; the cuts are
// the interior breakpoints.
PlaneRoof fromProfile(glm::dvec2 across, const std::vector<glm::dvec2>& breaks, double height) {
  PlaneRoof roof;
  roof.height = height;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double run = breaks[k + 1].x - breaks[k].x;
    if (run <= 0) continue;
    const double slope = (breaks[k + 1].y - breaks[k].y) / run;
    roof.planes.push_back({across * slope, breaks[k].y - slope * breaks[k].x});
    if (k > 0) roof.cuts.push_back({across, breaks[k].x});
  }
  return roof;
}

PlaneRoof makeHalfHipped(const Axes& axes, double d0, double d1, double s0, double s1, double h) {
  const double half = 0.5 * (d1 - d0);
  const double slope = h / half;
  // Hips take the top half of the gable, at the slope of the main faces, but leave at least
  // a fifth of the length as ridge so the two hips never meet.
  const double run = std::min(0.5 * half, 0.4 * (s1 - s0));
  const double gable = h - slope * run;
  PlaneRoof roof;
  roof.height = h;
  roof.planes = {
      {axes.across * slope, -slope * d0},         // rises from the d0 eaves
      {-axes.across * slope, slope * d1},         // rises from the d1 eaves
      {axes.ridge * slope, gable - slope * s0},   // hip at the s0 end
      {-axes.ridge * slope, gable + slope * s1},  // hip at the s1 end
  };
  // The ridge, and the four hip lines where a main face meets an end hip.
  roof.cuts.push_back({axes.across, 0.5 * (d0 + d1)});
  for (int side = 0; side < 2; ++side) {
    for (int end = 2; end < 4; ++end) {
      const glm::dvec2 g = roof.planes[side].gradient - roof.planes[end].gradient;
      const double len = glm::length(g);
      roof.cuts.push_back({g / len, (roof.planes[end].offset - roof.planes[side].offset) / len});
    }
  }
  return roof;
}

PlaneRoof makeRoof(const RoofInput& input) {
  const Ring& outer = input.polygon->outer;
  const footprint::OrientedBox box = footprint::orientedBox(outer);
  const Axes axes = chooseAxes(input, box);
  double d0, d1, s0, s1;
  range(outer, axes.across, d0, d1);
  range(outer, axes.ridge, s0, s1);
  const double h = input.roof_top_m - input.wall_top_m;
  const double w = d1 - d0;
  if (!(w > 1e-3) || !(s1 - s0 > 1e-3) || !(h > 0))
    throw RoofError("footprint too thin for the roof");
  const double mid = 0.5 * (d0 + d1);
  switch (input.shape) {
    case RoofShape::Gabled:
      return fromProfile(axes.across, {{d0, 0}, {mid, h}, {d1, 0}}, h);
    case RoofShape::Skillion:
      return fromProfile(axes.across, {{d0, h}, {d1, 0}}, h);
    case RoofShape::Saltbox:
      // Short steep slope behind, long slope facing the roof direction.
      return fromProfile(axes.across, {{d0, 0}, {d0 + w / 3.0, h}, {d1, 0}}, h);
    case RoofShape::Gambrel:
      // Steep lower slopes over 15% of the width take 65% of the height.
      return fromProfile(
          axes.across,
          {{d0, 0}, {d0 + 0.15 * w, 0.65 * h}, {mid, h}, {d1 - 0.15 * w, 0.65 * h}, {d1, 0}}, h);
    case RoofShape::Round: {
      std::vector<glm::dvec2> breaks;
      for (int k = 0; k <= kRoundSegments; ++k) {
        const double theta = kPi * k / kRoundSegments;
        breaks.emplace_back(mid - 0.5 * w * std::cos(theta), h * std::sin(theta));
      }
      breaks.front() = {d0, 0};
      breaks.back() = {d1, 0};
      breaks[kRoundSegments / 2] = {mid, h};
      return fromProfile(axes.across, breaks, h);
    }
    case RoofShape::HalfHipped:
      return makeHalfHipped(axes, d0, d1, s0, s1, h);
    default:
      throw RoofError("not a ridge-axis roof shape");
  }
}

double heightAt(const PlaneRoof& roof, glm::dvec2 p, int* which = nullptr) {
  double best = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < roof.planes.size(); ++i) {
    const double z = roof.planes[i].at(p);
    if (z < best) {
      best = z;
      if (which) *which = static_cast<int>(i);
    }
  }
  return std::clamp(best, 0.0, roof.height);
}

void appendGableWalls(const SliceMesh& mesh, const std::vector<double>& z, double eaves,
                      std::vector<Surface>& out) {
  for (const auto& chain : mesh.outlineChains()) {
    if (chain.size() < 2) continue;
    const glm::dvec2 a = mesh.points[chain.front()];
    const glm::dvec2 b = mesh.points[chain.back()];
    const glm::dvec2 dir = b - a;
    const double len = glm::length(dir);
    if (len <= 0) continue;
    bool raised = chain.size() > 2;
    for (uint32_t v : chain) raised = raised || z[v] - eaves > kFlatGableM;
    if (!raised) continue;  // the roof meets the wall top along the whole edge
    Surface wall;
    wall.kind = SurfaceKind::Wall;
    // Outward is to the right of the edge for outer (CCW) and inner (CW) rings alike.
    wall.normal = glm::dvec3(dir.y / len, -dir.x / len, 0);
    // Convex polygon: eaves edge a->b, then the roof line from b back to a.
    wall.vertices.emplace_back(a.x, a.y, eaves);
    wall.vertices.emplace_back(b.x, b.y, eaves);
    for (std::size_t k = chain.size(); k-- > 0;) {
      const uint32_t v = chain[k];
      const bool end = k == 0 || k + 1 == chain.size();
      if (end && z[v] - eaves <= kFlatGableM) continue;
      wall.vertices.emplace_back(mesh.points[v].x, mesh.points[v].y, z[v]);
    }
    for (uint32_t k = 1; k + 1 < wall.vertices.size(); ++k) wall.triangles.push_back({0, k, k + 1});
    if (!wall.triangles.empty()) out.push_back(std::move(wall));
  }
}

}  // namespace

void buildProfileRoof(const RoofInput& input, std::vector<Surface>& out) {
  const PlaneRoof roof = makeRoof(input);
  SliceMesh mesh(*input.footprint, *input.polygon);
  for (const Cut& cut : roof.cuts) mesh.sliceByLine(cut.normal, cut.offset);

  std::vector<double> rise(mesh.points.size());
  double top = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    rise[v] = heightAt(roof, mesh.points[v]);
    top = std::max(top, rise[v]);
  }
  if (!(top > 0)) throw RoofError("roof profile has no height on this footprint");
  // Where the footprint misses the crown (half-hips on a short outline) scale the roof up to
  // the tagged ridge height; scaling a minimum of planes keeps every piece planar.
  const double scale = roof.height / top;
  std::vector<double> z(mesh.points.size());
  for (std::size_t v = 0; v < mesh.points.size(); ++v) z[v] = input.wall_top_m + rise[v] * scale;
  // Each triangle takes the tag of the plane it lies on, so a surface is one planar face.
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const glm::dvec2 centroid =
        (mesh.points[tri[0]] + mesh.points[tri[1]] + mesh.points[tri[2]]) / 3.0;
    int which = 0;
    heightAt(roof, centroid, &which);
    mesh.tags[t] = which;
  }
  appendTaggedSurfaces(mesh, z, false, out);
  appendGableWalls(mesh, z, input.wall_top_m, out);
}

}  // namespace polis::roof
