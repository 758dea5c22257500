#include "city/street_furniture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "city/furniture_catalogue.hpp"

namespace polis {
namespace {

constexpr double kPi = std::numbers::pi;

// The direction the model's front (-Y) points after `rotation_rad`.
glm::dvec2 front(float rotation_rad) {
  return {std::sin(rotation_rad), -std::cos(rotation_rad)};
}

struct Road {
  std::vector<StreetWay> ways;
  std::vector<StreetNode> nodes;
};

Road road(glm::dvec2 a, glm::dvec2 b, RoadClass road_class = RoadClass::Residential) {
  Road r;
  r.nodes = {{.osm_id = 1, .position = a}, {.osm_id = 2, .position = b}};
  StreetWay way;
  way.nodes = {0, 1};
  way.road_class = road_class;
  r.ways.push_back(way);
  return r;
}

FurnitureInstance placeOne(const Road& r, FurnitureRecord record) {
  const auto placed =
      placeFurniture({record}, r.ways, r.nodes, defaultFurnitureStyles(), {}, nullptr);
  EXPECT_EQ(placed.size(), 1u);
  return placed.at(0);
}

TEST(FurnitureTags, KindForTag) {
  EXPECT_EQ(furnitureKindFor("highway", "street_lamp", false), FurnitureKind::StreetLamp);
  EXPECT_EQ(furnitureKindFor("highway", "traffic_signals", false), FurnitureKind::TrafficSignals);
  EXPECT_EQ(furnitureKindFor("amenity", "bench", false), FurnitureKind::Bench);
  EXPECT_EQ(furnitureKindFor("amenity", "post_box", false), FurnitureKind::PostBox);
  EXPECT_EQ(furnitureKindFor("amenity", "telephone", false), FurnitureKind::Telephone);
  EXPECT_EQ(furnitureKindFor("amenity", "waste_basket", false), FurnitureKind::WasteBasket);
  EXPECT_EQ(furnitureKindFor("barrier", "bollard", false), FurnitureKind::Bollard);
  EXPECT_EQ(furnitureKindFor("emergency", "fire_hydrant", false), FurnitureKind::FireHydrant);
  EXPECT_EQ(furnitureKindFor("highway", "bus_stop", false), FurnitureKind::BusStop);
  EXPECT_EQ(furnitureKindFor("highway", "bus_stop", true), FurnitureKind::BusShelter);
  EXPECT_FALSE(furnitureKindFor("amenity", "cafe", false));
  EXPECT_FALSE(furnitureKindFor("highway", "residential", false));
  EXPECT_FALSE(furnitureKindFor("barrier", "street_lamp", false));
}

TEST(FurniturePlacement, BenchFacesTheRoadBesideIt) {
  const Road r = road({-50, 0}, {50, 0});  // east-west
  const FurnitureInstance north =
      placeOne(r, {.position = {3, 5}, .kind = FurnitureKind::Bench});
  EXPECT_NEAR(front(north.rotation_rad).x, 0, 1e-6);
  EXPECT_NEAR(front(north.rotation_rad).y, -1, 1e-6);  // north of the road: faces south
  const FurnitureInstance south =
      placeOne(r, {.position = {-7, -4}, .kind = FurnitureKind::PostBox});
  EXPECT_NEAR(front(south.rotation_rad).y, 1, 1e-6);
  EXPECT_FLOAT_EQ(north.position.x, 3);
  EXPECT_FLOAT_EQ(north.position.y, 5);
  EXPECT_FLOAT_EQ(north.height_m, defaultFurnitureStyles()[2].height_m);
}

TEST(FurniturePlacement, SignalsAlongTheRoadAndBackwardFlips) {
  const Road r = road({0, -50}, {0, 50});  // north-south, node order northwards
  const FurnitureInstance forward =
      placeOne(r, {.position = {4, 0}, .kind = FurnitureKind::TrafficSignals});
  EXPECT_NEAR(front(forward.rotation_rad).x, 0, 1e-6);
  // Traffic along the node order comes from the south: the signal looks south at it.
  EXPECT_NEAR(front(forward.rotation_rad).y, -1, 1e-6);
  const FurnitureInstance backward = placeOne(
      r, {.position = {4, 0}, .kind = FurnitureKind::TrafficSignals,
          .direction = NodeDirection::Backward});
  EXPECT_NEAR(front(backward.rotation_rad).y, 1, 1e-6);
}

TEST(FurniturePlacement, SignalsIgnoreFootwaysAndFarRoadsLeaveItUnturned) {
  Road r = road({0, -50}, {0, 50});
  const Road footway = road({-50, 2}, {50, 2}, RoadClass::Footway);
  r.nodes.insert(r.nodes.end(), footway.nodes.begin(), footway.nodes.end());
  StreetWay path = footway.ways[0];
  path.nodes = {2, 3};
  r.ways.push_back(path);
  const FurnitureInstance signal =
      placeOne(r, {.position = {5, 1}, .kind = FurnitureKind::TrafficSignals});
  EXPECT_NEAR(std::abs(front(signal.rotation_rad).y), 1, 1e-6);  // along the road, not the path

  FurnitureStats stats;
  const auto far = placeFurniture({{.position = {500, 500}, .kind = FurnitureKind::Bench}},
                                  r.ways, r.nodes, defaultFurnitureStyles(), {}, &stats);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].rotation_rad, 0.0f);
  EXPECT_EQ(stats.without_road, 1u);
  EXPECT_EQ(stats.per_kind[static_cast<std::size_t>(FurnitureKind::Bench)], 1u);
}

TEST(FurniturePlacement, StandsOnTheGround) {
  const Road r = road({-50, 0}, {50, 0});
  const auto placed = placeFurniture({{.position = {2, 3}, .kind = FurnitureKind::Bollard}},
                                     r.ways, r.nodes, defaultFurnitureStyles(),
                                     [](double x, double y) { return 100 + x + y; });
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_FLOAT_EQ(placed[0].position.z, 105);
  EXPECT_EQ(placed[0].rotation_rad, 0.0f);  // bollards are free
}

TEST(FurnitureCatalogue, BadEntryWarnsAndTheRestIsKept) {
  Diagnostics diagnostics;
  const FurnitureCatalogue catalogue = parseFurnitureCatalogue(R"(
[bench]
model = "models/some-bench.glb"
height = 1.1
orientation = "free"

[post_box]
height = "tall"

[lamp_post]
height = 4

[bollard]
orientation = "sideways"

[telephone]
height = 2.5
)", "test.toml", diagnostics);
  EXPECT_EQ(diagnostics.count("bad-catalogue"), 3u);
  const auto bench = static_cast<std::size_t>(FurnitureKind::Bench);
  EXPECT_EQ(catalogue.models[bench], "models/some-bench.glb");
  EXPECT_FLOAT_EQ(catalogue.styles[bench].height_m, 1.1f);
  EXPECT_EQ(catalogue.styles[bench].orientation, FurnitureOrientation::Free);
  const FurnitureStyles defaults = defaultFurnitureStyles();
  const auto post_box = static_cast<std::size_t>(FurnitureKind::PostBox);
  EXPECT_FLOAT_EQ(catalogue.styles[post_box].height_m, defaults[post_box].height_m);
  EXPECT_EQ(catalogue.models[post_box], "builtin:post_box");
  const auto bollard = static_cast<std::size_t>(FurnitureKind::Bollard);
  EXPECT_EQ(catalogue.styles[bollard].orientation, defaults[bollard].orientation);
  const auto phone = static_cast<std::size_t>(FurnitureKind::Telephone);
  EXPECT_FLOAT_EQ(catalogue.styles[phone].height_m, 2.5f);
}

TEST(FurnitureCatalogue, UnparsableTextWarnsAndGivesDefaults) {
  Diagnostics diagnostics;
  const FurnitureCatalogue catalogue =
      parseFurnitureCatalogue("[bench\nheight = ", "broken.toml", diagnostics);
  EXPECT_EQ(diagnostics.count("bad-catalogue"), 1u);
  EXPECT_EQ(catalogue.models[0], "builtin:street_lamp");
}

}  // namespace
}  // namespace polis
