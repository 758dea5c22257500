#pragma once
// The bounds buildCityOnBases' meshes of a set of buildings would have, exact, without meshing
// them all: a shard of a bake (apps/bake_command.hpp) generates only its own tiles but writes
// the whole city's bounds. Each building gets a cheap box that surely holds its mesh (outline
// box and tagged heights, grown by a generous margin for domes and float rounding); per axis
// and side, buildings are meshed in the order of how far their box reaches, until no box left
// can beat the extreme found. Typically a few dozen buildings of a city are meshed.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "importers/building_record.hpp"

namespace polis {

struct MeshBounds {
  glm::vec3 min{0}, max{0};
};

class BuildingBoundsProbe {
 public:
  // `records[i]` stands on `bases[i]` (as buildingBaseHeights gives it); both must outlive
  // this object and have equal sizes.
  BuildingBoundsProbe(std::span<const BuildingRecord* const> records, std::span<const double> bases);

  // Whether building i alone would put any vertex or facade frame into a mesh (meshed on
  // first use, then remembered).
  bool hasGeometry(std::size_t i);
  // Bounds over every building's vertices and facade frames, as the bake grows them over the
  // meshes; std::nullopt when no building has geometry.
  std::optional<MeshBounds> bounds();
  // The box building i's mesh lies in (for the tests).
  MeshBounds box(std::size_t i) const { return m_boxes[i]; }
  std::size_t meshed() const { return m_meshed; }

 private:
  struct Result {
    bool done = false, geometry = false;
    MeshBounds bounds;
  };
  const Result& result(std::size_t i);

  std::span<const BuildingRecord* const> m_records;
  std::span<const double> m_bases;
  std::vector<MeshBounds> m_boxes;
  std::vector<Result> m_results;
  std::size_t m_meshed = 0;
};

}  // namespace polis
