#pragma once
// The shop sign icon atlas the engine samples on Sign terminals (kTerminalFlagSign): one white
// pictogram per grammar::ShopIcon, drawn at start-up from vector shapes (city/shop_icon_shapes).
//
// Layout: kShopIconAtlasColumns x kShopIconAtlasRows square cells of cell_px pixels, icon i
// (the ShopIcon value) at column i % columns, row i / columns, row 0 at the top. With v = 0 at
// the image's first (top) row, as Vulkan samples it, icon i covers
//   u in [column / columns, (column + 1) / columns], v in [row / rows, (row + 1) / rows]
// (uvRect). Pixels are RGBA8 with straight alpha: alpha is the shape's coverage (anti-aliased
// over one pixel) and RGB is white everywhere, also where alpha is 0, so filtering and mip
// maps never darken edges. The outer kShopIconMargin of every cell is fully transparent, so
// bilinear filtering and the first mip levels never bleed one icon into the next.
#include <cstdint>
#include <glm/vec4.hpp>
#include <vector>

#include "grammar/shop_kinds.hpp"

namespace polis {

inline constexpr uint32_t kShopIconAtlasColumns = 8;
inline constexpr uint32_t kShopIconAtlasRows = 3;
static_assert(kShopIconAtlasColumns * kShopIconAtlasRows >= grammar::kShopIconCount);
// Share of the cell side left transparent on each edge.
inline constexpr float kShopIconMargin = 1.0f / 16.0f;

struct IconAtlas {
  uint32_t width = 0;   // pixels: columns * cell_px
  uint32_t height = 0;  // pixels: rows * cell_px
  uint32_t cell_px = 0;
  uint32_t columns = kShopIconAtlasColumns;
  uint32_t rows = kShopIconAtlasRows;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes, top row first
  // (u0, v0, u1, v1) of the icon's cell, v = 0 at the top row.
  glm::vec4 uvRect(grammar::ShopIcon icon) const;
};

// cell_px is clamped to [16, 1024]; 64 gives a 512 x 192 atlas (384 KiB).
IconAtlas makeShopIconAtlas(uint32_t cell_px = 64);

}  // namespace polis
