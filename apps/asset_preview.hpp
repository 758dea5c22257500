#pragma once
// A CPU contact sheet of facade detail assets, to look at them without the engine: each asset
// at its nominal cell size in metres, set in a patch of wall, seen from the front left and a
// little above, flat-shaded by material with back faces culled (so a wrongly wound triangle
// shows as a hole), its name in the corner of its tile.
#include <cstdint>
#include <vector>

#include "importers/facade_assets.hpp"

namespace polis {

struct PreviewImage {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // top row first
};

// tile_px square tiles, five to a row, in library order.
PreviewImage renderAssetPreview(const FacadeAssetLibrary& library, uint32_t tile_px = 360);

}  // namespace polis
