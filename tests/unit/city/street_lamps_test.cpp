// Street lamps as lights: mapped lamps by their tags, lamps generated along lit roads (spacing,
// sides, lit=no, suppression near mapped lamps), lights switched by night and opening hours.
#include "city/street_lamps.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace polis {
namespace {

struct Streets {
  std::vector<StreetWay> ways;
  std::vector<StreetNode> nodes;
  // A straight way from (x0, y) to (x1, y), split into `pieces` segments.
  StreetWay& add(RoadClass c, double x0, double x1, double y, double width_m, int pieces = 1) {
    StreetWay way;
    way.osm_id = int64_t(ways.size() + 1);
    way.road_class = c;
    way.width_m = width_m;
    for (int i = 0; i <= pieces; ++i) {
      StreetNode n;
      n.position = {x0 + (x1 - x0) * i / pieces, y};
      way.nodes.push_back(uint32_t(nodes.size()));
      nodes.push_back(n);
    }
    ways.push_back(way);
    return ways.back();
  }
};

TEST(StreetLamps, SpacingAlongAResidentialStreet) {
  Streets s;
  s.add(RoadClass::Residential, 0, 380, 0, 6, 7);  // split segments must not change the spacing
  StreetLampStats stats;
  const auto lamps = generateRoadLamps(s.ways, s.nodes, {}, {}, &stats);
  const double spacing = roadLighting(RoadClass::Residential).spacing_m;
  ASSERT_EQ(lamps.size(), std::size_t(380 / spacing));
  for (std::size_t i = 0; i < lamps.size(); ++i) {
    EXPECT_NEAR(lamps[i].position.x, spacing * (i + 0.5), 1e-3);
    EXPECT_LT(lamps[i].position.y, 0);  // right of travel: one side only
    EXPECT_NEAR(lamps[i].position.z, roadLighting(RoadClass::Residential).height_m, 1e-4);
    EXPECT_EQ(lamps[i].kind, LightKind::GeneratedLamp);
    EXPECT_LT(lamps[i].direction.z, -0.5f);  // pointing down
  }
  if (lamps.size() > 1)
    EXPECT_NEAR(glm::distance(lamps[0].position, lamps[1].position), spacing, 1e-3);
  EXPECT_EQ(stats.generated, lamps.size());
}

TEST(StreetLamps, WideRoadsGetBothSides) {
  Streets s;
  s.add(RoadClass::Primary, 0, 300, 0, kBothSidesWidthM + 4);
  const auto lamps = generateRoadLamps(s.ways, s.nodes, {}, {});
  const double spacing = roadLighting(RoadClass::Primary).spacing_m;
  ASSERT_EQ(lamps.size(), 2 * std::size_t(300 / spacing));
  int left = 0, right = 0;
  for (const LightSource& l : lamps) (l.position.y > 0 ? left : right)++;
  EXPECT_EQ(left, right);
}

TEST(StreetLamps, LitNoAndUnlitClassesGetNone) {
  Streets s;
  s.add(RoadClass::Residential, 0, 300, 0, 6).lit = Lit::No;
  s.add(RoadClass::Footway, 0, 300, 50, 2);           // unlit unless tagged
  s.add(RoadClass::Service, 0, 300, 100, 3);          // unlit unless tagged
  s.add(RoadClass::Footway, 0, 300, 150, 2).lit = Lit::Yes;
  s.add(RoadClass::Tertiary, 0, 300, 200, 7).tunnel = true;
  StreetLampStats stats;
  const auto lamps = generateRoadLamps(s.ways, s.nodes, {}, {}, &stats);
  ASSERT_FALSE(lamps.empty());
  for (const LightSource& l : lamps) EXPECT_NEAR(l.position.y, 150, 3.0) << "only the lit footway";
  EXPECT_EQ(stats.unlit_ways, 3u);
  EXPECT_EQ(stats.lit_ways, 1u);
}

TEST(StreetLamps, MappedLampsSuppressGeneration) {
  Streets s;
  s.add(RoadClass::Residential, 0, 380, 0, 6);
  // Mapped lamps along the first half of the street.
  std::vector<LightSource> mapped;
  for (double x = 10; x < 190; x += 30) mapped.push_back(streetLampHead({float(x), -4, 5}, {0, 0, -1}, LightKind::MappedLamp));
  StreetLampStats stats;
  const auto lamps = generateRoadLamps(s.ways, s.nodes, mapped, {}, &stats);
  EXPECT_GT(stats.suppressed, 0u);
  for (const LightSource& l : lamps) EXPECT_GT(l.position.x, 190 - 38 * kLampCoverShare) << "mapped part covered";
  EXPECT_FALSE(lamps.empty()) << "the unmapped half still gets lamps";
}

TEST(StreetLamps, MappedLampTags) {
  std::vector<FurnitureRecord> records(3);
  std::vector<FurnitureInstance> instances(3);
  for (std::size_t i = 0; i < 3; ++i) {
    records[i].kind = FurnitureKind::StreetLamp;
    instances[i].position = {float(i) * 20, 0, 2};  // on ground 2 m up
    instances[i].rotation_rad = 0;                  // front (-Y) towards the road
  }
  records[1].lamp.height_m = 8;
  records[1].lamp.mount = LampMount::BentMast;
  records[1].lamp.colour = glm::vec3(1.0f, 0.5f, 0.0f);
  records[2].lamp.light_count = 2;
  records[2].kind = FurnitureKind::StreetLamp;
  records.push_back({});  // a bench: no light
  instances.push_back({});
  FurnitureStyle style;
  style.height_m = 5;
  StreetLampStats stats;
  const auto lights = mappedLampLights(records, instances, style, &stats);
  ASSERT_EQ(lights.size(), 4u);
  EXPECT_EQ(stats.mapped_heads, 4u);
  EXPECT_NEAR(lights[0].position.z, 2 + 4.7, 1e-4);  // the model's head height
  EXPECT_NEAR(lights[1].position.z, 2 + 8, 1e-4);
  EXPECT_NEAR(lights[1].position.y, -1.5, 1e-4);  // the bent mast reaches over the road
  EXPECT_FLOAT_EQ(lights[1].colour.g, 0.5f);
  EXPECT_GT(lights[1].range_m, lights[0].range_m);
  // Two heads on opposite sides of the mast.
  EXPECT_NEAR(lights[2].position.y, -lights[3].position.y, 1e-4);
  for (const LightSource& l : lights) EXPECT_EQ(l.kind, LightKind::MappedLamp);
}

TEST(StreetLamps, SwitchedByNight) {
  LightSet set;
  set.lights.push_back(streetLampHead({0, 0, 5}, {0, 0, -1}, LightKind::GeneratedLamp));
  EXPECT_FALSE(lightIsOn(set, set.lights[0], 0.0f, 22, 0));
  EXPECT_TRUE(lightIsOn(set, set.lights[0], 1.0f, 22, 0));
}

}  // namespace
}  // namespace polis
