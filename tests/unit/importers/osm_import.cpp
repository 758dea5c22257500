// OSM import on small hand-written files in tests/data/osm.
#include "importers/osm_import.hpp"

#include <bzlib.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "importers/footprint_geometry.hpp"
#include "importers/tag_values.hpp"

namespace polis {
namespace {

const std::filesystem::path kOsmDir = std::filesystem::path(POLIS_TEST_DATA_DIR) / "osm";

// Per-process temporary file, so concurrent test runs on one machine do not collide.
std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("polis_test_" + std::to_string(::getpid()) + "_" + name);
}

// Imports `xml` written to a temporary file of that name.
OsmImportResult importText(const std::string& name, const std::string& xml, Diagnostics& diagnostics) {
  const auto path = tempFile(name);
  std::ofstream(path) << xml;
  auto result = importOsm(path, {}, diagnostics);
  std::filesystem::remove(path);
  return result;
}

OsmImportResult importFile(const char* name, Diagnostics& diagnostics,
                           OsmImportOptions options = {}) {
  return importOsm(kOsmDir / name, options, diagnostics);
}

const BuildingRecord* find(const OsmImportResult& result, int64_t id) {
  for (const auto& record : result.buildings) {
    if (record.osm_id == id) return &record;
  }
  return nullptr;
}

bool hasWarning(const Diagnostics& diagnostics, const std::string& kind,
                const std::string& where_suffix, const std::string& text = {}) {
  for (const auto& d : diagnostics.all()) {
    const bool where_matches = d.where.size() >= where_suffix.size() &&
                               d.where.compare(d.where.size() - where_suffix.size(),
                                               where_suffix.size(), where_suffix) == 0;
    if (d.kind == kind && where_matches && d.message.find(text) != std::string::npos) return true;
  }
  return false;
}

std::string allWarnings(const Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.all())
    out += d.kind + " | " + d.where + " | " + d.message + "\n";
  return out;
}

void expectNormalisedRing(const Ring& ring, bool outer) {
  ASSERT_GE(ring.size(), 3u);
  EXPECT_NE(ring.front(), ring.back()) << "closing point must be dropped";
  for (std::size_t i = 0; i < ring.size(); ++i) {
    EXPECT_NE(ring[i], ring[(i + 1) % ring.size()]) << "consecutive duplicate at " << i;
  }
  if (outer) {
    EXPECT_GT(signedArea(ring), 0.0) << "outer rings are counter-clockwise";
  } else {
    EXPECT_LT(signedArea(ring), 0.0) << "holes are clockwise";
  }
}

TEST(OsmImport, SimpleBuildingTags) {
  Diagnostics diagnostics;
  const auto result = importFile("simple_building.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  EXPECT_FALSE(result.truncated);
  ASSERT_EQ(result.buildings.size(), 2u);  // highway and building=no are not buildings

  const BuildingRecord* house = find(result, 100);
  ASSERT_NE(house, nullptr);
  EXPECT_EQ(house->osm_type, OsmType::Way);
  EXPECT_FALSE(house->is_part);
  EXPECT_EQ(house->building_type, "house");
  EXPECT_DOUBLE_EQ(house->height_m.value_or(-1), 12.5);
  EXPECT_DOUBLE_EQ(house->min_height_m.value_or(-1), 1.0);
  EXPECT_DOUBLE_EQ(house->levels.value_or(-1), 3.0);
  EXPECT_DOUBLE_EQ(house->min_level.value_or(-1), 1.0);
  EXPECT_DOUBLE_EQ(house->roof_levels.value_or(-1), 1.0);
  EXPECT_DOUBLE_EQ(house->roof_height_m.value_or(-1), 3.5);
  EXPECT_DOUBLE_EQ(house->roof_direction_deg.value_or(-1), 45.0);
  EXPECT_EQ(house->roof_orientation, RoofOrientation::Across);
  EXPECT_EQ(house->roof_shape, "gabled");
  ASSERT_TRUE(house->building_colour.has_value());
  EXPECT_NEAR(house->building_colour->g, srgbToLinear(0xd3 / 255.0f), 1e-6f);
  ASSERT_TRUE(house->roof_colour.has_value());
  EXPECT_NEAR(house->roof_colour->r, srgbToLinear(0xa5 / 255.0f), 1e-6f);
  EXPECT_EQ(house->building_material, "brick");
  EXPECT_EQ(house->roof_material, "roof_tiles");

  // Way 100 is drawn clockwise with node 2 repeated: 4 distinct corners, CCW, about 10.5 x 11.1 m.
  ASSERT_EQ(house->polygons.size(), 1u);
  const Polygon& footprint = house->polygons[0];
  EXPECT_TRUE(footprint.holes.empty());
  EXPECT_EQ(footprint.outer.size(), 4u);
  expectNormalisedRing(footprint.outer, true);
  EXPECT_NEAR(signedArea(footprint.outer), 0.00015 * 70.44e3 * 0.0001 * 111.2e3, 2.0);

  const BuildingRecord* flat = find(result, 101);
  ASSERT_NE(flat, nullptr);
  EXPECT_EQ(flat->building_type, "yes");
  EXPECT_NEAR(flat->height_m.value_or(-1), 40 * 0.3048, 1e-9);
  EXPECT_DOUBLE_EQ(flat->levels.value_or(-1), 2.5);
  EXPECT_EQ(flat->roof_shape, "flat");
  EXPECT_DOUBLE_EQ(flat->roof_direction_deg.value_or(-1), 135.0);
  ASSERT_TRUE(flat->building_colour.has_value());
  EXPECT_FLOAT_EQ(flat->building_colour->b, 1.0f);
  EXPECT_FALSE(flat->roof_colour.has_value());
}

TEST(OsmImport, OriginFromHeaderBounds) {
  Diagnostics diagnostics;
  const auto result = importFile("simple_building.osm", diagnostics);
  // <bounds> is 50.769..50.771, 6.079..6.081.
  EXPECT_NEAR(result.origin.lat_deg, 50.770, 1e-9);
  EXPECT_NEAR(result.origin.lon_deg, 6.080, 1e-9);
  // Way 100's south-west corner is node 1 at exactly the origin.
  const BuildingRecord* house = find(result, 100);
  ASSERT_NE(house, nullptr);
  double nearest = 1e9;
  for (const auto& p : house->polygons[0].outer) nearest = std::min(nearest, std::hypot(p.x, p.y));
  EXPECT_LT(nearest, 1e-6);
}

TEST(OsmImport, OriginFromOptions) {
  Diagnostics diagnostics;
  OsmImportOptions options;
  options.origin = GeoPoint{50.7700, 6.0790, 0.0};
  const auto result = importFile("simple_building.osm", diagnostics, options);
  EXPECT_DOUBLE_EQ(result.origin.lon_deg, 6.0790);
  const BuildingRecord* house = find(result, 100);
  ASSERT_NE(house, nullptr);
  // Node 1 is 0.001 deg east of this origin: ~70.4 m.
  double min_x = 1e9;
  for (const auto& p : house->polygons[0].outer) min_x = std::min(min_x, p.x);
  EXPECT_NEAR(min_x, 70.44, 0.2);
}

TEST(OsmImport, MultipolygonWithCourtyard) {
  Diagnostics diagnostics;
  const auto result = importFile("courtyard.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  ASSERT_EQ(result.buildings.size(), 1u);  // the untagged member ways are not buildings
  const BuildingRecord& building = result.buildings[0];
  EXPECT_EQ(building.osm_type, OsmType::Relation);
  EXPECT_EQ(building.osm_id, 500);
  EXPECT_EQ(building.building_type, "apartments");
  EXPECT_DOUBLE_EQ(building.levels.value_or(-1), 4.0);
  EXPECT_EQ(building.roof_shape, "flat");
  ASSERT_EQ(building.polygons.size(), 1u);
  const Polygon& polygon = building.polygons[0];
  expectNormalisedRing(polygon.outer, true);
  ASSERT_EQ(polygon.holes.size(), 1u);
  expectNormalisedRing(polygon.holes[0], false);
  EXPECT_EQ(polygon.outer.size(), 4u);
  EXPECT_EQ(polygon.holes[0].size(), 4u);
  // No <bounds>: origin is the centre of the first building, so the courtyard is around (0, 0).
  EXPECT_NEAR(result.origin.lat_deg, 50.7802, 1e-9);
  EXPECT_NEAR(result.origin.lon_deg, 6.0903, 1e-9);
  EXPECT_TRUE(pointInRing(polygon.holes[0], {0.0, 0.0}));
  const double outer_area = signedArea(polygon.outer);
  const double hole_area = -signedArea(polygon.holes[0]);
  EXPECT_NEAR(outer_area / hole_area, 6.0, 0.01);  // 4x6 vs 2x2 grid steps
}

TEST(OsmImport, PartsReplaceTheirOutline) {
  Diagnostics diagnostics;
  const auto result = importFile("building_parts.osm", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  EXPECT_EQ(result.outlines_replaced_by_parts, 1u);
  EXPECT_EQ(find(result, 600), nullptr) << "outline with parts must be dropped";
  ASSERT_EQ(result.buildings.size(), 4u);
  const BuildingRecord* west = find(result, 601);
  const BuildingRecord* tower = find(result, 602);
  ASSERT_NE(west, nullptr);
  ASSERT_NE(tower, nullptr);
  EXPECT_TRUE(west->is_part);
  EXPECT_EQ(west->building_type, "yes");
  EXPECT_DOUBLE_EQ(west->height_m.value_or(-1), 10.0);
  EXPECT_TRUE(tower->is_part);
  EXPECT_EQ(tower->building_type, "tower");
  EXPECT_DOUBLE_EQ(tower->min_height_m.value_or(-1), 0.0);
  EXPECT_EQ(tower->roof_shape, "pyramidal");
  ASSERT_TRUE(tower->building_colour.has_value()) << "colour=* counts on parts";
  EXPECT_FLOAT_EQ(tower->building_colour->r, 1.0f);
  EXPECT_NE(find(result, 610), nullptr);
  EXPECT_NE(find(result, 640), nullptr) << "a neighbour sharing a wall keeps its outline";
}

TEST(OsmImport, BadInputWarnsAndKeepsTheRest) {
  Diagnostics diagnostics;
  const auto result = importFile("bad_input.osm", diagnostics);
  const std::string log = allWarnings(diagnostics);
  EXPECT_FALSE(result.truncated);

  EXPECT_TRUE(hasWarning(diagnostics, "missing-nodes", "bad_input.osm way 700")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "bad-geometry", "bad_input.osm way 701", "intersect")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "implausible-tag", "way 702", "height=\"-5\" is negative"))
      << log;
  EXPECT_TRUE(hasWarning(diagnostics, "implausible-tag", "way 703", "height=\"99999\" exceeds"))
      << log;
  EXPECT_TRUE(
      hasWarning(diagnostics, "bad-tag", "way 704", "height=\"tall\" is not a length; ignored"))
      << log;
  EXPECT_TRUE(hasWarning(diagnostics, "bad-tag", "way 704", "building:levels=\"many\"")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "bad-tag", "way 704", "roof:colour=\"blurple\"")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "implausible-tag", "way 705", "min_height")) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "implausible-tag", "way 705", "building:levels=\"300\""))
      << log;
  EXPECT_TRUE(hasWarning(diagnostics, "bad-geometry", "way 706", "not closed")) << log;
  bool collinear_warned = false;
  for (const auto& d : diagnostics.all()) collinear_warned |= d.where == "bad_input.osm way 707";
  EXPECT_TRUE(collinear_warned) << log;
  EXPECT_TRUE(hasWarning(diagnostics, "incomplete-relation", "bad_input.osm relation 708")) << log;

  ASSERT_EQ(result.buildings.size(), 4u) << log;
  for (int64_t id : {702, 703, 704}) {
    const BuildingRecord* record = find(result, id);
    ASSERT_NE(record, nullptr) << id;
    EXPECT_FALSE(record->height_m.has_value()) << id;
  }
  const BuildingRecord* inconsistent = find(result, 705);
  ASSERT_NE(inconsistent, nullptr);
  EXPECT_DOUBLE_EQ(inconsistent->height_m.value_or(-1), 10.0);
  EXPECT_FALSE(inconsistent->min_height_m.has_value());
  EXPECT_FALSE(inconsistent->levels.has_value());
}

TEST(OsmImport, SummaryListsCountsShapesAndWarnings) {
  Diagnostics diagnostics;
  auto result = importFile("building_parts.osm", diagnostics);
  const std::string summary = importSummary(result, diagnostics);
  EXPECT_NE(summary.find("buildings: 4 (parts 2, outlines replaced by parts 1)"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("roof shapes: untagged 2, flat 1, pyramidal 1"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("warnings: 0"), std::string::npos) << summary;

  Diagnostics bad_diagnostics;
  result = importFile("bad_input.osm", bad_diagnostics);
  const std::string bad_summary = importSummary(result, bad_diagnostics);
  EXPECT_NE(bad_summary.find("warnings: " + std::to_string(bad_diagnostics.count())),
            std::string::npos);
  EXPECT_NE(bad_summary.find("  missing-nodes: 1"), std::string::npos) << bad_summary;
}

TEST(OsmImport, ProgressIsMonotonicAndEndsAtOne) {
  Diagnostics diagnostics;
  std::vector<double> seen;
  OsmImportOptions options;
  options.progress = [&](double share) { seen.push_back(share); };
  importFile("simple_building.osm", diagnostics, options);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
}

TEST(OsmImport, ReadsBzip2) {
  std::ifstream in(kOsmDir / "simple_building.osm", std::ios::binary);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<char> compressed(xml.size() + xml.size() / 100 + 600);
  unsigned int compressed_size = static_cast<unsigned int>(compressed.size());
  ASSERT_EQ(
      BZ2_bzBuffToBuffCompress(compressed.data(), &compressed_size, const_cast<char*>(xml.data()),
                               static_cast<unsigned int>(xml.size()), 9, 0, 0),
      BZ_OK);
  const auto path = tempFile("simple_building.osm.bz2");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(compressed.data(), compressed_size);
  }
  Diagnostics diagnostics;
  const auto result = importOsm(path, {}, diagnostics);
  std::filesystem::remove(path);
  EXPECT_EQ(result.buildings.size(), 2u);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
}

TEST(OsmImport, NegativeIdsFromEditorFiles) {
  // JOSM saves objects that were never uploaded with negative ids.
  const auto path = tempFile("negative_ids.osm");
  std::ofstream(path) << R"(<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6" generator="JOSM">
  <node id="-1" lat="50.0000" lon="6.0000"/>
  <node id="-2" lat="50.0000" lon="6.0002"/>
  <node id="-3" lat="50.0001" lon="6.0002"/>
  <node id="-4" lat="50.0001" lon="6.0000"/>
  <way id="-10">
    <nd ref="-1"/><nd ref="-2"/><nd ref="-3"/><nd ref="-4"/><nd ref="-1"/>
    <tag k="building" v="yes"/><tag k="height" v="6"/>
  </way>
</osm>
)";
  Diagnostics diagnostics;
  const auto result = importOsm(path, {}, diagnostics);
  std::filesystem::remove(path);
  EXPECT_EQ(diagnostics.count(), 0u) << allWarnings(diagnostics);
  ASSERT_EQ(result.buildings.size(), 1u);
  EXPECT_EQ(result.buildings[0].osm_id, -10);
  EXPECT_DOUBLE_EQ(result.buildings[0].height_m.value_or(-1), 6.0);
}

TEST(OsmImport, WaysWithoutNodesAreSkippedWithAWarning) {
  // A way with no node at all (or one) must not reach the calls that read a node list's ends:
  // under UBSan those read before the buffer. The good building beside them is kept.
  Diagnostics diagnostics;
  const auto result = importText("nodeless_ways.osm", R"(<osm version="0.6">
  <node id="1" lat="50.0000" lon="6.0000"/>
  <node id="2" lat="50.0000" lon="6.0002"/>
  <node id="3" lat="50.0001" lon="6.0002"/>
  <node id="4" lat="50.0001" lon="6.0000"/>
  <way id="5"><tag /></way>
  <way id="6"><tag k="building" v="yes"/></way>
  <way id="7"><nd ref="1"/><tag k="building" v="yes"/></way>
  <way id="8"><tag k="shop" v="bakery"/><tag k="building" v="retail"/></way>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/>
    <tag k="building" v="yes"/></way>
</osm>
)", diagnostics);
  ASSERT_EQ(result.buildings.size(), 1u) << allWarnings(diagnostics);
  EXPECT_EQ(result.buildings[0].osm_id, 10);
  EXPECT_TRUE(hasWarning(diagnostics, "bad-geometry", "way 6", "0 nodes")) << allWarnings(diagnostics);
  EXPECT_TRUE(hasWarning(diagnostics, "bad-geometry", "way 7", "1 node")) << allWarnings(diagnostics);
  EXPECT_TRUE(hasWarning(diagnostics, "bad-geometry", "way 8")) << allWarnings(diagnostics);
}

TEST(OsmImport, InnerRingOutsideItsOuterRingIsAnOuterRingWithAWarning) {
  // Role mix-up: the "inner" ring lies beside the outer one. The assembler reads it as the
  // geometry says, a second outer ring (a second solid), which is now said, not silent.
  Diagnostics diagnostics;
  const auto result = importText("inner_outside.osm", R"(<osm version="0.6">
  <node id="1" lat="50.0000" lon="6.0000"/><node id="2" lat="50.0000" lon="6.0004"/>
  <node id="3" lat="50.0003" lon="6.0004"/><node id="4" lat="50.0003" lon="6.0000"/>
  <node id="5" lat="50.0000" lon="6.0010"/><node id="6" lat="50.0000" lon="6.0012"/>
  <node id="7" lat="50.0002" lon="6.0012"/><node id="8" lat="50.0002" lon="6.0010"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/></way>
  <way id="11"><nd ref="5"/><nd ref="6"/><nd ref="7"/><nd ref="8"/><nd ref="5"/></way>
  <relation id="20">
    <member type="way" ref="10" role="outer"/><member type="way" ref="11" role="inner"/>
    <tag k="type" v="multipolygon"/><tag k="building" v="yes"/>
  </relation>
</osm>
)", diagnostics);
  ASSERT_EQ(result.buildings.size(), 1u) << allWarnings(diagnostics);
  ASSERT_EQ(result.buildings[0].polygons.size(), 2u);
  EXPECT_TRUE(result.buildings[0].polygons[0].holes.empty());
  EXPECT_TRUE(result.buildings[0].polygons[1].holes.empty());
  EXPECT_TRUE(hasWarning(diagnostics, "bad-geometry", "relation 20", "member way 11 should have role outer"))
      << allWarnings(diagnostics);
}

TEST(OsmImport, WholeFileFailuresThrow) {
  Diagnostics diagnostics;
  EXPECT_THROW(importFile("does_not_exist.osm", diagnostics), OsmImportError);

  const auto unknown = tempFile("buildings.txt");
  const auto garbage = tempFile("garbage.osm.pbf");
  const auto not_xml = tempFile("not_xml.osm");
  std::ofstream(unknown) << "hello";
  std::ofstream(garbage) << "this is not a protocol buffer at all";
  std::ofstream(not_xml) << "building=yes\n";
  EXPECT_THROW(importOsm(unknown, {}, diagnostics), OsmImportError);
  EXPECT_THROW(importOsm(garbage, {}, diagnostics), OsmImportError);
  EXPECT_THROW(importOsm(not_xml, {}, diagnostics), OsmImportError);
  try {
    importOsm(garbage, {}, diagnostics);
  } catch (const OsmImportError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.osm.pbf"), std::string::npos);
  }
  std::filesystem::remove(unknown);
  std::filesystem::remove(garbage);
  std::filesystem::remove(not_xml);
}

TEST(OsmImport, TruncatedXmlWarnsInsteadOfThrowing) {
  std::ifstream in(kOsmDir / "building_parts.osm", std::ios::binary);
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  xml.resize(xml.find("<way id=\"640\"") + 20);
  const auto path = tempFile("truncated.osm");
  std::ofstream(path, std::ios::binary) << xml;
  Diagnostics diagnostics;
  OsmImportResult result;
  EXPECT_NO_THROW(result = importOsm(path, {}, diagnostics));
  std::filesystem::remove(path);
  // libosmium's XML parser drops its unfinished output block on a parse error, so for a file
  // this small nothing survives; the PBF test in osm_real_data.cpp checks kept buildings.
  EXPECT_TRUE(result.truncated);
  EXPECT_EQ(diagnostics.count("truncated-input"), 1u) << allWarnings(diagnostics);
}

// A bad coordinate stops libosmium's XML parser (expat cannot resume after an error): the
// warning says how far the read got, so a user knows how much of the file is missing.
TEST(OsmImport, ABadCoordinateSaysHowMuchOfTheFileWasLost) {
  std::ifstream in(kOsmDir / "building_parts.osm", std::ios::binary);
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = xml.rfind("lat=\"");  // the last node's
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, 5, "lat=\"north");
  const auto path = tempFile("bad_coordinate.osm");
  std::ofstream(path, std::ios::binary) << xml;
  Diagnostics diagnostics;
  OsmImportResult result;
  EXPECT_NO_THROW(result = importOsm(path, {}, diagnostics));
  std::filesystem::remove(path);
  EXPECT_TRUE(result.truncated);
  ASSERT_EQ(diagnostics.count("truncated-input"), 1u) << allWarnings(diagnostics);
  for (const Diagnostic& d : diagnostics.all())
    if (d.kind == "truncated-input") {
      EXPECT_NE(d.message.find("elements"), std::string::npos) << d.message;
      EXPECT_NE(d.message.find("% of the file not reached"), std::string::npos) << d.message;
    }
}

// Found by fuzz_osm_pbf: a PBF whose second blob header has no type string made libosmium
// call strncmp with a null pointer (importers/sanitizer_ignorelist.txt). The file is refused
// blob by blob with a counted warning, never a crash.
TEST(OsmImport, APbfBlobHeaderWithoutTypeIsAWarning) {
  Diagnostics diagnostics;
  OsmImportResult result;
  try {
    result = importOsm(kOsmDir / "blob_header_without_type.osm.pbf", {}, diagnostics);
    EXPECT_TRUE(result.truncated);
    EXPECT_EQ(diagnostics.count("truncated-input"), 1u) << allWarnings(diagnostics);
  } catch (const OsmImportError& e) {
    EXPECT_NE(std::string(e.what()).find("blob_header_without_type"), std::string::npos);
  }
  EXPECT_TRUE(result.buildings.empty());
}

}  // namespace
}  // namespace polis
