// The street furniture handler on tests/data/osm/furniture_tags.osm: kinds, positions in the
// local frame, direction tags, and nodes that are no furniture.
#include <gtest/gtest.h>

#include <map>

#include "importers/osm_import.hpp"

namespace polis {
namespace {

const std::filesystem::path kFile =
    std::filesystem::path(POLIS_TEST_DATA_DIR) / "osm" / "furniture_tags.osm";

std::map<int64_t, FurnitureRecord> importFurniture(Diagnostics& diagnostics) {
  OsmImportOptions options;
  options.origin = GeoPoint{50.0, 6.0};
  const OsmImportResult result = importOsm(kFile, options, diagnostics);
  std::map<int64_t, FurnitureRecord> by_id;
  for (const FurnitureRecord& f : result.furniture) {
    EXPECT_TRUE(by_id.emplace(f.osm_id, f).second) << "node " << f.osm_id << " twice";
  }
  return by_id;
}

TEST(OsmFurniture, KindsOfEveryTag) {
  Diagnostics diagnostics;
  const auto furniture = importFurniture(diagnostics);
  const std::map<int64_t, FurnitureKind> expected{
      {1, FurnitureKind::StreetLamp},  {2, FurnitureKind::TrafficSignals},
      {3, FurnitureKind::TrafficSignals}, {4, FurnitureKind::Bench},
      {5, FurnitureKind::PostBox},     {6, FurnitureKind::Telephone},
      {7, FurnitureKind::WasteBasket}, {8, FurnitureKind::Bollard},
      {9, FurnitureKind::FireHydrant}, {10, FurnitureKind::BusShelter},
      {11, FurnitureKind::BusStop},    {24, FurnitureKind::TrafficSignals},
      {25, FurnitureKind::BusStop},    {27, FurnitureKind::StreetLamp}};
  for (const auto& [id, kind] : expected) {
    const auto it = furniture.find(id);
    ASSERT_NE(it, furniture.end()) << "node " << id << " missing";
    EXPECT_EQ(it->second.kind, kind) << "node " << id;
  }
  // Case matters in OSM values, lists are not one object, empty and foreign values are none,
  // and the way tagged amenity=bench adds nothing.
  EXPECT_EQ(furniture.size(), expected.size());
  for (int64_t id : {20, 21, 22, 23, 26, 100}) EXPECT_FALSE(furniture.contains(id)) << id;
}

TEST(OsmFurniture, LampLitIsKeptForTheLights) {
  Diagnostics diagnostics;
  const auto furniture = importFurniture(diagnostics);
  ASSERT_TRUE(furniture.contains(27) && furniture.contains(1));
  EXPECT_EQ(furniture.at(27).lamp.lit, "Mo-Su 17:00-01:00");
  EXPECT_EQ(furniture.at(1).lamp.lit, "");
}

TEST(OsmFurniture, PositionsInTheLocalFrame) {
  Diagnostics diagnostics;
  const auto furniture = importFurniture(diagnostics);
  ASSERT_TRUE(furniture.contains(1) && furniture.contains(2) && furniture.contains(3));
  EXPECT_NEAR(furniture.at(1).position.x, 0.0, 0.01);
  EXPECT_NEAR(furniture.at(1).position.y, 0.0, 0.01);
  // 0.0009 deg of latitude at 50 deg N is 100.07 m; 0.0014 deg of longitude 100.2 m.
  EXPECT_NEAR(furniture.at(2).position.x, 0.0, 0.05);
  EXPECT_NEAR(furniture.at(2).position.y, 100.07, 0.2);
  EXPECT_NEAR(furniture.at(3).position.x, 100.2, 0.3);
  EXPECT_NEAR(furniture.at(3).position.y, 0.0, 0.05);
}

TEST(OsmFurniture, DirectionTags) {
  Diagnostics diagnostics;
  const auto furniture = importFurniture(diagnostics);
  ASSERT_TRUE(furniture.contains(2) && furniture.contains(3) && furniture.contains(24));
  EXPECT_EQ(furniture.at(2).direction, NodeDirection::Backward);  // traffic_signals:direction
  EXPECT_EQ(furniture.at(3).direction, NodeDirection::Forward);   // direction
  EXPECT_EQ(furniture.at(24).direction, NodeDirection::Both);     // "sideways": no direction
  EXPECT_EQ(furniture.at(1).direction, NodeDirection::Both);
}

}  // namespace
}  // namespace polis
