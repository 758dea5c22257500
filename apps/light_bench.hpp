#pragma once
// polis bench --light-sweep: frame time against the number of local lights (0, 1k, 10k, 50k)
// at night, clustered Forward+ and brute force in the same run, the cluster build timed apart.
// The city's lights nearest the camera come first; synthetic ones around the view make up any
// shortfall (scene/city_lights.hpp).
#include <cstdint>

#include <nlohmann/json.hpp>

#include "scene/city_loader.hpp"
#include "engine/renderer.hpp"

namespace polis {

struct LightSweepOptions {
  FrameOptions frame;  // size, night, hour; lights and clusters are set per run
  int frames = 10;
  int brute_frames = 2;            // brute force is slow on CPU drivers: fewer frames
  uint32_t brute_max_lights = 10000;
};

// Leaves the renderer with the city's own lights again.
nlohmann::json runLightSweep(Renderer& renderer, const LoadedCity& city, const Camera& camera,
                             const LightSweepOptions& options);

}  // namespace polis
