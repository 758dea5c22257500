// Tile streaming (scene/tile_streamer.hpp) on a generated town big enough for the parser to
// hand over tiles before the way section ends: the event log shows tiles leaving the parser
// first, and the final render equals the one of the whole-file load, byte for byte.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scene/city_inputs.hpp"
#include "scene/session.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr int kGrid = 96;             // buildings per row and column: 9,216 buildings
constexpr double kSpacingM = 16;      // 10 m squares 6 m apart: no walls touch
constexpr double kMetresPerDegLat = 111320.0;

// Rows in the south third state their heights and flat roofs (their tiles must not be
// regenerated); the rest leave heights to the neighbourhood estimate, and every 50th of them
// holds a building:part, which replaces the outline once the whole file is read.
fs::path writeTown() {
  const fs::path file = fs::temp_directory_path() / "polis_tile_stream_town.osm";
  std::ofstream out(file);
  out << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6' generator='test'>\n";
  out << "<bounds minlat='50.0' minlon='6.0' maxlat='50.02' maxlon='6.03'/>\n";
  const double lon_scale = kMetresPerDegLat * std::cos(50.005 * 3.14159265358979 / 180.0);
  int64_t node = 1;
  auto writeSquare = [&](double x, double y, double half) {
    const double xs[4] = {x - half, x + half, x + half, x - half};
    const double ys[4] = {y - half, y - half, y + half, y + half};
    for (int k = 0; k < 4; ++k) {
      char line[160];
      std::snprintf(line, sizeof line, "<node id='%lld' lat='%.8f' lon='%.8f'/>\n",
                    static_cast<long long>(node + k), 50.0 + ys[k] / kMetresPerDegLat,
                    6.0 + xs[k] / lon_scale);
      out << line;
    }
    node += 4;
  };
  for (int j = 0; j < kGrid; ++j)
    for (int i = 0; i < kGrid; ++i) {
      writeSquare(20 + i * kSpacingM, 20 + j * kSpacingM, 5);
      if (j >= kGrid / 3 && (i + j * kGrid) % 50 == 0)
        writeSquare(20 + i * kSpacingM, 20 + j * kSpacingM, 2);
    }
  node = 1;
  int64_t way = 1;
  auto writeWay = [&](const std::string& tags) {
    out << "<way id='" << way++ << "'>";
    for (int k = 0; k < 5; ++k) out << "<nd ref='" << node + (k % 4) << "'/>";
    out << tags << "</way>\n";
    node += 4;
  };
  for (int j = 0; j < kGrid; ++j)
    for (int i = 0; i < kGrid; ++i) {
      const bool tagged = j < kGrid / 3;
      writeWay(tagged ? "<tag k='building' v='yes'/><tag k='height' v='" +
                            std::to_string(6 + (i * 7 + j * 3) % 20) +
                            "'/><tag k='roof:shape' v='flat'/>"
                      : "<tag k='building' v='" + std::string(i % 3 ? "house" : "yes") + "'/>");
      if (!tagged && (i + j * kGrid) % 50 == 0)
        writeWay("<tag k='building:part' v='yes'/><tag k='height' v='30'/>");
    }
  out << "</osm>\n";
  return file;
}

struct Render {
  std::unique_ptr<Session> session;
  FrameResult frame;
  uint32_t validation = 0;
};

Render render(const SourceArgs& source, bool tiled) {
  Render r;
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  beginBuildings(*renderer);
  const CityTileSinks sinks{
      [&](uint64_t key, const CityMesh& mesh) { setCityPiece(*renderer, key, mesh); },
      [&](uint64_t key) { removeBuildingsPiece(*renderer, key); }};
  int exit_code = 0;
  r.session = openSession(source, exit_code, {}, tiled ? sinks : CityTileSinks{});
  EXPECT_TRUE(r.session) << "exit code " << exit_code;
  if (!r.session) return r;
  if (!tiled) setCity(*renderer, r.session->city.mesh);
  setCityGround(*renderer, r.session->city.terrain_chunks, &r.session->city.ground);
  uploadInstances(*renderer, r.session->city);
  const auto camera = resolveCamera(source, *r.session);
  EXPECT_TRUE(camera);
  if (!camera) return r;
  FrameOptions options;
  options.width = 256;
  options.height = 192;
  r.frame = renderer->render(*camera, options);
  r.validation = renderer->validationMessageCount();
  return r;
}

std::size_t firstIndex(const std::vector<TileStreamEvent>& events, TileStreamEvent::Kind kind) {
  const auto it = std::find_if(events.begin(), events.end(),
                               [&](const TileStreamEvent& e) { return e.kind == kind; });
  return static_cast<std::size_t>(it - events.begin());
}

TEST(TileStream, TilesLeaveTheParserEarlyAndTheFinalImageMatchesTheWholeFileLoad) {
  const fs::path town = writeTown();
  SourceArgs source{.osm = town.string()};
  source.tile_size_m = 0;
  const Render whole = render(source, false);
  source.tile_size_m = 250;
  const Render tiled = render(source, true);
  ASSERT_TRUE(whole.session && tiled.session);
  fs::remove(town);

  const StreamTimings& s = tiled.session->city.streaming;
  ASSERT_TRUE(s.tiled);
  EXPECT_FALSE(whole.session->city.streaming.tiled);
  // Ordered by one mutex: a tile was handed over while ways were still being read.
  const std::size_t handed = firstIndex(s.events, TileStreamEvent::Kind::TileHandedOver);
  const std::size_t ways_done = firstIndex(s.events, TileStreamEvent::Kind::WaySectionEnded);
  const std::size_t parsed = firstIndex(s.events, TileStreamEvent::Kind::ParseFinished);
  ASSERT_LT(parsed, s.events.size());
  EXPECT_LT(handed, ways_done);
  EXPECT_LT(ways_done, parsed);
  EXPECT_LT(firstIndex(s.events, TileStreamEvent::Kind::TileUploaded),
            firstIndex(s.events, TileStreamEvent::Kind::TilesFixed));
  // Estimated heights and replaced outlines changed some tiles, the tagged rows none.
  EXPECT_GT(s.fixup.regenerated, 0u);
  EXPECT_LT(s.fixup.regenerated, s.fixup.tiles);
  std::printf("tile stream: %zu pieces while parsing, %zu of %zu tiles regenerated\n", s.batches,
              s.fixup.regenerated, s.fixup.tiles);

  const LoadedCity& a = whole.session->city;
  const LoadedCity& b = tiled.session->city;
  EXPECT_EQ(a.import.outlines_replaced_by_parts, b.import.outlines_replaced_by_parts);
  EXPECT_GT(b.import.outlines_replaced_by_parts, 0u);
  EXPECT_EQ(a.mesh.buildings.size(), b.mesh.buildings.size());
  EXPECT_EQ(a.mesh.indices.size(), b.mesh.indices.size());
  EXPECT_EQ(a.mesh.facades.size(), b.mesh.facades.size());
  EXPECT_EQ(a.estimated_heights, b.estimated_heights);
  EXPECT_EQ(whole.session->diagnostics.count(), tiled.session->diagnostics.count());
  EXPECT_EQ(tiled.frame.rgba, whole.frame.rgba);
  EXPECT_EQ(whole.validation + tiled.validation, 0u);
}

}  // namespace
}  // namespace polis
