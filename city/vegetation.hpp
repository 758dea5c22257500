#pragma once
// Tree placement: mapped trees (natural=tree), tree rows (one tree every few metres along the
// line) and forest areas filled by Poisson-disk sampling, as instances the renderer draws with
// one instanced mesh per model kind. Deterministic: the same input gives the same trees.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "importers/area_record.hpp"
#include "importers/tree_record.hpp"

namespace polis {

enum class TreeModel : uint8_t { BroadleafLarge, BroadleafSmall, Park, Pine, PineSmall };
inline constexpr std::size_t kTreeModelCount = 5;

struct TreeInstance {
  glm::vec3 position{0};   // local metres, base of the trunk (on the ground when known)
  float height_m = 10;     // the model is scaled to this height
  float crown_scale = 1;   // horizontal scale relative to height (1: the model's proportions)
  float rotation_rad = 0;  // about +Z
  TreeModel model = TreeModel::BroadleafLarge;
};

struct VegetationOptions {
  double row_spacing_m = 8;      // between trees of a natural=tree_row
  double forest_radius_m = 6;    // Poisson-disk minimum distance inside forests
  std::size_t max_per_area = 5000;
  std::size_t max_total = 60000;  // mapped trees first, then rows, then forests
};

struct VegetationStats {
  std::size_t mapped = 0, in_rows = 0, in_forests = 0;
  bool capped = false;  // max_per_area or max_total cut some forest trees
};

// Ground height at a local (x, y); empty: z = 0.
using GroundHeightFn = std::function<double(double x_m, double y_m)>;

// Places every tree. Forest areas are AreaKind::Forest (landuse=forest, natural=wood).
std::vector<TreeInstance> placeVegetation(const std::vector<TreeRecord>& trees,
                                          const std::vector<TreeRowRecord>& rows,
                                          const std::vector<AreaRecord>& areas,
                                          const VegetationOptions& options,
                                          const GroundHeightFn& ground_height,
                                          VegetationStats* stats = nullptr);

// Bridson's Poisson-disk sampling inside `polygon` (outside its holes): no two points closer
// than radius_m, at most max_count points. Same seed, same points.
std::vector<glm::dvec2> poissonDiskInPolygon(const Polygon& polygon, double radius_m,
                                             uint64_t seed, std::size_t max_count);

// Points every spacing_m along the polyline, starting at its first point and including its end
// when the remainder is at least half a spacing.
std::vector<glm::dvec2> treeRowPositions(const std::vector<glm::dvec2>& line, double spacing_m);

// Height of a tree from its trunk circumference: about 20 trunk diameters, clamped to 4..25 m.
double treeHeightFromCircumference(double circumference_m);

// Model kind for a tree's tags and height: needleleaved or a conifer genus -> pines; else
// broadleaved, large or small by height; tree rows get park trees.
TreeModel treeModelFor(const TreeTags& tags, double height_m, bool in_row);

}  // namespace polis
