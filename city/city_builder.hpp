#pragma once
// Footprints -> walls with facade frames + roofs, appended to one CityMesh.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "city/building_spec.hpp"
#include "city/city_mesh.hpp"

namespace polis {

class Terrain;

struct CityBuildStats {
  std::size_t buildings = 0;  // records that produced geometry
  std::size_t skipped = 0;    // records with no usable polygon
  std::size_t roofs_by_shape[kRoofShapeCount] = {};
  std::size_t unknown_roof_shapes = 0;  // drawn flat
  std::size_t roof_fallbacks = 0;       // shape could not be built on this footprint: flat
};

// `source` names the input file in warnings. Invalid rings are repaired or skipped with a
// warning; the rest of the city is still generated.
// `terrain`: the ground buildings stand on; nullptr or flat terrain: z = 0. Each building is
// raised by its base, the lowest point of the drawn terrain surface under its outer rings
// (Terrain::minHeightUnder), so that walls reach the ground all round on slopes and sink into
// it uphill instead of floating downhill. Building parts that touch share one base (the lowest
// of the group): parts are one building whose heights are measured from one ground.
//
// `on_chunk`, when set, is called on the calling thread every `chunk_buildings` buildings and
// once at the end with the range of vertices and indices added since the previous call, so a
// consumer can upload geometry while the rest is still being generated. Indices in the range
// refer to the whole mesh's vertex array.
using CityChunkSink = std::function<void(const CityMesh& mesh, const CityMeshRange& range)>;

CityMesh buildCity(const std::vector<BuildingRecord>& records, const std::string& source,
                   Diagnostics& diagnostics, CityBuildStats* stats = nullptr,
                   const Terrain* terrain = nullptr, const CityChunkSink& on_chunk = {},
                   std::size_t chunk_buildings = 4096);

// buildCity with each record's base given (bases.size() == records.size()): a tile of a
// city stands its buildings on the bases buildingBaseHeights gave the whole city, where parts
// share a base with touching parts in other tiles.
CityMesh buildCityOnBases(const std::vector<BuildingRecord>& records,
                          std::span<const double> bases, const std::string& source,
                          Diagnostics& diagnostics, CityBuildStats* stats = nullptr,
                          const CityChunkSink& on_chunk = {}, std::size_t chunk_buildings = 4096);

// The base height buildCity gives each record (0 everywhere on flat or no terrain).
std::vector<double> buildingBaseHeights(const std::vector<BuildingRecord>& records,
                                        const Terrain* terrain);

// Appends one building (used by buildCity and tests): walls with one FacadeFrame per edge,
// roof, and a floor at the base so each polygon is a closed solid. Returns false when no
// polygon was usable (nothing appended); a failed roof shape falls back to flat and counts.
bool appendBuilding(const BuildingRecord& record, const BuildingSpec& spec, uint32_t building_index,
                    CityMesh& mesh, const std::string& where, Diagnostics& diagnostics,
                    CityBuildStats* stats = nullptr);

}  // namespace polis
