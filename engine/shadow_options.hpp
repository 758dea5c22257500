#pragma once
// Options of the cascaded sun shadow maps (FrameOptions::shadows); no Vulkan here.
#include <cstdint>
#include <string_view>

namespace polis {

inline constexpr uint32_t kMaxShadowCascades = 4;  // shaders/shared/shadow_data.h holds 4

struct ShadowOptions {
  // false: no shadow passes, every module's sun term unshadowed. Also skipped (and so free)
  // while the sun is below the horizon or the frame is fully night.
  bool enabled = true;
  // Texels per side of each cascade's layer, [64, 8192]; 0: matched to the image, the power of
  // two at or above its larger side, at most 2048 (1280x720: 2048; a 384x288 test image: 512),
  // so shadow texels stay about as fine as the pixels they land on.
  uint32_t map_size = 0;
  uint32_t cascades = 4;  // [1, kMaxShadowCascades]
  // View distance (m along the view axis) up to which surfaces are shadowed, at least 3x the
  // camera's height (aerial views); the last cascade fades out over its final blend band.
  float distance_m = 500;
  // Practical split scheme (Zhang et al. 2006): 0 uniform .. 1 logarithmic split distances.
  float split_lambda = 0.75f;
};

// The map size a frame of width x height uses (map_size resolved and clamped).
uint32_t shadowMapSize(const ShadowOptions& options, uint32_t width, uint32_t height);

// "on" / "off"; false for anything else.
bool parseShadowSwitch(std::string_view text, bool& enabled);

}  // namespace polis
