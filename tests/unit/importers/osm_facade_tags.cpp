// Entrances, shops and use tags for facades, imported from tests/data/osm/facade_tags.osm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grammar/shop_kinds.hpp"
#include "importers/facade_placement.hpp"
#include "importers/footprint_geometry.hpp"
#include "importers/osm_import.hpp"

namespace polis {
namespace {

const std::filesystem::path kFile =
    std::filesystem::path(POLIS_TEST_DATA_DIR) / "osm" / "facade_tags.osm";

class FacadeTags : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_diagnostics = new Diagnostics;
    s_result = new OsmImportResult(importOsm(kFile, {}, *s_diagnostics));
  }
  static void TearDownTestSuite() {
    delete s_result;
    delete s_diagnostics;
  }
  static const BuildingRecord& building(int64_t id) {
    for (const auto& r : s_result->buildings)
      if (r.osm_id == id) return r;
    ADD_FAILURE() << "no building " << id;
    static const BuildingRecord kNone;
    return kNone;
  }
  static const EntranceRecord* entrance(const BuildingRecord& r, int64_t node) {
    for (const auto& e : r.entrances)
      if (e.osm_node_id == node) return &e;
    return nullptr;
  }
  static inline Diagnostics* s_diagnostics = nullptr;
  static inline OsmImportResult* s_result = nullptr;
};

double distanceToOuter(const BuildingRecord& r, glm::dvec2 p) {
  return distanceToRing(r.polygons.at(0).outer, p);
}

TEST_F(FacadeTags, EntranceNodesOnTheOutlineBecomeEntrances) {
  for (const auto& d : s_diagnostics->all())
    ADD_FAILURE() << "unexpected warning: " << d.kind << " " << d.where << ": " << d.message;
  const BuildingRecord& shop = building(700);
  ASSERT_EQ(shop.entrances.size(), 2u) << "entrance=no is not a door";
  const EntranceRecord* main = entrance(shop, 5);
  const EntranceRecord* service = entrance(shop, 6);
  ASSERT_NE(main, nullptr);
  ASSERT_NE(service, nullptr);
  EXPECT_EQ(main->kind, EntranceKind::Main);
  EXPECT_EQ(service->kind, EntranceKind::Service);
  // Node 5 is 0.0001 deg east of the origin on the south wall: ~7.04 m east, 0 m north.
  EXPECT_NEAR(main->position.x, 7.04, 0.05);
  EXPECT_NEAR(main->position.y, 0.0, 0.01);
  EXPECT_LT(distanceToOuter(shop, main->position), 1e-6);
  EXPECT_LT(distanceToOuter(shop, service->position), 1e-6);
}

TEST_F(FacadeTags, DoorWithoutEntranceIsAnEntrance) {
  const BuildingRecord& house = building(730);
  ASSERT_EQ(house.entrances.size(), 1u);
  EXPECT_EQ(house.entrances[0].osm_node_id, 24);
  EXPECT_EQ(house.entrances[0].kind, EntranceKind::Other);
}

TEST_F(FacadeTags, MultipolygonOuterRingEntrance) {
  const BuildingRecord& office = building(800);
  EXPECT_EQ(office.osm_type, OsmType::Relation);
  ASSERT_EQ(office.entrances.size(), 1u);
  EXPECT_EQ(office.entrances[0].osm_node_id, 55);
  EXPECT_EQ(office.building_use, "office");
}

TEST_F(FacadeTags, PartsGetTheirOwnAndTheReplacedOutlinesEntrances) {
  EXPECT_EQ(s_result->outlines_replaced_by_parts, 1u);
  const BuildingRecord& west = building(711);
  const BuildingRecord& east = building(712);
  ASSERT_NE(entrance(west, 15), nullptr) << "outline entrance moves to the part sharing the wall";
  EXPECT_EQ(entrance(west, 15)->kind, EntranceKind::Main);
  EXPECT_LT(distanceToOuter(west, entrance(west, 15)->position), 0.5);
  EXPECT_EQ(entrance(east, 15), nullptr);
  ASSERT_EQ(east.entrances.size(), 1u);
  EXPECT_EQ(east.entrances[0].osm_node_id, 16) << "a node entrance on a building:part way";
  // The outline's use tags reach its parts.
  for (const BuildingRecord* part : {&west, &east}) {
    EXPECT_EQ(part->amenity, "place_of_worship");
    EXPECT_EQ(part->religion, "christian");
    EXPECT_EQ(part->outline_type, "church");
  }
}

TEST_F(FacadeTags, ShopsOnAndInsideBuildings) {
  const BuildingRecord& bakery = building(700);
  EXPECT_EQ(bakery.shop_kind, grammar::shopKindFromName("bakery"));
  ASSERT_EQ(bakery.shops.size(), 1u) << "shop=vacant is no shop";
  EXPECT_EQ(bakery.shops[0].osm_id, 20);
  EXPECT_EQ(bakery.shops[0].kind, grammar::shopKindFromName("books"));
  EXPECT_FALSE(bakery.shops[0].from_way);

  const BuildingRecord& house = building(730);
  EXPECT_EQ(house.shop_kind, 0u);
  ASSERT_EQ(house.shops.size(), 1u);
  EXPECT_EQ(house.shops[0].kind, grammar::shopKindFromName("cafe")) << "amenity=cafe";

  const BuildingRecord& kiosk = building(750);
  ASSERT_EQ(kiosk.shops.size(), 1u);
  EXPECT_TRUE(kiosk.shops[0].from_way);
  EXPECT_EQ(kiosk.shops[0].osm_id, 740);
  EXPECT_EQ(kiosk.shops[0].kind, grammar::shopKindFromName("kiosk"));
  EXPECT_TRUE(pointInPolygon(kiosk.polygons[0], kiosk.shops[0].position, 0.0));

  for (const auto& r : s_result->buildings) {
    for (const auto& s : r.shops) EXPECT_NE(s.osm_id, 21) << "shop node outside every building";
  }
}

TEST_F(FacadeTags, CountsAndSummary) {
  const FacadeTagCounts& c = s_result->facade_counts;
  EXPECT_EQ(c.entrance_nodes, 7u);  // 5, 6, 15, 16, 22, 24, 55; not entrance=no
  EXPECT_EQ(c.entrances_on_buildings, 6u) << "22 is a gate on no building";
  EXPECT_EQ(c.buildings_with_entrances, 5u);
  EXPECT_EQ(c.entrances_moved_to_parts, 1u);
  EXPECT_EQ(c.shop_points, 4u);  // 20, 21, 26 and area 740
  EXPECT_EQ(c.shops_in_buildings, 3u);
  EXPECT_EQ(c.buildings_with_shop_tag, 1u);
  EXPECT_EQ(c.buildings_with_shops, 3u);
  const std::string summary = importSummary(*s_result, *s_diagnostics);
  EXPECT_NE(summary.find("facades: entrances 6 of 7 nodes on 5 buildings"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("shops 3 of 4 in buildings"), std::string::npos) << summary;
}

TEST(FacadePlacement, OverlappingFootprintsGiveTheShopToTheGroundOne) {
  auto square = [](double x0, double size) {
    Polygon p;
    p.outer = {{x0, 0}, {x0 + size, 0}, {x0 + size, size}, {x0, size}};
    return p;
  };
  std::vector<BuildingRecord> buildings(3);
  buildings[0].osm_id = 1;
  buildings[0].polygons = {square(0, 20)};
  buildings[0].min_height_m = 6.0;  // an upper part over the ground floor
  buildings[1].osm_id = 2;
  buildings[1].polygons = {square(0, 20)};
  buildings[2].osm_id = 3;
  buildings[2].polygons = {square(100, 10)};
  const std::vector<ShopRecord> shops = {{{5, 5}, 2, 10, false},
                                         {{20.2, 5}, 3, 11, false},  // on the wall, just outside
                                         {{50, 5}, 4, 12, false}};
  EXPECT_EQ(placeShops(shops, buildings), 2u);
  EXPECT_TRUE(buildings[0].shops.empty());
  ASSERT_EQ(buildings[1].shops.size(), 2u);
  EXPECT_EQ(buildings[1].shops[0].osm_id, 10);
  EXPECT_TRUE(buildings[2].shops.empty());
}

TEST(FacadePlacement, EntranceTooFarFromEveryPartStaysBehind) {
  BuildingRecord outline;
  outline.polygons = {Polygon{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {}}};
  outline.entrances = {{{5, 0}, EntranceKind::Other, 1}, {{10, 5}, EntranceKind::Main, 2}};
  outline.shop_kind = 7;
  std::vector<BuildingRecord> parts(2);
  parts[0].is_part = true;
  parts[0].polygons = {Polygon{{{0, 0.3}, {10, 0.3}, {10, 4}, {0, 4}}, {}}};  // 0.3 m inside
  parts[1].is_part = true;
  parts[1].min_height_m = 5.0;
  parts[1].polygons = {Polygon{{{0, 4}, {9, 4}, {9, 10}, {0, 10}}, {}}};  // 1 m short of x = 10
  EXPECT_EQ(inheritFromReplacedOutlines({outline}, parts), 1u);
  ASSERT_EQ(parts[0].entrances.size(), 1u);
  EXPECT_EQ(parts[0].entrances[0].osm_node_id, 1);
  EXPECT_TRUE(parts[1].entrances.empty());
  EXPECT_EQ(parts[0].shop_kind, 7u);
  EXPECT_EQ(parts[1].shop_kind, 0u) << "a lifted part has no shop front";
}

}  // namespace
}  // namespace polis
