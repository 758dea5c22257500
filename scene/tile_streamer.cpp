#include "scene/tile_streamer.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <glm/common.hpp>
#include <limits>
#include <mutex>
#include <thread>

#include "city/height_estimator.hpp"

namespace polis {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// What the parser thread hands over after each decoded block.
struct Message {
  std::vector<TileBatch> tiles;
  std::vector<HeightSample> samples;  // tagged heights among the block's buildings
  std::vector<double> heights_m;
  LocalBounds node_bounds;
  bool finished = false;  // the import returned (or threw)
};

class MessageQueue {
 public:
  void push(Message message) {
    {
      std::lock_guard lock(m_mutex);
      m_messages.push_back(std::move(message));
    }
    m_ready.notify_one();
  }
  Message pop() {
    std::unique_lock lock(m_mutex);
    m_ready.wait(lock, [&] { return !m_messages.empty(); });
    Message message = std::move(m_messages.front());
    m_messages.pop_front();
    return message;
  }

 private:
  std::mutex m_mutex;
  std::condition_variable m_ready;
  std::deque<Message> m_messages;
};

// Both threads write it; its order is the order things happened in.
class EventLog {
 public:
  explicit EventLog(Clock::time_point start) : m_start(start) {}
  void add(TileStreamEvent::Kind kind, uint64_t key = 0) {
    std::lock_guard lock(m_mutex);
    m_events.push_back({kind, key, secondsSince(m_start)});
  }
  std::vector<TileStreamEvent> take() {
    std::lock_guard lock(m_mutex);
    return std::move(m_events);
  }

 private:
  Clock::time_point m_start;
  std::mutex m_mutex;
  std::vector<TileStreamEvent> m_events;
};

double firstAt(const std::vector<TileStreamEvent>& events, TileStreamEvent::Kind kind) {
  for (const TileStreamEvent& e : events)
    if (e.kind == kind) return e.at_s;
  return -1;
}

// Provisional terrain reaches this far beyond the first tiles' buildings. Not the node bounds:
// extracts carry nodes of far-away relations (Monaco's reach tens of km, 5 s of DEM work).
constexpr double kProvisionalTerrainMarginM = 1000;

// Terrain for provisional bases before the city's extent is known, around the first tiles;
// buildings beyond it see its edge continued until the fix-up. Its warnings are dropped: the
// final terrain repeats them.
struct ProvisionalTerrain {
  std::unique_ptr<DemMosaic> dem;
  std::unique_ptr<Terrain> terrain;

  void build(const CityOptions& options, GeoPoint origin, const std::vector<TileBatch>& tiles,
             const LocalBounds& node_bounds) {
    if (options.dem_files.empty()) return;  // flat: bases are 0
    LocalBounds around{glm::dvec2(std::numeric_limits<double>::max()),
                       glm::dvec2(-std::numeric_limits<double>::max())};
    for (const TileBatch& t : tiles)
      for (const BuildingRecord& r : t.records)
        for (const Polygon& p : r.polygons)
          for (const glm::dvec2& q : p.outer) {
            around.min = glm::min(around.min, q);
            around.max = glm::max(around.max, q);
          }
    if (!around.valid()) return;
    around = around.expanded(kProvisionalTerrainMarginM);
    if (node_bounds.valid())
      around = {glm::max(around.min, node_bounds.min), glm::min(around.max, node_bounds.max)};
    if (!around.valid()) return;
    Diagnostics scratch;
    TerrainOptions terrain_options;
    const double chunk = terrain_options.chunk_size_m;
    const LocalBounds extent{glm::floor(around.min / chunk) * chunk,
                             glm::ceil(around.max / chunk) * chunk};
    DemLoadOptions dem_options;
    dem_options.area = extent;
    dem = std::make_unique<DemMosaic>(loadDemMosaic(options.dem_files, origin, scratch, dem_options));
    terrain = std::make_unique<Terrain>(*dem, extent, scratch, terrain_options);
  }
};

}  // namespace

LoadedCity loadCityTiled(const std::filesystem::path& osm, std::optional<GeoPoint> origin,
                         Diagnostics& diagnostics, const CityOptions& options) {
  LoadedCity city;
  const auto load_start = Clock::now();
  EventLog log(load_start);
  MessageQueue queue;
  std::optional<OsmImportResult> result;
  std::exception_ptr failure;
  GeoPoint stream_origin{};

  std::thread parser([&] {
    TileBucketer bucketer(options.tile_size_m, options.tile_flush_buildings);
    OsmImportOptions import_options;
    import_options.origin = origin;
    import_options.on_buildings = [&](const OsmBuildingBatch& batch) {
      Message message;
      message.node_bounds = batch.node_bounds;
      stream_origin = batch.origin;  // read by the consumer only after a push (queue mutex)
      for (const BuildingRecord& r : batch.records) {
        if (const auto h = taggedTotalHeight(r)) {
          message.samples.push_back(heightSample(r));
          message.heights_m.push_back(*h);
        }
      }
      bucketer.add(batch.records, message.tiles);
      if (batch.last) {
        log.add(TileStreamEvent::Kind::WaySectionEnded);
        bucketer.flushAll(message.tiles);
      }
      for (const TileBatch& t : message.tiles)
        log.add(TileStreamEvent::Kind::TileHandedOver, tilePieceKey(t.tile, t.batch));
      queue.push(std::move(message));
    };
    try {
      result = importOsm(osm, import_options, diagnostics);
    } catch (...) {
      failure = std::current_exception();
    }
    log.add(TileStreamEvent::Kind::ParseFinished);
    Message done;
    done.finished = true;
    queue.push(std::move(done));
  });

  TiledCity tiled({options.tile_size_m, options.infer_roofs, osm.filename().string(), options.tile_filter});
  ProvisionalTerrain provisional;
  bool terrain_built = false;
  for (Message message = queue.pop(); !message.finished; message = queue.pop()) {
    tiled.learnHeights(message.samples, message.heights_m);
    if (!terrain_built && !message.tiles.empty()) {
      provisional.build(options, stream_origin, message.tiles, message.node_bounds);
      terrain_built = true;
    }
    for (TileBatch& batch : message.tiles) {
      const uint64_t key = tilePieceKey(batch.tile, batch.batch);
      const bool made = tiled.makes(batch.tile);
      const CityMesh& piece = tiled.generate(std::move(batch), provisional.terrain.get());
      if (!made) continue;
      options.on_tile_piece(key, piece);
      log.add(TileStreamEvent::Kind::TileUploaded, key);
    }
  }
  parser.join();
  if (failure) std::rethrow_exception(failure);
  city.import = std::move(*result);
  city.memory.push_back(sampleRss("parse and provisional tiles"));
  provisional.terrain.reset();
  provisional.dem.reset();

  const std::size_t batches = tiled.batchesGenerated();
  runCityStages(city, options, diagnostics, [&](LoadedCity& c) {
    // The final records against what was streamed: tiles whose records or bases changed are
    // generated again and replace their pieces.
    const std::vector<double> bases = buildingBaseHeights(c.import.buildings, c.terrain.get());
    const TiledCity::PieceRemover remove =
        options.on_tile_removed ? options.on_tile_removed : [](uint64_t) {};
    c.streaming.fixup = tiled.finish(c.import.buildings, bases, options.on_tile_piece, remove);
    if (options.tile_filter.make_tile) c.streaming.skipped = tiled.skippedTiles();
    c.mesh = tiled.takeMesh(c.stats, diagnostics);
    log.add(TileStreamEvent::Kind::TilesFixed);
  });

  StreamTimings& s = city.streaming;
  s.tiled = true;
  s.tile_size_m = options.tile_size_m;
  s.batches = batches;
  s.events = log.take();
  s.first_tile_handed_s = firstAt(s.events, TileStreamEvent::Kind::TileHandedOver);
  s.first_tile_uploaded_s = firstAt(s.events, TileStreamEvent::Kind::TileUploaded);
  s.parse_finished_s = firstAt(s.events, TileStreamEvent::Kind::ParseFinished);
  s.all_done_s = secondsSince(load_start);
  return city;
}

std::string streamingSummary(const StreamTimings& s) {
  if (!s.tiled) return {};
  char line[512];
  std::snprintf(line, sizeof line,
                "tiles: %.0f m, %zu pieces while parsing; first tile drawable at %.3f s (handed "
                "over %.3f s), parse finished %.3f s; fix-up regenerated %zu of %zu tiles "
                "(%zu emptied), all final at %.3f s\n",
                s.tile_size_m, s.batches, s.first_tile_uploaded_s, s.first_tile_handed_s,
                s.parse_finished_s, s.fixup.regenerated, s.fixup.tiles, s.fixup.removed,
                s.all_done_s);
  return line;
}

}  // namespace polis
