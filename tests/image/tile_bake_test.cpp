// Baked tiles (polis bake, docs/tile-format.md): the tiles and the base file written for a
// test scene hold exactly what the generator made (every field, by comparing the canonical
// encodings and the counts), a second bake is 'up to date', the image rendered from the tiles
// equals the direct render byte for byte, and damaged files are reported by name while the
// rest still renders.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <thread>

#include <gtest/gtest.h>

#include "apps/bake_command.hpp"
#include "scene/baked_city.hpp"
#include "scene/city_modules.hpp"
#include "scene/gpu_city.hpp"
#include "scene/session.hpp"
#include "scene/tile_loader.hpp"
#include "city/city_tiles.hpp"
#include "city/tile_file.hpp"

namespace polis {
namespace {

namespace fs = std::filesystem;

constexpr double kTileM = 30;  // small tiles, so a small scene makes several

SourceArgs sceneSource(const char* scene) {
  SourceArgs s;
  s.scene = std::string(POLIS_TEST_DATA_DIR) + "/scenes/" + scene;
  s.tile_size_m = kTileM;
  return s;
}

fs::path bake(const char* scene, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("polis_tile_bake_" + name);
  fs::remove_all(dir);
  BakeCommand cmd;
  cmd.source = sceneSource(scene);
  cmd.out = dir.string();
  cmd.quiet = true;
  EXPECT_EQ(cmd.run(), 0);
  return dir;
}

std::vector<uint8_t> readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeAll(const fs::path& file, const std::vector<uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

TEST(TileBake, TilesHoldExactlyWhatTheGeneratorMade) {
  for (const char* scene : {"lights.toml", "trees.toml"}) {
    SCOPED_TRACE(scene);
    const fs::path dir = bake(scene, "exact");
    // The in-memory generation: the final pieces as the renderer would hold them.
    std::map<uint64_t, CityMesh> pieces;
    const CityTileSinks sinks{[&](uint64_t key, const CityMesh& mesh) {
                                if (mesh.vertices.empty() && mesh.facades.empty()) pieces.erase(key);
                                else pieces[key] = mesh;
                              },
                              [&](uint64_t key) { pieces.erase(key); }};
    int exit_code = 0;
    auto session = openSession(sceneSource(scene), exit_code, {}, sinks);
    ASSERT_TRUE(session);
    std::string error;
    const auto manifest = loadManifests(dir, error);
    ASSERT_TRUE(manifest) << error;
    EXPECT_EQ(manifest->tiles.size(), manifest->total_tiles);
    std::size_t seen = 0, buildings = 0;
    for (const ManifestTile& t : manifest->tiles) {
      const std::vector<uint8_t> bytes = readAll(dir / t.file);
      EXPECT_EQ(bytes.size(), t.file_bytes);
      TileContent content;
      ASSERT_TRUE(decodeTileFile(bytes, content, error)) << t.file << ": " << error;
      EXPECT_EQ(content.tile, t.tile);
      TileContent expected{t.tile, {}};
      for (const TilePiece& p : content.pieces) {
        const auto it = pieces.find(tilePieceKey(t.tile, p.batch));
        ASSERT_NE(it, pieces.end()) << t.file << " batch " << p.batch;
        expected.pieces.push_back({p.batch, it->second});
        EXPECT_EQ(p.mesh.vertices.size(), it->second.vertices.size());
        EXPECT_EQ(p.mesh.facades.size(), it->second.facades.size());
        buildings += p.mesh.buildings.size();
        ++seen;
      }
      // The encoding writes every field of every vertex, building and facade frame
      // (tests/unit/city/tile_file.cpp checks each survives), so equal bytes are equal meshes.
      EXPECT_EQ(encodeTileFile(expected), bytes) << t.file;
    }
    EXPECT_EQ(seen, pieces.size());
    EXPECT_EQ(buildings, session->city.mesh.buildings.size());

    BaseContent base;
    ASSERT_TRUE(decodeBaseFile(readAll(dir / manifest->base_file), base, error)) << error;
    const LoadedCity& city = session->city;
    EXPECT_EQ(base.terrain.size(), city.terrain_chunks.size());
    EXPECT_EQ(base.ground.indices, city.ground.indices);
    ASSERT_EQ(base.ground.vertices.size(), city.ground.vertices.size());
    for (std::size_t i = 0; i < city.ground.vertices.size(); ++i)
      ASSERT_EQ(base.ground.vertices[i].position, city.ground.vertices[i].position);
    EXPECT_EQ(base.ground.draws.size(), city.ground.draws.size());
    ASSERT_EQ(base.trees.size(), city.trees.size());
    for (std::size_t i = 0; i < city.trees.size(); ++i) {
      EXPECT_EQ(base.trees[i].position, city.trees[i].position);
      EXPECT_EQ(base.trees[i].model, city.trees[i].model);
    }
    EXPECT_EQ(base.furniture.size(), city.furniture.size());
    for (std::size_t k = 0; k < kTreeModelCount; ++k)
      EXPECT_EQ(base.tree_models[k].indices, city.tree_models.indices[k]);
    ASSERT_EQ(base.lights.lights.size(), city.lights.lights.size());
    for (std::size_t i = 0; i < city.lights.lights.size(); ++i)
      EXPECT_EQ(base.lights.lights[i].position, city.lights.lights[i].position);
    EXPECT_EQ(base.lights.hours, city.lights.hours);
    std::printf("%s: %zu tiles, %zu pieces, %zu buildings, %zu trees, %zu lights\n", scene,
                manifest->tiles.size(), seen, buildings, base.trees.size(), base.lights.lights.size());

    // Same sources, same generator: nothing is written again.
    const auto stamp = fs::last_write_time(dir / "manifest.json");
    BakeCommand again;
    again.source = sceneSource(scene);
    again.out = dir.string();
    again.quiet = true;
    EXPECT_EQ(again.run(), 0);
    EXPECT_EQ(fs::last_write_time(dir / "manifest.json"), stamp);
    fs::remove_all(dir);
  }
}

FrameResult renderScene(const SourceArgs& source, uint32_t& validation, Diagnostics* warnings = nullptr,
                        TileLoaderStats* stats = nullptr) {
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  int exit_code = 0;
  const GpuCityOptions options{.flat_facades = false, .quiet = true};
  std::unique_ptr<BakedCity> baked;
  std::unique_ptr<Session> session;
  if (source.tiles.empty()) {
    session = loadCityOnGpu(*renderer, source, options, exit_code);
  } else if ((baked = loadBakedCityOnGpu(*renderer, source, options, exit_code))) {
    session = std::move(baked->session);
  }
  EXPECT_TRUE(session) << exit_code;
  if (!session) return {};
  const auto camera = baked ? resolveBakedCamera(source, *session, baked->manifest)
                            : resolveCamera(source, *session);
  EXPECT_TRUE(camera);
  if (!camera) return {};
  if (baked) {
    baked->loader->settle(camera->position);
    if (stats) *stats = baked->loader->stats();
  }
  FrameOptions frame;
  frame.width = 256;
  frame.height = 192;
  frame.night = 1;  // the lamps and shop lights of the base file shine
  frame.local_hour = 21;
  FrameResult result = renderer->render(*camera, frame);
  validation = renderer->validationMessageCount();
  if (warnings)
    for (const Diagnostic& d : session->diagnostics.all()) warnings->warn(d.kind, d.where, d.message);
  return result;
}

TEST(TileBake, ImageFromTilesEqualsTheDirectRender) {
  const fs::path dir = bake("lights.toml", "image");
  uint32_t direct_validation = 0, tiles_validation = 0;
  const FrameResult direct = renderScene(sceneSource("lights.toml"), direct_validation);
  SourceArgs tiles = sceneSource("lights.toml");
  tiles.tiles = dir.string();
  TileLoaderStats stats;
  const FrameResult from_tiles = renderScene(tiles, tiles_validation, nullptr, &stats);
  EXPECT_EQ(direct_validation, 0u);
  EXPECT_EQ(tiles_validation, 0u);
  EXPECT_EQ(stats.resident, stats.tiles);
  EXPECT_GT(stats.tiles, 1u);
  ASSERT_EQ(direct.rgba.size(), from_tiles.rgba.size());
  ASSERT_FALSE(direct.rgba.empty());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < direct.rgba.size(); ++i) differing += direct.rgba[i] != from_tiles.rgba[i];
  EXPECT_EQ(differing, 0u) << "of " << direct.rgba.size() << " bytes";
  EXPECT_GT(direct.covered_pixels, 0u);
  fs::remove_all(dir);
}

TEST(TileBake, DamagedFilesAreNamedAndTheRestRenders) {
  const fs::path dir = bake("roof_gallery.toml", "damaged");
  std::string error;
  const auto manifest = loadManifests(dir, error);
  ASSERT_TRUE(manifest) << error;
  ASSERT_GE(manifest->tiles.size(), 5u);
  const auto& t = manifest->tiles;
  auto truncated = readAll(dir / t[0].file);
  truncated.resize(truncated.size() / 2);
  writeAll(dir / t[0].file, truncated);
  auto magic = readAll(dir / t[1].file);
  magic[1] = 'X';
  writeAll(dir / t[1].file, magic);
  auto flipped = readAll(dir / t[2].file);
  flipped[flipped.size() - 5] ^= 0x40;
  writeAll(dir / t[2].file, flipped);
  auto version = readAll(dir / t[3].file);
  version[8] = 9;
  writeAll(dir / t[3].file, version);

  SourceArgs source = sceneSource("roof_gallery.toml");
  source.tiles = dir.string();
  Diagnostics warnings;
  TileLoaderStats stats;
  uint32_t validation = 0;
  const FrameResult frame = renderScene(source, validation, &warnings, &stats);
  EXPECT_EQ(validation, 0u);
  EXPECT_EQ(stats.failed, 4u);
  EXPECT_EQ(stats.resident, stats.tiles - 4);
  EXPECT_GT(frame.covered_pixels, 0u);
  const auto all = warnings.all();
  ASSERT_EQ(warnings.count("bad-tile"), 4u);
  const char* reasons[] = {"truncated", "bad magic", "checksum mismatch", "format version 9"};
  for (int i = 0; i < 4; ++i) {
    bool named = false;
    for (const Diagnostic& d : all)
      named |= d.where == (dir / t[i].file).string() && d.message.find(reasons[i]) != std::string::npos;
    EXPECT_TRUE(named) << t[i].file << " should be reported as " << reasons[i];
  }

  // polis render: exit 1 with --strict for bad tiles, 2 when the manifest is unusable.
  RenderArgs args;
  args.source = source;
  args.size = "64x48";
  args.out = (dir / "out.png").string();
  args.quiet = true;
  EXPECT_EQ(runRender(args), 0);
  args.strict = true;
  EXPECT_EQ(runRender(args), 1);
  writeAll(dir / "manifest.json", {'{', '"', 'x'});
  EXPECT_EQ(runRender(args), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polis

namespace polis {
namespace {

uint64_t buildingsLive(const Renderer& renderer) {
  for (const GpuMemoryReport::Kind& k : renderer.gpuMemory().kinds)
    if (k.name == "buildings") return k.live_bytes;
  return 0;
}

// The resident tiles are the nearest ones: none farther than a good tile left out.
void expectNearestWithinBudget(const TileLoader& loader, uint64_t budget, const char* where) {
  const TileLoaderStats& stats = loader.stats();
  EXPECT_LE(stats.resident_bytes, budget) << where;
  EXPECT_GT(stats.resident, 0u) << where;
  EXPECT_LT(stats.resident, stats.tiles) << where;
  double farthest_resident = 0, nearest_absent = std::numeric_limits<double>::max();
  for (const TileStatus& t : loader.status()) {
    if (t.resident) farthest_resident = std::max(farthest_resident, t.distance_m);
    else if (!t.failed) nearest_absent = std::min(nearest_absent, t.distance_m);
  }
  EXPECT_LE(farthest_resident, nearest_absent) << where;
}

// The budget counts what the renderer allocated for each tile (not the manifest's estimate),
// keeps the nearest tiles as the camera moves, and the files are read ahead on the loader's
// thread while frames go on.
TEST(TileBake, BudgetKeepsTheNearestTilesWithinTheDeviceBytes) {
  const fs::path dir = bake("roof_gallery.toml", "budget");
  std::string error;
  const auto manifest = loadManifests(dir, error);
  ASSERT_TRUE(manifest) << error;
  ASSERT_GE(manifest->tiles.size(), 6u);
  const glm::vec3 lo = manifest->bounds_min, hi = manifest->bounds_max;
  const glm::dvec3 west(lo.x - 10, (lo.y + hi.y) / 2, 40), east(hi.x + 10, (lo.y + hi.y) / 2, 40);
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  Diagnostics diagnostics;

  beginBuildings(*renderer);
  const uint64_t empty = buildingsLive(*renderer);
  uint64_t all_bytes = 0;
  {
    TileLoader loader(*renderer, dir, *manifest, {}, diagnostics);
    loader.settle(west);
    EXPECT_EQ(loader.stats().resident, loader.stats().tiles);
    all_bytes = loader.stats().resident_bytes;
    EXPECT_EQ(all_bytes, buildingsLive(*renderer) - empty);
    // Per-piece buffers and culling data come on top of the manifest's vertices and walls.
    EXPECT_GT(all_bytes, loader.stats().resident_manifest_bytes);
  }

  beginBuildings(*renderer);
  TileLoaderOptions half;
  half.budget_bytes = all_bytes / 2;
  TileLoader loader(*renderer, dir, *manifest, half, diagnostics);
  loader.settle(west);
  expectNearestWithinBudget(loader, half.budget_bytes, "west");
  loader.settle(east);
  expectNearestWithinBudget(loader, half.budget_bytes, "east");
  EXPECT_GT(loader.stats().unloaded, 0u);

  beginBuildings(*renderer);
  TileLoaderOptions frames;
  frames.upload_bytes_per_frame = 1;  // one tile per frame
  TileLoader streaming(*renderer, dir, *manifest, frames, diagnostics);
  int updates = 0;
  for (; updates < 5000 && streaming.stats().resident < streaming.stats().tiles; ++updates) {
    streaming.update(west);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(streaming.stats().resident, streaming.stats().tiles);
  EXPECT_GT(streaming.stats().read_ahead, 0u);
  EXPECT_GE(updates, static_cast<int>(streaming.stats().tiles));
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
  fs::remove_all(dir);
}

// A device with too little memory for the whole city (DeviceOptions::memory_limit_bytes): the
// loader keeps the nearest tiles that fit, says so once, and the frame draws them; nothing
// aborts and no validation message comes.
TEST(TileBake, TooLittleDeviceMemoryKeepsTheNearestTilesThatFit) {
  const fs::path dir = bake("roof_gallery.toml", "small_device");
  std::string error;
  const auto manifest = loadManifests(dir, error);
  ASSERT_TRUE(manifest) << error;
  DeviceOptions device{.validate = true, .gpu_name = {}};
  device.memory_limit_bytes = 64ull << 20;
  auto renderer = Renderer::create(device);
  Diagnostics diagnostics;
  Camera camera;
  camera.pitch_deg = -60;
  FrameOptions frame_options;
  frame_options.width = 96;
  frame_options.height = 64;
  renderer->render(camera, frame_options);  // the frame's own resources, as a window's first frame
  beginBuildings(*renderer);
  TileLoaderOptions options;
  options.repeat = 400;  // copies of the city: far more than 64 MiB of tiles
  TileLoader loader(*renderer, dir, *manifest, options, diagnostics);
  const glm::vec3 lo = manifest->bounds_min, hi = manifest->bounds_max;
  const glm::dvec3 eye((lo.x + hi.x) / 2, (lo.y + hi.y) / 2, 60);
  loader.settle(eye);
  const TileLoaderStats& stats = loader.stats();
  std::printf("small device: %zu of %zu tiles resident, %zu out-of-memory loads, budget %llu MiB\n",
              stats.resident, stats.tiles, stats.out_of_memory,
              static_cast<unsigned long long>(stats.budget_bytes >> 20));
  EXPECT_GT(stats.out_of_memory, 0u);
  EXPECT_GT(stats.resident, 0u);
  EXPECT_LT(stats.resident, stats.tiles);
  expectNearestWithinBudget(loader, stats.budget_bytes, "small device");
  EXPECT_EQ(diagnostics.count("gpu-memory"), 1u);
  camera.position = eye;
  EXPECT_GT(renderer->render(camera, frame_options).covered_pixels, 0u);
  // Moving on: farther tiles give way to the nearer ones, within what the device has.
  loader.settle(eye + glm::dvec3(hi.x - lo.x, 0, 0) * 3.0);
  expectNearestWithinBudget(loader, stats.budget_bytes, "moved");
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace polis
