// Streets, areas and ground layers on the real Aachen extract ($POLIS_DATA, else
// <source>/../shared/data). Skipped when the data is absent. Prints counts and timings.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <glm/geometric.hpp>

#include "city/ground_layers.hpp"
#include "importers/osm_import.hpp"
#include "../../support/time_limits.hpp"

namespace polis {
namespace {

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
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

class AachenGround : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto file = dataFile("aachen.osm.pbf");
    if (file.empty()) return;
    s_import = new OsmImportResult(importOsm(file, {}, s_diagnostics));
    std::printf("%s", importSummary(*s_import, s_diagnostics).c_str());
  }
  static void TearDownTestSuite() {
    delete s_import;
    s_import = nullptr;
  }
  void SetUp() override {
    if (!s_import) GTEST_SKIP() << "aachen.osm.pbf not found (set POLIS_DATA)";
  }
  static inline OsmImportResult* s_import = nullptr;
  static inline Diagnostics s_diagnostics;
};

TEST_F(AachenGround, StreetCounts) {
  const auto& r = *s_import;
  std::size_t roads = 0, with_lanes = 0, with_maxspeed = 0, oneway = 0, bridges = 0, tunnels = 0;
  for (const auto& way : r.streets) {
    roads += isVehicleRoad(way.road_class);
    with_maxspeed += way.maxspeed_kmh.has_value();
    oneway += way.oneway != Oneway::No;
    bridges += way.bridge;
    tunnels += way.tunnel;
    with_lanes += way.lanes >= 3;
  }
  std::size_t signals = 0, crossings = 0, junction_nodes = 0;
  for (const auto& node : r.street_nodes) {
    signals += node.traffic_signals;
    crossings += node.crossing != CrossingKind::None;
    junction_nodes += node.way_count >= 2;
  }
  std::printf(
      "aachen streets: %zu ways (%zu carriageways, %zu oneway, %zu with maxspeed, "
      "%zu bridges, %zu tunnels), %zu nodes (%zu shared), %zu signals, %zu crossings, "
      "%zu areas, %zu waterways; import %.3f s\n",
      r.streets.size(), roads, oneway, with_maxspeed, bridges, tunnels, r.street_nodes.size(),
      junction_nodes, signals, crossings, r.areas.size(), r.waterways.size(), r.parse_seconds);
  // The data README: ~14,900 highway ways, 2,910 with maxspeed, 1,670 oneway, 580 signals.
  EXPECT_GT(r.streets.size(), 13500u);
  EXPECT_LT(r.streets.size(), 16000u);
  EXPECT_GT(with_maxspeed, 2500u);
  EXPECT_GT(oneway, 1400u);
  EXPECT_GT(signals, 450u);
  EXPECT_GT(crossings, 300u);
  EXPECT_GT(bridges, 20u);
  EXPECT_GT(r.areas.size(), 1000u);
  EXPECT_GT(r.waterways.size(), 10u);
  for (const auto& way : r.streets) {
    ASSERT_GE(way.nodes.size(), 2u);
    ASSERT_GT(way.width_m, 0.0);
    ASSERT_LE(way.width_m, 100.0);
    for (uint32_t n : way.nodes) ASSERT_LT(n, r.street_nodes.size());
  }
  std::size_t forests = 0;
  for (const auto& area : r.areas) forests += area.kind == AreaKind::Forest;
  EXPECT_GT(forests, 100u) << "the README counts 265 forests";
}

TEST_F(AachenGround, GroundMeshBuildsQuickly) {
  // Asserted on process CPU time (all threads): it hardly depends on what else the machine
  // runs, and bounds the wall time on an idle machine from above.
  Diagnostics diagnostics;
  const double cpu_start = cpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  const GroundMesh mesh = buildGroundLayers(*s_import, diagnostics);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = cpuSeconds() - cpu_start;
  std::printf("%s", groundSummary(mesh).c_str());
  // Aachen tags turn:lanes on hundreds of approaches; every arrow lies inside its carriageway.
  EXPECT_GT(mesh.lane_arrows.size(), 500u);
  for (const LaneArrow& a : mesh.lane_arrows) {
    const StreetWay& way = s_import->streets[a.way];
    double nearest = 1e9;
    for (std::size_t i = 0; i + 1 < way.nodes.size(); ++i) {
      const glm::dvec2 p = s_import->street_nodes[way.nodes[i]].position;
      const glm::dvec2 d = s_import->street_nodes[way.nodes[i + 1]].position - p;
      const double t = std::clamp(glm::dot(a.base - p, d) / glm::dot(d, d), 0.0, 1.0);
      nearest = std::min(nearest, glm::length(a.base - (p + d * t)));
    }
    EXPECT_LT(nearest, way.width_m * 0.5 + 0.5) << "way " << way.osm_id;
  }
  std::printf("aachen ground mesh: %.3f s wall, %.3f s cpu, %zu warnings\n", seconds, cpu,
              diagnostics.count());
  diagnostics.print(stdout, 10);
  // A guard against pathological slow-downs, not a benchmark: bench/ measures the speed.
  EXPECT_LT(cpu, 6.0 * test::kTimeScale);
  const std::size_t warnings = diagnostics.count();
  EXPECT_GT(mesh.stats.crossings, 300u);
  EXPECT_GT(mesh.stats.stop_lines, 400u);
  EXPECT_GT(mesh.stats.bridges, 20u);
  EXPECT_GT(mesh.stats.pillars, 10u);
  EXPECT_LT(warnings, 20u);
  std::size_t road_polygons = 0;
  for (const auto& d : mesh.draws) {
    if (d.layer == GroundLayer::Roads) road_polygons += d.polygon_count;
  }
  EXPECT_GT(road_polygons, 0u);
  for (const auto& v : mesh.vertices) {
    ASSERT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) &&
                std::isfinite(v.position.z));
  }
}

TEST_F(AachenGround, DrapedGroundMeshFollowsTerrain) {
  Diagnostics diagnostics;
  GroundLayerOptions options;
  // A gentle synthetic relief: Aachen's valley is ~100 m deep over a few km.
  options.ground_height = [](double x, double y) {
    return 40.0 * std::sin(x / 900.0) * std::cos(y / 700.0);
  };
  const double cpu_start = cpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  const GroundMesh mesh = buildGroundLayers(*s_import, diagnostics, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = cpuSeconds() - cpu_start;
  std::printf("aachen draped ground mesh: %.3f s wall, %.3f s cpu, %zu triangles\n", seconds, cpu,
              mesh.indices.size() / 3);
  EXPECT_LT(cpu, 12.0 * test::kTimeScale);
  // Areas and water lie on the terrain; roads too, except bridge decks (checked elsewhere).
  for (const auto& d : mesh.draws) {
    if (d.layer != GroundLayer::Areas && d.layer != GroundLayer::Water) continue;
    for (uint32_t i = d.first_index; i < d.first_index + d.index_count; i += 97) {
      const auto& p = mesh.vertices[mesh.indices[i]].position;
      ASSERT_NEAR(p.z, options.ground_height(p.x, p.y), 0.05);
    }
  }
}

}  // namespace
}  // namespace polis
