#pragma once
// The import benchmark's figures (issue §10) for `polis render --timings`, --timings-json and
// `polis bench`: seconds per stage, tile streaming timestamps, host memory at stage ends,
// triangles and instances by kind, device memory by kind.
#include <string>

#include <nlohmann/json.hpp>

#include "scene/city_loader.hpp"
#include "engine/renderer.hpp"

namespace polis {

struct UploadTimes {
  double buildings_s = 0;  // streamed loads: what was left after generation
  double ground_s = 0;     // terrain, ground layers, instances
};

nlohmann::json stageReportJson(const LoadedCity& city, const GpuMemoryReport& gpu,
                               const UploadTimes& upload);
// A few lines for stderr.
std::string stageReportText(const LoadedCity& city, const GpuMemoryReport& gpu,
                            const UploadTimes& upload);

}  // namespace polis
