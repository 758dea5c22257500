// OSM import on the real extracts in the shared data folder ($POLIS_DATA, else
// <source>/../shared/data). Skipped when the data is absent.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#include "importers/osm_import.hpp"

namespace polis {
namespace {

// Per-process temporary file, so concurrent test runs on one machine do not collide.
std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("polis_test_" + std::to_string(::getpid()) + "_" + name);
}

std::filesystem::path dataFile(const char* name) {
  if (const char* env = std::getenv("POLIS_DATA")) {
    const auto path = std::filesystem::path(env) / name;
    if (std::filesystem::exists(path)) return path;
  }
  const auto path = std::filesystem::path(POLIS_SOURCE_DIR) / ".." / "shared" / "data" / name;
  if (std::filesystem::exists(path)) return path;
  return {};
}

TEST(OsmRealData, AachenBuildings) {
  const auto file = dataFile("aachen.osm.pbf");
  if (file.empty()) GTEST_SKIP() << "aachen.osm.pbf not found (set POLIS_DATA)";
  Diagnostics diagnostics;
  const auto result = importOsm(file, {}, diagnostics);
  std::printf("%s", importSummary(result, diagnostics).c_str());
  std::printf("aachen.osm.pbf: %zu buildings in %.3f s\n", result.buildings.size(),
              result.parse_seconds);

  EXPECT_FALSE(result.truncated);
  EXPECT_GT(result.buildings.size(), 30000u);
  std::size_t parts = 0, relations = 0, with_holes = 0;
  for (const auto& record : result.buildings) {
    parts += record.is_part;
    relations += record.osm_type == OsmType::Relation;
    for (const auto& polygon : record.polygons) with_holes += !polygon.holes.empty();
  }
  EXPECT_GT(parts, 300u);
  EXPECT_GT(relations, 30u);
  EXPECT_GT(with_holes, 10u);
  EXPECT_GT(result.outlines_replaced_by_parts, 0u);
  // The header bbox of the extract is 6.026,50.745 - 6.148,50.794.
  EXPECT_NEAR(result.origin.lat_deg, 50.77, 0.01);
  EXPECT_NEAR(result.origin.lon_deg, 6.087, 0.01);
  // Every building lies within the ~8.6 x 5.4 km extract around the origin.
  for (const auto& record : result.buildings) {
    for (const auto& p : record.polygons.front().outer) {
      ASSERT_LT(std::abs(p.x), 6000.0) << record.osm_id;
      ASSERT_LT(std::abs(p.y), 4000.0) << record.osm_id;
    }
  }
  EXPECT_LT(diagnostics.count(), result.buildings.size() / 20) << "real data is mostly clean";
}

// Imports the first `share` of monaco.osm.pbf's bytes from a temporary copy.
OsmImportResult importTruncatedMonaco(const std::filesystem::path& source, double share,
                                      Diagnostics& diagnostics) {
  std::ifstream in(source, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(static_cast<std::size_t>(static_cast<double>(bytes.size()) * share));
  const auto path = tempFile("monaco_truncated.osm.pbf");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  OsmImportResult result;
  EXPECT_NO_THROW(result = importOsm(path, {}, diagnostics));
  std::filesystem::remove(path);
  std::printf("first %.0f%% of monaco.osm.pbf:\n%s", share * 100,
              importSummary(result, diagnostics).c_str());
  return result;
}

// monaco.osm.pbf holds its nodes in bytes 0-47 %, ways in 47-79 %, relations after that.
TEST(OsmRealData, TruncatedPbfInNodesWarns) {
  const auto source = dataFile("monaco.osm.pbf");
  if (source.empty()) GTEST_SKIP() << "monaco.osm.pbf not found (set POLIS_DATA)";
  Diagnostics diagnostics;
  const auto result = importTruncatedMonaco(source, 0.4, diagnostics);
  EXPECT_TRUE(result.truncated);
  EXPECT_EQ(diagnostics.count("truncated-input"), 1u);
}

TEST(OsmRealData, TruncatedPbfKeepsWhatWasRead) {
  const auto source = dataFile("monaco.osm.pbf");
  if (source.empty()) GTEST_SKIP() << "monaco.osm.pbf not found (set POLIS_DATA)";
  Diagnostics diagnostics;
  const auto result = importTruncatedMonaco(source, 0.9, diagnostics);
  EXPECT_TRUE(result.truncated);
  EXPECT_EQ(diagnostics.count("truncated-input"), 1u);
  EXPECT_GT(result.buildings.size(), 500u) << "the ways before the cut must be kept";
}

TEST(OsmRealData, MonacoBuildings) {
  const auto file = dataFile("monaco.osm.pbf");
  if (file.empty()) GTEST_SKIP() << "monaco.osm.pbf not found (set POLIS_DATA)";
  Diagnostics diagnostics;
  const auto result = importOsm(file, {}, diagnostics);
  std::printf("%s", importSummary(result, diagnostics).c_str());
  EXPECT_FALSE(result.truncated);
  EXPECT_GT(result.buildings.size(), 800u);
}

}  // namespace
}  // namespace polis
