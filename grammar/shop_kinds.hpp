#pragma once
// Shop kinds a facade knows: OSM shop=* (and a few amenity=*) values grouped into kinds that
// each have a sign colour and an icon in the sign atlas the engine generates. Id 0 is "no
// shop"; id 1 is the generic shop every unlisted shop=* value maps to.
#include <cstdint>
#include <span>
#include <string_view>

namespace polis::grammar {

// Icons drawn procedurally into the sign atlas, one atlas cell each, in this order.
enum class ShopIcon : uint32_t {
  Bag, Bread, Meat, Shirt, Shoe, Cart, Book, Ring, Glasses, Scissors, Flower, Cross, Plug,
  Phone, Gift, Newspaper, Bottle, Bicycle, Chair, Cup, Cutlery, Glass, Key, Bed
};
inline constexpr uint32_t kShopIconCount = 24;

struct ShopKind {
  std::string_view name;        // kind name, usable in grammar conditions (`shop == bakery`)
  uint32_t sign_srgb;           // 0xRRGGBB sign background
  ShopIcon icon;
};

// Index = shop kind id. [0] is "none", [1] is "shop" (generic).
std::span<const ShopKind> shopKinds();

// shop=* value -> kind id (1 for unlisted values, 0 for empty / "no" / "vacant").
uint32_t shopKindFromOsmShop(std::string_view value);
// amenity=* value -> kind id for amenities with a shop front (cafe, restaurant, fast_food,
// bar, pub, pharmacy, bank, ...); 0 for the rest.
uint32_t shopKindFromOsmAmenity(std::string_view value);
// Kind name -> id, for grammar conditions; nullopt-like 0xFFFFFFFF when unknown.
uint32_t shopKindFromName(std::string_view name);

}  // namespace polis::grammar
