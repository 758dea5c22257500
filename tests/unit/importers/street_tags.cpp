// The pure street tag rules: maxspeed, oneway, road classes, lane defaults.
#include "importers/area_tags.hpp"
#include "importers/street_tags.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace polis {
namespace {

TEST(StreetTags, MaxspeedNumbersAndUnits) {
  EXPECT_DOUBLE_EQ(*parseMaxspeed("50"), 50.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed(" 30 "), 30.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("50 km/h"), 50.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("50kmh"), 50.0);
  EXPECT_NEAR(*parseMaxspeed("30 mph"), 48.28, 0.01);
  EXPECT_NEAR(*parseMaxspeed("20mph"), 32.19, 0.01);
  EXPECT_NEAR(*parseMaxspeed("10 knots"), 18.52, 0.01);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("50;30"), 50.0) << "several values: the first";
}

TEST(StreetTags, MaxspeedZones) {
  EXPECT_DOUBLE_EQ(*parseMaxspeed("DE:urban"), 50.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("de:rural"), 100.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("DE:zone30"), 30.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("DE:zone:30"), 30.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("DE:zone:20"), 20.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("NL:rural"), 80.0);
  EXPECT_NEAR(*parseMaxspeed("GB:nsl_single"), 96.56, 0.01);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("walk"), 7.0);
  EXPECT_DOUBLE_EQ(*parseMaxspeed("DE:living_street"), 7.0);
  EXPECT_TRUE(std::isinf(*parseMaxspeed("none")));
  EXPECT_TRUE(std::isinf(*parseMaxspeed("DE:motorway")));
}

TEST(StreetTags, MaxspeedUnparsable) {
  EXPECT_FALSE(parseMaxspeed("fast"));
  EXPECT_FALSE(parseMaxspeed(""));
  EXPECT_FALSE(parseMaxspeed("50 furlongs"));
  EXPECT_FALSE(parseMaxspeed("XX:nowhere"));
  EXPECT_FALSE(parseMaxspeed("signals"));
  EXPECT_TRUE(isVariableMaxspeed("signals"));
  EXPECT_TRUE(isVariableMaxspeed("variable"));
  EXPECT_FALSE(isVariableMaxspeed("fast"));
}

TEST(StreetTags, OnewayVariants) {
  for (const char* v : {"yes", "true", "1", "YES", " yes "})
    EXPECT_EQ(parseOneway(v), Oneway::Forward) << v;
  for (const char* v : {"-1", "reverse"}) EXPECT_EQ(parseOneway(v), Oneway::Backward) << v;
  for (const char* v : {"no", "false", "0", "reversible", "alternating"}) {
    EXPECT_EQ(parseOneway(v), Oneway::No) << v;
  }
  EXPECT_FALSE(parseOneway("perhaps"));
  EXPECT_EQ(impliedOneway(RoadClass::Motorway, false, false), Oneway::Forward);
  EXPECT_EQ(impliedOneway(RoadClass::Motorway, true, false), Oneway::Forward);
  EXPECT_EQ(impliedOneway(RoadClass::Residential, false, true), Oneway::Forward);
  EXPECT_EQ(impliedOneway(RoadClass::Primary, false, false), Oneway::No);
}

TEST(StreetTags, RoadClasses) {
  bool link = false;
  EXPECT_EQ(roadClassOf("primary_link", link), RoadClass::Primary);
  EXPECT_TRUE(link);
  EXPECT_EQ(roadClassOf("residential", link), RoadClass::Residential);
  EXPECT_FALSE(link);
  EXPECT_EQ(roadClassOf("footway", link), RoadClass::Footway);
  EXPECT_FALSE(roadClassOf("proposed", link));
  EXPECT_FALSE(roadClassOf("platform", link));
  EXPECT_FALSE(roadClassOf("footway_link", link)) << "only classified roads have links";
  EXPECT_TRUE(isVehicleRoad(RoadClass::Track));
  EXPECT_FALSE(isVehicleRoad(RoadClass::Pedestrian));
}

TEST(StreetTags, LaneWidthsAndDefaults) {
  EXPECT_DOUBLE_EQ(laneWidthM(RoadClass::Motorway), 3.75);
  EXPECT_DOUBLE_EQ(laneWidthM(RoadClass::Primary), 3.5);
  EXPECT_DOUBLE_EQ(laneWidthM(RoadClass::Secondary), 3.5);
  EXPECT_DOUBLE_EQ(laneWidthM(RoadClass::Residential), 3.0);
  EXPECT_DOUBLE_EQ(laneWidthM(RoadClass::Service), 2.75);
  EXPECT_EQ(defaultLanes(RoadClass::Motorway, false, true), 2);
  EXPECT_EQ(defaultLanes(RoadClass::Residential, false, false), 2);
  EXPECT_EQ(defaultLanes(RoadClass::Residential, false, true), 1);
  EXPECT_EQ(defaultLanes(RoadClass::Primary, true, true), 1) << "links have one lane";
  EXPECT_EQ(defaultLanes(RoadClass::Service, false, false), 1);
  EXPECT_DOUBLE_EQ(defaultPathWidthM(RoadClass::Footway, false), 2.0);
  EXPECT_DOUBLE_EQ(defaultPathWidthM(RoadClass::Path, false), 1.5);
}

TEST(StreetTags, WaterwayKinds) {
  EXPECT_EQ(waterwayKindOf("river"), WaterwayKind::River);
  EXPECT_EQ(waterwayKindOf("ditch"), WaterwayKind::Ditch);
  EXPECT_FALSE(waterwayKindOf("riverbank"));
  EXPECT_FALSE(waterwayKindOf("weir"));
  EXPECT_DOUBLE_EQ(defaultWaterwayWidthM(WaterwayKind::Stream), 2.5);
}

}  // namespace
}  // namespace polis
