// Street, area and waterway import on the hand-written files tests/data/osm/streets_*.osm
// (written by make_street_tests.py; geometry in local metres around the bounds' centre).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>

#include "importers/footprint_geometry.hpp"
#include "importers/osm_import.hpp"

namespace polis {
namespace {

const std::filesystem::path kOsmDir = std::filesystem::path(POLIS_TEST_DATA_DIR) / "osm";

OsmImportResult importFile(const char* name, Diagnostics& diagnostics) {
  return importOsm(kOsmDir / name, {}, diagnostics);
}

const StreetWay* street(const OsmImportResult& r, int64_t id) {
  for (const auto& way : r.streets) {
    if (way.osm_id == id) return &way;
  }
  return nullptr;
}

bool hasWarning(const Diagnostics& diagnostics, const std::string& kind, const std::string& where,
                const std::string& text = {}) {
  for (const auto& d : diagnostics.all()) {
    const bool ends = d.where.size() >= where.size() &&
                      d.where.compare(d.where.size() - where.size(), where.size(), where) == 0;
    if (d.kind == kind && ends && d.message.find(text) != std::string::npos) return true;
  }
  return false;
}

std::string allWarnings(const Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.all())
    out += d.kind + " | " + d.where + " | " + d.message + "\n";
  return out;
}

TEST(OsmStreets, WidthLaneAndOnewayRules) {
  Diagnostics diagnostics;
  const auto r = importFile("streets_rules.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  EXPECT_EQ(r.streets.size(), 19u) << "highway=proposed is not a street";
  EXPECT_FALSE(street(r, 190));

  struct Expect {
    int64_t id;
    double width;
    int lanes, forward, backward;
    Oneway oneway;
  };
  const Expect expects[] = {
      {10, 14.0, 4, 2, 2, Oneway::No},        // primary lanes=4: 4 x 3.5
      {20, 6.0, 2, 1, 1, Oneway::No},         // residential default: 2 x 3.0
      {30, 3.0, 1, 1, 0, Oneway::Forward},    // oneway residential: 1 lane
      {40, 7.0, 2, 0, 2, Oneway::Backward},   // oneway=-1: lanes run backward
      {50, 7.5, 2, 2, 0, Oneway::Forward},    // motorway: implied oneway, 2 x 3.75
      {60, 3.25, 1, 1, 0, Oneway::Forward},   // roundabout: implied oneway
      {70, 8.5, 2, 1, 1, Oneway::No},         // width tag wins over lanes
      {80, 3.0, 1, 1, 0, Oneway::Forward},    // oneway=true
      {90, 10.5, 3, 2, 1, Oneway::No},        // lanes:forward/backward add up
      {100, 10.5, 3, 2, 1, Oneway::No},       // turn:lanes:forward gives 2 forward lanes
      {130, 2.75, 1, 1, 0, Oneway::Forward},  // oneway=1
      {140, 3.75, 1, 1, 1, Oneway::No},       // motorway_link oneway=no: one shared lane
      {160, 3.0, 1, 1, 1, Oneway::No},        // lanes=1 two-way: shared
      {170, 14.0, 4, 4, 0, Oneway::Forward},  // lanes from turn:lanes
  };
  for (const auto& e : expects) {
    const StreetWay* way = street(r, e.id);
    ASSERT_NE(way, nullptr) << e.id;
    EXPECT_NEAR(way->width_m, e.width, 1e-9) << e.id;
    EXPECT_EQ(way->lanes, e.lanes) << e.id;
    EXPECT_EQ(way->lanes_forward, e.forward) << e.id;
    EXPECT_EQ(way->lanes_backward, e.backward) << e.id;
    EXPECT_EQ(way->oneway, e.oneway) << e.id;
  }
  EXPECT_TRUE(street(r, 70)->width_tagged);
  EXPECT_NEAR(*street(r, 70)->maxspeed_kmh, 48.28, 0.01);
  EXPECT_DOUBLE_EQ(*street(r, 80)->maxspeed_kmh, 50.0);
  EXPECT_FALSE(street(r, 20)->maxspeed_kmh);
  EXPECT_EQ(street(r, 100)->turn_lanes_forward,
            (std::vector<std::string>{"left", "through;right"}));
  EXPECT_EQ(street(r, 170)->turn_lanes_forward.size(), 4u);
  EXPECT_TRUE(street(r, 140)->link);
  EXPECT_EQ(street(r, 140)->road_class, RoadClass::Motorway);
  EXPECT_TRUE(street(r, 60)->roundabout);

  const StreetWay* market = street(r, 110);
  EXPECT_EQ(market->sidewalk, Sides::Both);
  EXPECT_EQ(market->surface, "sett");
  EXPECT_EQ(market->name, "Marktgasse");
  EXPECT_EQ(street(r, 180)->sidewalk, Sides::Left);
  EXPECT_DOUBLE_EQ(*street(r, 180)->maxspeed_kmh, 7.0);

  const StreetWay* crossing = street(r, 120);
  EXPECT_EQ(crossing->road_class, RoadClass::Footway);
  EXPECT_TRUE(crossing->crossing);
  EXPECT_EQ(crossing->crossing_kind, CrossingKind::Zebra);
  EXPECT_DOUBLE_EQ(crossing->width_m, 2.0);
  EXPECT_EQ(crossing->lanes, 0);
  EXPECT_EQ(street(r, 150)->oneway, Oneway::Forward);
  EXPECT_DOUBLE_EQ(street(r, 150)->width_m, 1.6);

  const StreetWay* viaduct = street(r, 200);
  EXPECT_TRUE(viaduct->bridge);
  EXPECT_EQ(viaduct->layer, 1) << "a bridge without layer counts as layer 1";

  // Geometry: 60 m west-east at y = 2 * id.
  const StreetWay* primary = street(r, 10);
  ASSERT_EQ(primary->nodes.size(), 2u);
  const glm::dvec2 a = r.street_nodes[primary->nodes[0]].position;
  const glm::dvec2 b = r.street_nodes[primary->nodes[1]].position;
  EXPECT_NEAR(a.x, 0.0, 0.05);
  EXPECT_NEAR(a.y, 20.0, 0.05);
  EXPECT_NEAR(b.x, 60.0, 0.05);
  EXPECT_NEAR(b.y, 20.0, 0.05);
}

TEST(OsmStreets, BadInputWarnsAndNeverCrashes) {
  Diagnostics diagnostics;
  OsmImportResult r;
  ASSERT_NO_THROW(r = importFile("streets_bad_input.osm", diagnostics));
  const std::string log = allWarnings(diagnostics);
  EXPECT_TRUE(hasWarning(diagnostics, "implausible-tag", "streets_bad_input.osm way 10", "width"))
      << log;
  EXPECT_DOUBLE_EQ(street(r, 10)->width_m, 6.0) << "absurd width falls back to lanes x 3 m";
  EXPECT_TRUE(hasWarning(diagnostics, "implausible-tag", "way 20", "lanes=40")) << log;
  EXPECT_EQ(street(r, 20)->lanes, 2);
  EXPECT_TRUE(hasWarning(diagnostics, "bad-tag", "way 30", "maxspeed")) << log;
  EXPECT_FALSE(street(r, 30)->maxspeed_kmh);
  EXPECT_TRUE(hasWarning(diagnostics, "bad-tag", "way 40", "oneway")) << log;
  EXPECT_EQ(street(r, 40)->oneway, Oneway::No);
  EXPECT_TRUE(hasWarning(diagnostics, "bad-tag", "way 50", "lanes")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "bad-tag", "way 60", "width")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "bad-tag", "way 70", "layer")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "bad-geometry", "way 100")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "missing-nodes", "way 101", "node 999999")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "bad-geometry", "way 102")) << log;
  EXPECT_FALSE(street(r, 100));
  EXPECT_FALSE(street(r, 101));
  EXPECT_FALSE(street(r, 102));
  EXPECT_EQ(r.streets.size(), 7u);
}

TEST(OsmStreets, JunctionNodesAreShared) {
  Diagnostics diagnostics;
  const auto r = importFile("streets_t_junction.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  ASSERT_EQ(r.streets.size(), 2u);
  EXPECT_EQ(r.street_nodes.size(), 4u);
  const uint32_t mid = r.streets[0].nodes[1];
  EXPECT_EQ(r.streets[1].nodes[0], mid);
  EXPECT_EQ(r.street_nodes[mid].way_count, 2);
  EXPECT_EQ(r.street_nodes[r.streets[0].nodes[0]].way_count, 1);
}

TEST(OsmStreets, SignalsAndCrossingNodes) {
  Diagnostics diagnostics;
  const auto r = importFile("streets_crossings.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  int signals = 0, crossings = 0;
  for (const auto& node : r.street_nodes) {
    const bool diagonal = node.position.y > 50;  // the second road, at 30 degrees
    if (node.traffic_signals) {
      ++signals;
      const bool forward = !diagonal && node.position.x < 150;
      EXPECT_EQ(node.signal_direction, forward ? NodeDirection::Forward : NodeDirection::Both);
    }
    if (node.crossing != CrossingKind::None) {
      ++crossings;
      EXPECT_EQ(node.crossing, CrossingKind::Zebra) << "untagged crossing=* paints a zebra";
      if (!diagonal) {
        EXPECT_NEAR(node.position.x, 50.0, 0.05);
      }
    }
  }
  EXPECT_EQ(signals, 3);
  EXPECT_EQ(crossings, 2);
  EXPECT_TRUE(r.streets[1].crossing);
}

TEST(OsmStreets, BridgesTunnelsAndLayers) {
  Diagnostics diagnostics;
  const auto r = importFile("streets_bridge.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  EXPECT_TRUE(street(r, 2)->bridge);
  EXPECT_EQ(street(r, 2)->layer, 1);
  EXPECT_EQ(street(r, 4)->layer, 2);
  EXPECT_TRUE(street(r, 5)->tunnel);
  EXPECT_EQ(street(r, 5)->layer, -1);
  EXPECT_FALSE(street(r, 1)->bridge);
}

TEST(OsmStreets, AreasWithHolesAndWaterways) {
  Diagnostics diagnostics;
  const auto r = importFile("streets_areas.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  EXPECT_EQ(r.buildings.size(), 1u);
  auto find = [&](AreaKind kind) -> const AreaRecord* {
    for (const auto& area : r.areas) {
      if (area.kind == kind) return &area;
    }
    return nullptr;
  };
  const AreaRecord* park = find(AreaKind::Park);
  ASSERT_NE(park, nullptr);
  EXPECT_EQ(park->osm_type, OsmType::Relation);
  EXPECT_EQ(park->osm_id, 1);
  ASSERT_EQ(park->polygons.size(), 1u);
  ASSERT_EQ(park->polygons[0].holes.size(), 1u);
  EXPECT_NEAR(signedArea(park->polygons[0].outer), 10000.0, 5.0);
  EXPECT_NEAR(signedArea(park->polygons[0].holes[0]), -1600.0, 2.0);
  EXPECT_TRUE(find(AreaKind::Forest));
  EXPECT_TRUE(find(AreaKind::Water));
  EXPECT_TRUE(find(AreaKind::Parking));
  EXPECT_TRUE(find(AreaKind::Pedestrian));
  EXPECT_TRUE(find(AreaKind::Residential));
  EXPECT_FALSE(find(AreaKind::Commercial)) << "landuse on a building is not ground";
  EXPECT_EQ(r.areas.size(), 7u);
  int pedestrian = 0;
  for (const auto& area : r.areas) pedestrian += area.kind == AreaKind::Pedestrian;
  EXPECT_EQ(pedestrian, 2) << "the area=yes way and the multipolygon relation";
  ASSERT_EQ(r.streets.size(), 1u) << "a pedestrian area is not a street, a pedestrian loop is";
  EXPECT_EQ(r.streets[0].osm_id, 119);

  ASSERT_EQ(r.waterways.size(), 2u);
  EXPECT_EQ(r.waterways[0].kind, WaterwayKind::River);
  EXPECT_DOUBLE_EQ(r.waterways[0].width_m, 20.0);
  EXPECT_EQ(r.waterways[1].kind, WaterwayKind::Stream);
  EXPECT_DOUBLE_EQ(r.waterways[1].width_m, 2.5);
  EXPECT_NEAR(r.waterways[0].points.back().x, 200.0, 0.05);
}

TEST(OsmStreets, OriginFromStreetsWithoutBoundsOrBuildings) {
  // No <bounds>, no building: the frame is anchored at the first street instead.
  const auto path = std::filesystem::temp_directory_path() /
                    ("polis_test_" + std::to_string(::getpid()) + "_street_only.osm");
  {
    std::ofstream out(path);
    out << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\">\n"
           "  <node id=\"1\" version=\"1\" lat=\"50.7700000\" lon=\"6.0800000\"/>\n"
           "  <node id=\"2\" version=\"1\" lat=\"50.7701000\" lon=\"6.0800000\"/>\n"
           "  <way id=\"5\" version=\"1\"><nd ref=\"1\"/><nd ref=\"2\"/>"
           "<tag k=\"highway\" v=\"residential\"/></way>\n</osm>\n";
  }
  Diagnostics diagnostics;
  const auto r = importOsm(path, {}, diagnostics);
  std::filesystem::remove(path);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  EXPECT_NEAR(r.origin.lat_deg, 50.77, 1e-9);
  EXPECT_NEAR(r.origin.lon_deg, 6.08, 1e-9);
  ASSERT_EQ(r.street_nodes.size(), 2u);
  EXPECT_NEAR(r.street_nodes[0].position.x, 0.0, 1e-6);
  EXPECT_NEAR(r.street_nodes[1].position.y, 11.1, 0.1);
}

}  // namespace
}  // namespace polis
