#include "scene/tile_manifest.hpp"
#include "support/atomic_file.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace polis {

namespace fs = std::filesystem;
using nlohmann::json;

SourceStamp stampSource(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  uint64_t hash = 0xcbf29ce484222325ull;
  std::vector<char> buffer(1 << 20);
  uint64_t bytes = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    for (std::size_t i = 0; i < n; ++i)
      hash = (hash ^ static_cast<uint8_t>(buffer[i])) * 0x100000001b3ull;
    bytes += n;
  }
  SourceStamp stamp;
  stamp.path = fs::absolute(file).lexically_normal().string();
  stamp.bytes = bytes;
  stamp.mtime_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       fs::last_write_time(file).time_since_epoch())
                       .count();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  stamp.hash = hex;
  return stamp;
}

std::string manifestFileName(uint32_t shard, uint32_t shard_count) {
  if (shard_count <= 1) return "manifest.json";
  return "manifest-" + std::to_string(shard) + "-of-" + std::to_string(shard_count) + ".json";
}

uint32_t shardOfTile(glm::ivec2 tile, uint32_t shard_count) {
  // splitmix64 of the packed index: stable across machines and builds.
  uint64_t z = (static_cast<uint64_t>(static_cast<uint32_t>(tile.x)) << 32) |
               static_cast<uint32_t>(tile.y);
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return shard_count <= 1 ? 0 : static_cast<uint32_t>(z % shard_count);
}

namespace {

json vec3Json(glm::vec3 v) { return json::array({v.x, v.y, v.z}); }
glm::vec3 vec3From(const json& j) { return {j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>()}; }

}  // namespace

bool writeManifest(const fs::path& file, const TileManifest& m, std::string& error) {
  json j;
  j["generator"] = m.generator;
  j["format_version"] = m.format_version;
  for (const SourceStamp& s : m.sources)
    j["sources"].push_back({{"path", s.path}, {"bytes", s.bytes}, {"mtime_ns", s.mtime_ns}, {"fnv1a64", s.hash}});
  j["scene"] = m.scene;
  j["origin"] = {{"lat", m.origin_lat_deg}, {"lon", m.origin_lon_deg}};
  j["tile_size_m"] = m.tile_size_m;
  j["options"] = {{"infer_roofs", m.infer_roofs}, {"buildings_only", m.buildings_only}};
  j["shard"] = m.shard;
  j["shard_count"] = m.shard_count;
  j["base"] = {{"file", m.base_file}, {"bytes", m.base_bytes}};
  j["bounds"] = {{"min", vec3Json(m.bounds_min)}, {"max", vec3Json(m.bounds_max)}};
  j["total_tiles"] = m.total_tiles;
  j["tiles"] = json::array();
  for (const ManifestTile& t : m.tiles)
    j["tiles"].push_back({{"tile", {t.tile.x, t.tile.y}}, {"file", t.file}, {"file_bytes", t.file_bytes},
                          {"gpu_bytes", t.gpu_bytes}, {"pieces", t.pieces}, {"buildings", t.buildings},
                          {"vertices", t.vertices}, {"indices", t.indices}, {"facades", t.facades},
                          {"bounds", {{"min", vec3Json(t.bounds_min)}, {"max", vec3Json(t.bounds_max)}}}});
  // A bake killed half-way never leaves a half manifest.
  error = writeFileAtomically(file, j.dump(1) + "\n");
  return error.empty();
}

std::optional<TileManifest> readManifest(const fs::path& file, std::string& error) {
  std::ifstream in(file);
  if (!in) {
    error = file.string() + ": cannot read";
    return std::nullopt;
  }
  try {
    const json j = json::parse(in);
    TileManifest m;
    m.generator = j.at("generator").get<std::string>();
    m.format_version = j.at("format_version").get<uint32_t>();
    for (const json& s : j.value("sources", json::array()))
      m.sources.push_back({s.at("path").get<std::string>(), s.at("bytes").get<uint64_t>(),
                           s.at("mtime_ns").get<int64_t>(), s.at("fnv1a64").get<std::string>()});
    m.scene = j.at("scene").get<std::string>();
    m.origin_lat_deg = j.at("origin").at("lat").get<double>();
    m.origin_lon_deg = j.at("origin").at("lon").get<double>();
    m.tile_size_m = j.at("tile_size_m").get<double>();
    m.infer_roofs = j.at("options").at("infer_roofs").get<bool>();
    m.buildings_only = j.at("options").at("buildings_only").get<bool>();
    m.shard = j.at("shard").get<uint32_t>();
    m.shard_count = j.at("shard_count").get<uint32_t>();
    m.base_file = j.at("base").at("file").get<std::string>();
    m.base_bytes = j.at("base").at("bytes").get<uint64_t>();
    m.bounds_min = vec3From(j.at("bounds").at("min"));
    m.bounds_max = vec3From(j.at("bounds").at("max"));
    m.total_tiles = j.at("total_tiles").get<std::size_t>();
    for (const json& t : j.at("tiles")) {
      ManifestTile e;
      e.tile = {t.at("tile").at(0).get<int>(), t.at("tile").at(1).get<int>()};
      e.file = t.at("file").get<std::string>();
      e.file_bytes = t.at("file_bytes").get<uint64_t>();
      e.gpu_bytes = t.at("gpu_bytes").get<uint64_t>();
      e.pieces = t.at("pieces").get<uint32_t>();
      e.buildings = t.at("buildings").get<uint32_t>();
      e.vertices = t.at("vertices").get<uint32_t>();
      e.indices = t.at("indices").get<uint32_t>();
      e.facades = t.at("facades").get<uint32_t>();
      e.bounds_min = vec3From(t.at("bounds").at("min"));
      e.bounds_max = vec3From(t.at("bounds").at("max"));
      // A path leaving the directory would let a manifest read any file.
      if (e.file.empty() || fs::path(e.file).is_absolute() || e.file.find("..") != std::string::npos)
        throw std::runtime_error("tile file '" + e.file + "' is not inside the directory");
      m.tiles.push_back(std::move(e));
    }
    if (m.shard_count == 0 || m.shard >= m.shard_count || !(m.tile_size_m > 0))
      throw std::runtime_error("shard " + std::to_string(m.shard) + " of " +
                               std::to_string(m.shard_count) + ", tile size " +
                               std::to_string(m.tile_size_m));
    return m;
  } catch (const std::exception& e) {
    error = file.string() + ": " + e.what();
    return std::nullopt;
  }
}

std::optional<TileManifest> loadManifests(const fs::path& dir, std::string& error,
                                          std::vector<uint32_t>* missing) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("manifest", 0) == 0 && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  if (ec) {
    error = dir.string() + ": " + ec.message();
    return std::nullopt;
  }
  if (files.empty()) {
    error = dir.string() + ": no manifest*.json (bake it with polis bake --out " + dir.string() + ")";
    return std::nullopt;
  }
  std::sort(files.begin(), files.end());
  std::optional<TileManifest> all;
  std::vector<bool> seen;
  for (const fs::path& file : files) {
    auto m = readManifest(file, error);
    if (!m) return std::nullopt;
    if (!all) {
      all = *m;
      all->tiles.clear();
      all->base_file.clear();
      seen.assign(m->shard_count, false);
    } else if (m->generator != all->generator || m->format_version != all->format_version ||
               m->origin_lat_deg != all->origin_lat_deg || m->origin_lon_deg != all->origin_lon_deg ||
               m->tile_size_m != all->tile_size_m || m->shard_count != all->shard_count) {
      error = file.string() + ": does not match " + files.front().filename().string() +
              " (generator, format, origin, tile size or shard count differ; rebake)";
      return std::nullopt;
    }
    if (seen[m->shard]) {
      error = file.string() + ": shard " + std::to_string(m->shard) + " given twice";
      return std::nullopt;
    }
    seen[m->shard] = true;
    if (!m->base_file.empty()) all->base_file = m->base_file, all->base_bytes = m->base_bytes;
    all->tiles.insert(all->tiles.end(), m->tiles.begin(), m->tiles.end());
  }
  if (missing)
    for (uint32_t s = 0; s < seen.size(); ++s)
      if (!seen[s]) missing->push_back(s);
  all->shard = 0;
  all->shard_count = 1;
  return all;
}

}  // namespace polis
