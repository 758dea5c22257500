#pragma once
// The city of a source loaded onto a renderer the way polis render does it, so every command
// that draws (render, fly) shows the same city: the device exists first, buildings stream
// into it while they are generated (tiles by default), then come the ground, the facade
// grammars and the instanced models (trees, furniture).
#include <memory>

#include "scene/source.hpp"
#include "scene/session.hpp"
#include "scene/stage_report.hpp"
#include "engine/renderer.hpp"

namespace polis {

struct GpuCityOptions {
  bool flat_facades = false;  // walls in their colour, no grammar shader
  bool quiet = false;         // no import summary, no grammar notices
  // Host waits after the buildings and after the ground so `upload` can time what the stream
  // did not hide (--timings); frames never need them.
  bool time_uploads = false;
};

// Loads `source` into `renderer` (which should be fresh: beginCity() drops what it drew).
// On failure prints the reason and returns nullptr with exit_code set (commands.hpp codes).
// `upload`, when given, receives the upload times (zero unless options.time_uploads).
std::unique_ptr<Session> loadCityOnGpu(Renderer& renderer, const SourceArgs& source,
                                       const GpuCityOptions& options, int& exit_code,
                                       UploadTimes* upload = nullptr);

}  // namespace polis
