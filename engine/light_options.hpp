#pragma once
// Options and results of the clustered Forward+ lights (FrameOptions / FrameResult fields).
#include <cstdint>
#include <string_view>
#include <vector>

namespace polis {

enum class LightMode : uint8_t {
  Clustered,  // each pixel reads its cluster's light list, built by a compute pass per frame
  Brute,      // each pixel loops over every light: the comparison for the clustered mode
  Off,        // no local lights at all
};
// "clustered", "brute", "off"; false for anything else.
bool parseLightMode(std::string_view text, LightMode& mode);
std::string_view lightModeName(LightMode mode);

// The view frustum split into tiles_x * tiles_y screen tiles times `slices` depth slices,
// exponential in distance from the near plane to far_m (the last slice reaches to infinity).
struct ClusterGrid {
  uint32_t tiles_x = 16;
  uint32_t tiles_y = 9;
  uint32_t slices = 24;
  // Lights a cluster lists; more are counted but not shaded (ClusterReadback::overflowed).
  uint32_t max_lights_per_cluster = 256;
  float far_m = 4000;  // where the last slice begins; beyond it the city is lost in haze
};

// FrameOptions::read_clusters: the cluster lists as the build pass left them.
struct ClusterReadback {
  ClusterGrid grid;
  std::vector<uint32_t> counts;   // per cluster (index (slice * tiles_y + y) * tiles_x + x),
                                  // lights touching it, possibly over the capacity
  std::vector<uint32_t> indices;  // clusters * max_lights_per_cluster light indices
  uint32_t overflowed = 0;        // clusters with more lights than they could list
};

}  // namespace polis
