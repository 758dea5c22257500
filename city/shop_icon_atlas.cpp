#include "city/shop_icon_atlas.hpp"

#include <algorithm>
#include <cmath>

#include "city/shop_icon_shapes.hpp"

namespace polis {

glm::vec4 IconAtlas::uvRect(grammar::ShopIcon icon) const {
  const auto i = static_cast<uint32_t>(icon);
  const float column = static_cast<float>(i % columns), row = static_cast<float>(i / columns);
  return {column / columns, row / rows, (column + 1) / columns, (row + 1) / rows};
}

IconAtlas makeShopIconAtlas(uint32_t cell_px) {
  IconAtlas atlas;
  atlas.cell_px = std::clamp(cell_px, 16u, 1024u);
  atlas.width = atlas.columns * atlas.cell_px;
  atlas.height = atlas.rows * atlas.cell_px;
  atlas.rgba.assign(static_cast<std::size_t>(atlas.width) * atlas.height * 4, 255);
  for (std::size_t i = 3; i < atlas.rgba.size(); i += 4) atlas.rgba[i] = 0;

  const float cell = static_cast<float>(atlas.cell_px);
  // Pixels whose centre lies in the margin stay transparent whatever a shape does.
  const float inner_lo = kShopIconMargin, inner_hi = 1 - kShopIconMargin;
  for (uint32_t icon = 0; icon < grammar::kShopIconCount; ++icon) {
    const uint32_t x0 = (icon % atlas.columns) * atlas.cell_px;
    const uint32_t y0 = (icon / atlas.columns) * atlas.cell_px;
    for (uint32_t y = 0; y < atlas.cell_px; ++y)
      for (uint32_t x = 0; x < atlas.cell_px; ++x) {
        const glm::vec2 p((x + 0.5f) / cell, (y + 0.5f) / cell);
        if (p.x < inner_lo || p.x > inner_hi || p.y < inner_lo || p.y > inner_hi) continue;
        const float d = shopIconDistance(static_cast<grammar::ShopIcon>(icon), p);
        // Coverage of a pixel by an edge at signed distance d: linear over one pixel width,
        // exact for straight edges and close for curves much larger than a pixel.
        const float coverage = std::clamp(0.5f - d * cell, 0.0f, 1.0f);
        const std::size_t at = ((static_cast<std::size_t>(y0) + y) * atlas.width + x0 + x) * 4;
        atlas.rgba[at + 3] = static_cast<uint8_t>(std::lround(coverage * 255));
      }
  }
  return atlas;
}

}  // namespace polis
