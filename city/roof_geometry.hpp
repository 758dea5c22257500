#pragma once
// Roof builders (private to city/). Each builder turns one cleaned footprint polygon into
// surfaces that close the solid above the eaves: roof faces plus any vertical gable walls
// between the eaves line and the roof. The walls below the eaves and the floor are built by
// city_builder.cpp. Geometry is double precision, in footprint-local coordinates.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "city/building_spec.hpp"
#include "city/triangulate.hpp"
#include "importers/building_record.hpp"

namespace polis {
class SliceMesh;
}

namespace polis::roof {

// Roof surfaces take the roof colour; gable walls and floors the wall colour.
enum class SurfaceKind : uint8_t { Roof, Wall };

struct Surface {
  SurfaceKind kind = SurfaceKind::Roof;
  bool smooth = false;  // curved roofs: vertex normals averaged over the surface's triangles
  std::optional<glm::dvec3> normal;  // exact normal when known (vertical gable walls)
  std::vector<glm::dvec3> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

struct RoofInput {
  const Polygon* polygon = nullptr;          // cleaned and oriented (outer CCW, holes CW)
  const Triangulation* footprint = nullptr;  // triangulation of *polygon
  double wall_top_m = 0;
  double roof_top_m = 0;
  RoofShape shape = RoofShape::Flat;
  std::optional<double> direction_deg;  // compass, the direction the slope faces
  RoofOrientation orientation = RoofOrientation::Unspecified;
};

// A shape that cannot be built on this footprint; the caller draws a flat roof instead.
class RoofError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Flat: the footprint triangulation at eaves height.
void buildFlatRoof(const RoofInput& input, std::vector<Surface>& out);

// Gabled, skillion, saltbox, gambrel, round and half-hipped: height is a concave piecewise
// linear function of position relative to a ridge axis; gable walls fill the outline.
void buildProfileRoof(const RoofInput& input, std::vector<Surface>& out);

// Hipped, mansard, pyramidal on non-star-shaped footprints, and dome/onion/cone where the
// centroid cannot see the whole outline: straight skeleton faces, heights from skeleton time.
void buildSkeletonRoof(const RoofInput& input, std::vector<Surface>& out);

// Dome, onion, cone and pyramidal about the centroid. Throws RoofError when the footprint has
// holes; returns false when it is not star-shaped about its centroid (caller uses skeleton).
bool buildRadialRoof(const RoofInput& input, std::vector<Surface>& out);

// Groups the mesh's triangles by tag, one surface per tag, lifting vertex v to height z[v].
void appendTaggedSurfaces(const SliceMesh& mesh, const std::vector<double>& z, bool smooth,
                          std::vector<Surface>& out);

// Direction unit vector for compass degrees (0 = north = +y, 90 = east = +x).
glm::dvec2 compassVector(double degrees);

}  // namespace polis::roof
