#include "scene/gpu_city.hpp"
#include "scene/city_inputs.hpp"

#include <chrono>
#include <cstdio>

#include "scene/facade_shader.hpp"

namespace polis {

std::unique_ptr<Session> loadCityOnGpu(Renderer& renderer, const SourceArgs& source,
                                       const GpuCityOptions& options, int& exit_code,
                                       UploadTimes* upload) {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  };
  UploadTimes times;
  beginBuildings(renderer);
  // Tiles from the parser thread by default (--tile-size); whole-file pieces with 0.
  const CityTileSinks tiles{
      [&](uint64_t key, const CityMesh& mesh) { setCityPiece(renderer, key, mesh); },
      [&](uint64_t key) { removeBuildingsPiece(renderer, key); }};
  auto session = openSession(
      source, exit_code,
      [&](const CityMesh& mesh, const CityMeshRange& range) { appendCity(renderer, mesh, range); },
      tiles);
  if (!session) return nullptr;
  // What is still in flight once generation is done: the upload the stream did not hide.
  const auto upload_start = Clock::now();
  if (options.time_uploads) renderer.finishUploads();
  times.buildings_s = seconds(upload_start);
  if (!options.quiet)
    std::fprintf(stderr, "%s%s", importSummary(session->city.import, session->diagnostics).c_str(),
                 generationSummary(session->city).c_str());

  setCityGround(renderer, session->city.terrain_chunks, &session->city.ground);
  if (!options.flat_facades)
    useFacadeGrammars(renderer, {}, session->scene.file.parent_path(), session->diagnostics,
                      options.quiet);
  uploadInstances(renderer, session->city);
  if (options.time_uploads) {
    const auto ground_start = Clock::now();
    renderer.finishUploads();
    times.ground_s = seconds(ground_start);
  }
  if (upload) *upload = times;
  return session;
}

}  // namespace polis
