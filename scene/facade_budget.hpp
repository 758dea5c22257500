#pragma once
// What facades cost on the GPU as grammars (one FacadeInstance per wall) against the explicit
// baseline that instantiates every detail asset of every facade as triangles.
#include <cstdint>
#include <filesystem>

#include "city/city_mesh.hpp"
#include "grammar/library.hpp"

namespace polis {

struct FacadeBudget {
  uint64_t walls = 0;
  uint64_t grammar_bytes = 0;           // FacadeInstance per wall
  uint64_t sampled_walls = 0;           // walls whose cells were enumerated
  double asset_cells = 0;               // cells with an asset, whole city (scaled from the sample)
  double explicit_bytes = 0;            // those cells' asset meshes as vertices + indices
  uint64_t asset_library_bytes = 0;     // each asset mesh once (what the instanced path keeps)
};

// Enumerates cells on `sample_walls` walls spread evenly over the city (sampling each wall on a
// 0.2 m grid, which no cell of the shipped grammars is narrower than) and scales to all walls.
// Asset meshes come from the catalogue; a missing catalogue counts assets as empty.
FacadeBudget measureFacadeBudget(const CityMesh& mesh, const grammar::Library& library,
                                 const std::filesystem::path& asset_catalogue,
                                 uint32_t sample_walls = 1500);

}  // namespace polis
