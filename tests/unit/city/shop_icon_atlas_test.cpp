// The shop sign icon atlas: layout, one visible, distinct, anti-aliased icon per cell with a
// transparent border.
#include "city/shop_icon_atlas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace polis {
namespace {

uint8_t alphaAt(const IconAtlas& atlas, uint32_t icon, uint32_t x, uint32_t y) {
  const uint32_t px = (icon % atlas.columns) * atlas.cell_px + x;
  const uint32_t py = (icon / atlas.columns) * atlas.cell_px + y;
  return atlas.rgba[(static_cast<std::size_t>(py) * atlas.width + px) * 4 + 3];
}

TEST(ShopIconAtlas, LayoutAndUvRects) {
  const IconAtlas atlas = makeShopIconAtlas(64);
  EXPECT_EQ(atlas.cell_px, 64u);
  EXPECT_EQ(atlas.width, 512u);
  EXPECT_EQ(atlas.height, 192u);
  EXPECT_EQ(atlas.rgba.size(), 512u * 192u * 4u);
  EXPECT_EQ(atlas.uvRect(grammar::ShopIcon::Bag), glm::vec4(0, 0, 0.125f, 1.0f / 3));
  EXPECT_EQ(atlas.uvRect(grammar::ShopIcon::Bed), glm::vec4(0.875f, 2.0f / 3, 1, 1));
  EXPECT_EQ(atlas.uvRect(grammar::ShopIcon::Book), glm::vec4(0.75f, 0, 0.875f, 1.0f / 3));
  EXPECT_EQ(makeShopIconAtlas(0).cell_px, 16u);  // clamped, not a crash
}

TEST(ShopIconAtlas, WhiteEverywhere) {
  const IconAtlas atlas = makeShopIconAtlas(32);
  for (std::size_t i = 0; i < atlas.rgba.size(); i += 4)
    ASSERT_TRUE(atlas.rgba[i] == 255 && atlas.rgba[i + 1] == 255 && atlas.rgba[i + 2] == 255)
        << i / 4;
}

TEST(ShopIconAtlas, EveryCellHoldsAnAntiAliasedIconInsideATransparentBorder) {
  const IconAtlas atlas = makeShopIconAtlas(64);
  const auto border = static_cast<uint32_t>(std::floor(kShopIconMargin * atlas.cell_px));
  for (uint32_t icon = 0; icon < grammar::kShopIconCount; ++icon) {
    double covered = 0;
    std::size_t partial = 0, border_ink = 0;
    for (uint32_t y = 0; y < atlas.cell_px; ++y)
      for (uint32_t x = 0; x < atlas.cell_px; ++x) {
        const uint8_t a = alphaAt(atlas, icon, x, y);
        covered += a / 255.0;
        if (a > 0 && a < 255) ++partial;
        const bool in_border =
            x < border || y < border || x >= atlas.cell_px - border || y >= atlas.cell_px - border;
        if (in_border && a > 0) ++border_ink;
      }
    const double share = covered / (atlas.cell_px * atlas.cell_px);
    EXPECT_GT(share, 0.08) << "icon " << icon << " is nearly empty";
    EXPECT_LT(share, 0.6) << "icon " << icon << " is nearly a solid block";
    EXPECT_GT(partial, 40u) << "icon " << icon << " has hard edges";
    EXPECT_EQ(border_ink, 0u) << "icon " << icon << " touches its cell's border";
  }
}

TEST(ShopIconAtlas, IconsAreDistinct) {
  const IconAtlas atlas = makeShopIconAtlas(64);
  const double area = atlas.cell_px * atlas.cell_px;
  for (uint32_t a = 0; a < grammar::kShopIconCount; ++a)
    for (uint32_t b = a + 1; b < grammar::kShopIconCount; ++b) {
      double difference = 0;
      for (uint32_t y = 0; y < atlas.cell_px; ++y)
        for (uint32_t x = 0; x < atlas.cell_px; ++x)
          difference += std::abs(alphaAt(atlas, a, x, y) - alphaAt(atlas, b, x, y)) / 255.0;
      EXPECT_GT(difference / area, 0.05) << "icons " << a << " and " << b << " look alike";
    }
}

}  // namespace
}  // namespace polis
