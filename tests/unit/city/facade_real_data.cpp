// Entrances and shops on the real Aachen extract ($POLIS_DATA, else <source>/../shared/data):
// how many the import puts on buildings and how many reach a wall's facade attributes.
// Skipped when the data is absent. Prints the counts.
//
// Reference counts (osmium tags-filter / cat on aachen.osm.pbf, December 2026): 8,208 nodes
// with entrance=* or door=* (7,792 entrance=*, 6,809 of them "yes", 809 "main"), 7,682 of
// them vertices of building or building:part ways; 1,132 shop=* nodes, about 500 shop-front
// amenity nodes, 343 building ways with shop=*; 1,520 of 1,625 shop nodes inside a building
// way (plain even-odd test, no relations, no tolerance).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <span>

#include "city/city_builder.hpp"
#include "city/wall_attributes.hpp"
#include "importers/footprint_geometry.hpp"
#include "importers/osm_import.hpp"

namespace polis {
namespace {

std::filesystem::path dataFile(const char* name) {
  if (const char* env = std::getenv("POLIS_DATA")) {
    const auto path = std::filesystem::path(env) / name;
    if (std::filesystem::exists(path)) return path;
  }
  const auto path = std::filesystem::path(POLIS_SOURCE_DIR) / ".." / "shared" / "data" / name;
  if (std::filesystem::exists(path)) return path;
  return {};
}

double distanceToWalls(const BuildingRecord& r, glm::dvec2 p) {
  double best = 1e30;
  for (const Polygon& polygon : r.polygons) {
    best = std::min(best, distanceToRing(polygon.outer, p));
    for (const Ring& hole : polygon.holes) best = std::min(best, distanceToRing(hole, p));
  }
  return best;
}

TEST(AachenFacades, EntrancesAndShopsReachBuildingsAndWalls) {
  const auto file = dataFile("aachen.osm.pbf");
  if (file.empty()) GTEST_SKIP() << "aachen.osm.pbf not found (set POLIS_DATA)";
  Diagnostics diagnostics;
  const OsmImportResult result = importOsm(file, {}, diagnostics);
  const FacadeTagCounts& c = result.facade_counts;
  std::printf("%s", facadeSummary(c).c_str());

  EXPECT_GT(c.entrance_nodes, 7500u);
  EXPECT_LT(c.entrance_nodes, 9000u);
  EXPECT_GT(c.entrances_on_buildings, 0.9 * static_cast<double>(c.entrance_nodes));
  EXPECT_LE(c.entrances_on_buildings, c.entrance_nodes);
  EXPECT_GT(c.buildings_with_entrances, 5000u);
  EXPECT_GT(c.shop_points, 1500u);
  EXPECT_LT(c.shop_points, 2000u);
  EXPECT_GT(c.shops_in_buildings, 0.85 * static_cast<double>(c.shop_points));
  EXPECT_GT(c.buildings_with_shop_tag, 300u);
  EXPECT_GT(c.buildings_with_shops, 1200u);
  EXPECT_LT(c.buildings_with_shops, 2500u);

  // Every entrance sits on its building's walls (on a ring, or moved from an outline onto the
  // nearest part wall within 0.5 m); every shop inside its footprint.
  std::size_t off_wall = 0, outside = 0;
  for (const BuildingRecord& r : result.buildings) {
    for (const EntranceRecord& e : r.entrances) off_wall += distanceToWalls(r, e.position) > 0.5;
    for (const ShopRecord& s : r.shops) {
      bool in = false;
      for (const Polygon& polygon : r.polygons) in = in || pointInPolygon(polygon, s.position, 0.3);
      outside += !in;
    }
  }
  EXPECT_EQ(off_wall, 0u);
  EXPECT_EQ(outside, 0u);

  // Walls as the city builds them (flat roofs: the roof does not change the walls). Ring
  // repair may drop a building or merge walls, but nearly every entrance must find a wall.
  std::size_t entrances = 0, on_walls = 0, shop_walls = 0, shop_buildings = 0, churches = 0;
  std::size_t walls = 0, retail = 0;
  CityMesh mesh;
  for (const BuildingRecord& r : result.buildings) {
    if (r.entrances.empty() && r.shops.empty() && r.shop_kind == 0) continue;
    BuildingSpec spec = resolveBuildingSpec(r, "aachen", diagnostics);
    spec.roof_shape = RoofShape::Flat;
    spec.roof_top_m = spec.wall_top_m;
    const std::size_t first = mesh.facades.size();
    if (!appendBuilding(r, spec, 0, mesh, "aachen", diagnostics)) continue;
    entrances += r.entrances.size();
    bool has_shop_wall = false;
    for (const FacadeFrame& f : std::span(mesh.facades).subspan(first)) {
      on_walls += f.attributes.entrance_count;
      shop_walls += f.attributes.shop_kind != 0;
      has_shop_wall = has_shop_wall || f.attributes.shop_kind != 0;
      ++walls;
    }
    shop_buildings += has_shop_wall;
    const auto cls = classifyBuilding(r);
    churches += cls == grammar::BuildingClass::Church;
    retail += cls == grammar::BuildingClass::Retail;
  }
  std::printf(
      "aachen facades: %zu of %zu entrances on walls; %zu shop-front walls of %zu on "
      "%zu buildings (%zu retail); %zu churches among them\n",
      on_walls, entrances, shop_walls, walls, shop_buildings, retail, churches);
  EXPECT_GT(on_walls, 0.97 * static_cast<double>(entrances));
  EXPECT_LE(on_walls, entrances);
  EXPECT_GE(shop_buildings, 0.97 * static_cast<double>(c.buildings_with_shops));
}

}  // namespace
}  // namespace polis
