// Facade attributes per wall: entrances, storeys, classes, seeds and shop fronts.
#include "city/wall_attributes.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "city/city_builder.hpp"
#include "grammar/compile_diagnostics.hpp"
#include "grammar/evaluator.hpp"
#include "grammar/library.hpp"
#include "grammar/shop_kinds.hpp"
#include "importers/osm_import.hpp"

namespace polis {
namespace {

using grammar::BuildingClass;

BuildingRecord ringRecord(Ring outer, std::vector<Ring> holes = {}) {
  BuildingRecord r;
  r.osm_id = 42;
  r.building_type = "yes";
  r.height_m = 9.6;
  r.polygons.push_back({std::move(outer), std::move(holes)});
  return r;
}

CityMesh build(const BuildingRecord& record) {
  Diagnostics diagnostics;
  CityMesh mesh = buildCity({record}, "test.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u);
  return mesh;
}

// The wall starting at `origin` (x, y) in the local frame.
const FacadeFrame& wallFrom(const CityMesh& mesh, glm::dvec2 origin) {
  for (const FacadeFrame& f : mesh.facades) {
    if (std::abs(f.origin.x - origin.x) < 1e-3 && std::abs(f.origin.y - origin.y) < 1e-3) return f;
  }
  ADD_FAILURE() << "no wall starts at " << origin.x << ", " << origin.y;
  return mesh.facades.front();
}

uint32_t kind(const char* name) { return grammar::shopKindFromName(name); }

// Far from the origin, so that walls built about the footprint's box centre must be mapped back
// into the local frame the entrances are in.
constexpr double kX = 250, kY = -80;

TEST(FacadeEntrances, EachEntranceOnItsWallAtItsDistanceAlong) {
  // 12 x 6 m; node (kX + 4, kY) splits the south wall in two collinear edges (a door node).
  BuildingRecord r =
      ringRecord({{kX, kY}, {kX + 4, kY}, {kX + 12, kY}, {kX + 12, kY + 6}, {kX, kY + 6}});
  r.entrances = {{{kX + 4, kY}, EntranceKind::Main, 1},
                 {{kX + 12, kY + 2.5}, EntranceKind::Service, 2},
                 {{kX + 6, kY + 3}, EntranceKind::Other, 3},      // 3 m inside: no wall
                 {{kX + 0.5, kY + 5.7}, EntranceKind::Other, 4},  // 0.3 m from the north wall
                 {{kX + 12, kY + 6}, EntranceKind::Other, 5}};    // corner: the longer wall
  const CityMesh mesh = build(r);
  ASSERT_EQ(mesh.facades.size(), 4u) << "the door node's collinear split is merged";

  const auto& south = wallFrom(mesh, {kX, kY}).attributes;
  ASSERT_EQ(south.entrance_count, 1u);
  EXPECT_NEAR(south.entrance_u[0], 4.0, 0.05);
  EXPECT_EQ(south.entrance_main_mask, 1u);
  EXPECT_FLOAT_EQ(south.width_m, 12.0f);

  const auto& east = wallFrom(mesh, {kX + 12, kY}).attributes;
  ASSERT_EQ(east.entrance_count, 1u);
  EXPECT_NEAR(east.entrance_u[0], 2.5, 0.05);
  EXPECT_EQ(east.entrance_main_mask, 0u);

  const auto& north = wallFrom(mesh, {kX + 12, kY + 6}).attributes;  // runs west
  ASSERT_EQ(north.entrance_count, 2u);
  EXPECT_NEAR(north.entrance_u[0], 0.0, 0.05);
  EXPECT_NEAR(north.entrance_u[1], 11.5, 0.05);

  EXPECT_EQ(wallFrom(mesh, {kX, kY + 6}).attributes.entrance_count, 0u);
}

TEST(FacadeEntrances, AtMostFourPerWallMainOnesKept) {
  BuildingRecord r = ringRecord({{0, 0}, {12, 0}, {12, 6}, {0, 6}});
  for (int i = 0; i < 5; ++i) r.entrances.push_back({{1.0 + i, 0}, EntranceKind::Other, i});
  r.entrances.push_back({{9, 0}, EntranceKind::Main, 9});
  const CityMesh mesh = build(r);
  const auto& south = wallFrom(mesh, {0, 0}).attributes;
  ASSERT_EQ(south.entrance_count, grammar::kMaxEntrancesPerFacade);
  EXPECT_FLOAT_EQ(south.entrance_u[0], 1.0f);
  EXPECT_FLOAT_EQ(south.entrance_u[2], 3.0f);
  EXPECT_FLOAT_EQ(south.entrance_u[3], 9.0f);
  EXPECT_EQ(south.entrance_main_mask, 1u << 3);
}

TEST(FacadeLevels, FromTagsWithoutRoofLevelsElseFromWallHeight) {
  BuildingRecord r = ringRecord({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  r.height_m.reset();
  r.levels = 5;
  r.min_level = 2;
  r.roof_levels = 2;
  EXPECT_FLOAT_EQ(facadeLevels(r, 9.0), 3.0f);
  const CityMesh mesh = build(r);
  for (const FacadeFrame& f : mesh.facades) EXPECT_FLOAT_EQ(f.attributes.levels, 3.0f);

  r.levels = 2;
  r.min_level = 3;  // a lifted part tagging its own storeys
  EXPECT_FLOAT_EQ(facadeLevels(r, 6.0), 2.0f);
  r.min_level.reset();
  r.levels = 2.5;
  EXPECT_FLOAT_EQ(facadeLevels(r, 7.5), 2.5f);
  r.levels.reset();
  EXPECT_FLOAT_EQ(facadeLevels(r, 9.6), 3.0f);
  EXPECT_FLOAT_EQ(facadeLevels(r, 2.0), 1.0f);
  EXPECT_FLOAT_EQ(facadeLevels(r, 0.0), 1.0f);
  r.levels = 0;  // building:levels=0 (a roof on posts) still gets one row
  EXPECT_FLOAT_EQ(facadeLevels(r, 3.0), 1.0f);
}

TEST(FacadeClass, MappingTable) {
  struct Case {
    const char* building;
    const char* use;
    const char* amenity;
    const char* religion;
    uint32_t shop;
    const char* outline;
    BuildingClass expected;
  };
  const Case cases[] = {
      {"church", "", "", "", 0, "", BuildingClass::Church},
      {"chapel", "", "", "", 0, "", BuildingClass::Church},
      {"cathedral", "", "", "", 0, "", BuildingClass::Church},
      {"yes", "", "place_of_worship", "christian", 0, "", BuildingClass::Church},
      {"yes", "", "", "christian", 0, "", BuildingClass::Church},
      {"yes", "", "", "", 0, "cathedral", BuildingClass::Church},  // a part of the cathedral
      {"kindergarten", "", "", "catholic", 0, "", BuildingClass::Public},
      {"apartments", "", "", "", kind("bakery"), "", BuildingClass::Retail},
      {"yes", "", "cafe", "", kind("cafe"), "", BuildingClass::Retail},
      {"retail", "", "", "", 0, "", BuildingClass::Retail},
      {"house", "", "", "", 0, "", BuildingClass::Residential},
      {"yes", "residential", "", "", 0, "", BuildingClass::Residential},
      {"commercial", "", "", "", 0, "", BuildingClass::Commercial},
      {"office", "", "", "", 0, "", BuildingClass::Office},
      {"yes", "office", "", "", 0, "", BuildingClass::Office},
      {"warehouse", "", "", "", 0, "", BuildingClass::Industrial},
      {"garages", "", "", "", 0, "", BuildingClass::Garage},
      {"carport", "", "", "", 0, "", BuildingClass::Garage},
      {"shed", "", "", "", 0, "", BuildingClass::Shed},
      {"greenhouse", "", "", "", 0, "", BuildingClass::Shed},
      {"school", "", "", "", 0, "", BuildingClass::Public},
      {"yes", "", "townhall", "", 0, "", BuildingClass::Public},
      {"yes", "", "", "", 0, "", BuildingClass::Other},
      {"construction", "", "", "", 0, "", BuildingClass::Other},
  };
  for (const Case& c : cases) {
    BuildingRecord r;
    r.building_type = c.building;
    r.building_use = c.use;
    r.amenity = c.amenity;
    r.religion = c.religion;
    r.shop_kind = c.shop;
    r.outline_type = c.outline;
    r.is_part = c.outline[0] != '\0';
    EXPECT_EQ(classifyBuilding(r), c.expected)
        << c.building << " use=" << c.use << " amenity=" << c.amenity << " -> "
        << grammar::buildingClassName(classifyBuilding(r));
  }
  BuildingRecord r;
  r.building_type = "house";
  r.shops.push_back({{0, 0}, kind("books"), 7, false});
  EXPECT_EQ(classifyBuilding(r), BuildingClass::Retail) << "a shop node inside";
}

TEST(FacadeSeed, StablePerTypeAndId) {
  EXPECT_EQ(facadeSeed(OsmType::Way, 4711), facadeSeed(OsmType::Way, 4711));
  EXPECT_NE(facadeSeed(OsmType::Way, 4711), facadeSeed(OsmType::Relation, 4711));
  EXPECT_NE(facadeSeed(OsmType::Way, 4711), facadeSeed(OsmType::Way, 4712));
  // Pinned (splitmix64 of 2 id + type, folded to 32 bits): a changed hash re-rolls every
  // facade of every city already looked at.
  EXPECT_EQ(facadeSeed(OsmType::Way, 4711), 0xa6816835u);
  BuildingRecord r = ringRecord({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  r.osm_id = 4711;
  for (const FacadeFrame& f : build(r).facades) EXPECT_EQ(f.attributes.seed, 0xa6816835u);
}

TEST(FacadeMaterialAndColour, FromTheRecordAndSpec) {
  BuildingRecord r = ringRecord({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  r.building_material = "brick";
  r.building_colour = glm::vec3(0.1f, 0.2f, 0.3f);
  for (const FacadeFrame& f : build(r).facades) {
    EXPECT_EQ(f.attributes.material, grammar::WallMaterial::Brick);
    EXPECT_FLOAT_EQ(f.wall_colour.g, 0.2f);
    EXPECT_NEAR(f.attributes.height_m, 9.6f, 1e-4f);
  }
}

// 20 m south wall, 10 m east, 18 m north, a 2.8 m corner cut, 8 m west.
Ring shopRing() { return {{0, 0}, {20, 0}, {20, 10}, {2, 10}, {0, 8}}; }

TEST(FacadeShops, ShopTagOnTheBuildingFrontsEveryLongWall) {
  BuildingRecord r = ringRecord(shopRing());
  r.shop_kind = kind("bakery");
  r.shops.push_back({{10, 9}, kind("books"), 7, false});  // 1 m from the north wall
  const CityMesh mesh = build(r);
  EXPECT_EQ(wallFrom(mesh, {0, 0}).attributes.shop_kind, kind("bakery"));
  EXPECT_EQ(wallFrom(mesh, {20, 0}).attributes.shop_kind, kind("bakery"));
  EXPECT_EQ(wallFrom(mesh, {20, 10}).attributes.shop_kind, kind("books"));
  EXPECT_EQ(wallFrom(mesh, {2, 10}).attributes.shop_kind, 0u) << "corner cut under 3 m";
  EXPECT_EQ(wallFrom(mesh, {0, 8}).attributes.shop_kind, kind("bakery"));
}

TEST(FacadeShops, ShopNodesFrontTheirNearestWallsOnly) {
  BuildingRecord r = ringRecord(shopRing());
  r.shops.push_back({{19, 5}, kind("florist"), 7, false});
  r.shops.push_back({{20, 0}, kind("kiosk"), 8, false});  // on the corner: both walls
  const CityMesh mesh = build(r);
  EXPECT_EQ(wallFrom(mesh, {0, 0}).attributes.shop_kind, kind("kiosk"));
  EXPECT_EQ(wallFrom(mesh, {20, 0}).attributes.shop_kind, kind("kiosk")) << "nearest shop wins";
  EXPECT_EQ(wallFrom(mesh, {20, 10}).attributes.shop_kind, 0u);
  EXPECT_EQ(wallFrom(mesh, {0, 8}).attributes.shop_kind, 0u);

  r.shops = {{{19, 5}, kind("florist"), 7, false}};
  EXPECT_EQ(wallFrom(build(r), {20, 0}).attributes.shop_kind, kind("florist"));
}

TEST(FacadeShops, CourtyardWallsAreNoShopFronts) {
  // 30 x 30 block around a 10 x 10 courtyard (hole clockwise).
  BuildingRecord r =
      ringRecord({{0, 0}, {30, 0}, {30, 30}, {0, 30}}, {{{10, 10}, {10, 20}, {20, 20}, {20, 10}}});
  r.shops.push_back({{9, 15}, kind("butcher"), 7, false});  // 1 m from the courtyard
  r.shop_kind = kind("bakery");
  const CityMesh mesh = build(r);
  ASSERT_EQ(mesh.facades.size(), 8u);
  EXPECT_EQ(wallFrom(mesh, {0, 30}).attributes.shop_kind, kind("butcher")) << "west street wall";
  for (glm::dvec2 o : {glm::dvec2(10, 10), {10, 20}, {20, 20}, {20, 10}})
    EXPECT_EQ(wallFrom(mesh, o).attributes.shop_kind, 0u);
  EXPECT_EQ(wallFrom(mesh, {0, 0}).attributes.shop_kind, kind("bakery"));
}

TEST(FacadeShops, NoShopNoFront) {
  const CityMesh mesh = build(ringRecord(shopRing()));
  for (const FacadeFrame& f : mesh.facades) {
    EXPECT_EQ(f.attributes.shop_kind, 0u);
    EXPECT_EQ(f.attributes.entrance_count, 0u);
    EXPECT_EQ(f.attributes.building_class, BuildingClass::Other);
  }
}

// heritage=* / historic=* as grammars see it: read from OSM, set on every wall, packed and
// tested by name (`heritage == 1`) like any attribute of the table.
TEST(FacadeHeritage, TaggedBuildingsAreHeritageForGrammars) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("polis_heritage_" + std::to_string(::getpid()) + ".osm");
  std::ofstream(path) << R"(<osm version="0.6">
  <node id="1" lat="50.0000" lon="6.0000"/><node id="2" lat="50.0000" lon="6.0003"/>
  <node id="3" lat="50.0002" lon="6.0003"/><node id="4" lat="50.0002" lon="6.0000"/>
  <node id="5" lat="50.0010" lon="6.0000"/><node id="6" lat="50.0010" lon="6.0003"/>
  <node id="7" lat="50.0012" lon="6.0003"/><node id="8" lat="50.0012" lon="6.0000"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/>
    <tag k="building" v="yes"/><tag k="heritage" v="4"/></way>
  <way id="11"><nd ref="5"/><nd ref="6"/><nd ref="7"/><nd ref="8"/><nd ref="5"/>
    <tag k="building" v="yes"/><tag k="historic" v="no"/></way>
</osm>
)";
  Diagnostics diagnostics;
  const OsmImportResult import = importOsm(path, {}, diagnostics);
  std::filesystem::remove(path);
  ASSERT_EQ(import.buildings.size(), 2u);

  const auto library = grammar::compileSources({{"h.fgr", R"(grammar h {
  F -> if (heritage == 1) Ornate else Plain
  terminal Ornate { material stone; } terminal Plain { material plaster; }
})"}});
  ASSERT_TRUE(library.ok) << grammar::formatDiagnostics(library.diagnostics);
  for (const BuildingRecord& record : import.buildings) {
    const bool listed = record.osm_id == 10;
    EXPECT_EQ(record.heritage, listed);
    const CityMesh mesh = build(record);
    ASSERT_FALSE(mesh.facades.empty());
    for (const FacadeFrame& wall : mesh.facades) EXPECT_EQ(wall.attributes.heritage, listed ? 1u : 0u);
    const grammar::EvalResult hit = grammar::evaluate(library.library, 0, mesh.facades[0].attributes, 1, 1);
    EXPECT_EQ(library.library.terminals[hit.terminal].name, listed ? "Ornate" : "Plain");
  }
}

}  // namespace
}  // namespace polis
