#include "city/building_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/common.hpp>

#include "city/building_spec.hpp"
#include "city/city_builder.hpp"

namespace polis {
namespace {

constexpr float kHuge = std::numeric_limits<float>::max();

bool finiteBox(const MeshBounds& b) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(b.min[a]) || !std::isfinite(b.max[a])) return false;
  return true;
}

// A box the mesh of `record` on `base` surely lies in. Walls and roofs stay over the outline
// (repair only drops or merges points) and below the roof top; the margins cover domes and
// onions that bulge past their ring, roofs that overshoot their tagged top and float rounding.
// The bottom is exact, no margin: the floor and the walls' feet lie at the base, computed as
// the builder computes them, and nothing lies lower, so on flat ground, where every building
// ties for the lowest point, the first one meshed settles it. A building dropped after its
// walls were emitted leaves them unraised, hence the unraised base as well.
MeshBounds conservativeBox(const BuildingRecord& record, double base) {
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const Polygon& p : record.polygons)
    for (const glm::dvec2& q : p.outer) lo = glm::min(lo, q), hi = glm::max(hi, q);
  Diagnostics scratch;  // the meshing reports the spec's warnings where it counts
  const BuildingSpec spec = resolveBuildingSpec(record, {}, scratch);
  const double top = std::max({spec.base_m, spec.wall_top_m, spec.roof_top_m});
  const double xy_margin = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) + 1.0;
  const double z_margin = 1.0 + 0.5 * std::max(spec.roof_top_m - spec.wall_top_m, 0.0) + 0.01 * std::abs(top);
  const auto raised = [&](double z) {
    const float unraised = static_cast<float>(z);
    return base != 0.0 ? unraised + static_cast<float>(base) : unraised;
  };
  float bottom = std::min(raised(spec.base_m), static_cast<float>(spec.base_m));
  // Heights out of order (walls below their base): no exact bottom to rely on.
  if (!(spec.wall_top_m >= spec.base_m && spec.roof_top_m >= spec.wall_top_m))
    bottom = static_cast<float>(std::min(base, 0.0) + std::min(spec.base_m, 0.0) - z_margin);
  MeshBounds box;
  box.min = glm::vec3(glm::vec2(glm::dvec2(lo - xy_margin)), bottom);
  box.max = glm::vec3(glm::dvec3(hi + xy_margin, std::max(base, 0.0) + top + z_margin));
  // Unusable numbers: always meshed, the builder decides what comes of them.
  if (record.polygons.empty() || !finiteBox(box)) box = {glm::vec3(-kHuge), glm::vec3(kHuge)};
  return box;
}

}  // namespace

BuildingBoundsProbe::BuildingBoundsProbe(std::span<const BuildingRecord* const> records,
                                         std::span<const double> bases)
    : m_records(records), m_bases(bases), m_results(records.size()) {
  m_boxes.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) m_boxes.push_back(conservativeBox(*records[i], bases[i]));
}

const BuildingBoundsProbe::Result& BuildingBoundsProbe::result(std::size_t i) {
  Result& r = m_results[i];
  if (r.done) return r;
  r.done = true;
  ++m_meshed;
  Diagnostics scratch;
  const std::vector<BuildingRecord> one{*m_records[i]};
  const CityMesh mesh = buildCityOnBases(one, m_bases.subspan(i, 1), {}, scratch);
  r.geometry = !mesh.vertices.empty() || !mesh.facades.empty();
  r.bounds = {glm::vec3(kHuge), glm::vec3(-kHuge)};
  // As the bake grows a tile's bounds: every vertex (stray ones of dropped buildings too) and
  // every facade frame's corners.
  for (const CityVertex& v : mesh.vertices)
    r.bounds.min = glm::min(r.bounds.min, v.position), r.bounds.max = glm::max(r.bounds.max, v.position);
  for (const FacadeFrame& f : mesh.facades) {
    r.bounds.min = glm::min(r.bounds.min, glm::min(f.start_base, f.end_top));
    r.bounds.max = glm::max(r.bounds.max, glm::max(f.start_base, f.end_top));
  }
  return r;
}

bool BuildingBoundsProbe::hasGeometry(std::size_t i) { return result(i).geometry; }

std::optional<MeshBounds> BuildingBoundsProbe::bounds() {
  MeshBounds out{glm::vec3(kHuge), glm::vec3(-kHuge)};
  bool any = false;
  std::vector<std::size_t> order(m_records.size());
  for (int axis = 0; axis < 3; ++axis)
    for (const float side : {-1.0f, 1.0f}) {
      // How far along this side a box reaches: larger is further out.
      auto reach = [&](std::size_t i) {
        return side < 0 ? -m_boxes[i].min[axis] : m_boxes[i].max[axis];
      };
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return reach(a) > reach(b) || (reach(a) == reach(b) && a < b);
      });
      float best = -kHuge;
      bool found = false;
      for (const std::size_t i : order) {
        // A box that reaches no further than the best exact extreme cannot hold a better one.
        if (found && reach(i) <= best) break;
        const Result& r = result(i);
        if (!r.geometry) continue;
        any = found = true;
        best = std::max(best, side < 0 ? -r.bounds.min[axis] : r.bounds.max[axis]);
      }
      if (found) {
        if (side < 0) out.min[axis] = -best;
        else out.max[axis] = best;
      }
    }
  if (!any) return std::nullopt;
  return out;
}

}  // namespace polis
