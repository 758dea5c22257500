#pragma once
// The benchmark flight (issue-level "benchmark suite"): a camera path flown once per mode in
// the same run, per-pass GPU timestamps and CPU frame times per frame, a JSON report and a PNG
// plot. Modes: as rendered; without the depth prepass; without GPU culling; brute-force lights
// (on request); and the
// fill-limit reference (the depth prepass plus one trivial full-screen shade), so every figure
// also reads as a ratio to what the device does at best.
#include <utility>

#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/fly/camera_path.hpp"
#include "scene/session.hpp"

namespace polis {

// A path through the scene's named views in their file order, `frames` poses in all, eased
// per leg (position, heading the short way round, pitch and field of view).
CameraPath pathThroughViews(const Session& session, const std::string& scene, int frames);

int runFlightBench(const BenchArgs& args, Renderer& renderer, const Session& session,
                   nlohmann::json report, std::pair<uint32_t, uint32_t> size);

}  // namespace polis
