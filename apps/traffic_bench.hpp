#pragma once
// polis bench --traffic: SUMO's stepping at three demand levels on the scene's network
// (vehicles in the network, step time, readback of every vehicle, vehicle updates per second),
// libsumo against libtraci at the middle level, and the frame with that traffic drawn against
// the same frame without it, by day and at night with every vehicle's lights.
#include <nlohmann/json.hpp>

#include "engine/renderer.hpp"
#include "scene/session.hpp"

namespace polis {

struct TrafficBenchOptions {
  FrameOptions frame;  // size; night is set per run
  int frames = 5;
  unsigned seed = 42;
};

nlohmann::json runTrafficBench(Renderer& renderer, Session& session, const Camera& camera,
                               const TrafficBenchOptions& options);

}  // namespace polis
