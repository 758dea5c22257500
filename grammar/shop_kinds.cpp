#include "grammar/shop_kinds.hpp"

#include <array>

namespace polis::grammar {
namespace {

using I = ShopIcon;
// Sign colours follow what such shops tend to use in German high streets (bakeries warm,
// pharmacies red, opticians blue); they only need to be distinct and plausible.
constexpr std::array<ShopKind, 27> kKinds = {{
    {"none", 0x000000, I::Bag},
    {"shop", 0x2f5d8a, I::Bag},
    {"bakery", 0xc8832a, I::Bread},
    {"butcher", 0xa3282b, I::Meat},
    {"clothes", 0x3b3b3b, I::Shirt},
    {"shoes", 0x6b4226, I::Shoe},
    {"supermarket", 0xd4202a, I::Cart},
    {"convenience", 0x1f7a3a, I::Cart},
    {"books", 0x2c4f7c, I::Book},
    {"jewelry", 0x1a1a2e, I::Ring},
    {"optician", 0x1d5fa8, I::Glasses},
    {"hairdresser", 0x8e2f6f, I::Scissors},
    {"florist", 0x3f8f3a, I::Flower},
    {"pharmacy", 0xd0202e, I::Cross},
    {"electronics", 0x25313d, I::Plug},
    {"mobile_phone", 0x0a6fb5, I::Phone},
    {"gift", 0xb5497a, I::Gift},
    {"kiosk", 0x8a6d1f, I::Newspaper},
    {"beverages", 0x5b2a86, I::Bottle},
    {"bicycle", 0x2e8b57, I::Bicycle},
    {"furniture", 0x7a5230, I::Chair},
    {"cafe", 0x5a3a22, I::Cup},
    {"restaurant", 0x7b1f1f, I::Cutlery},
    {"bar", 0x3a1f4f, I::Glass},
    {"bank", 0x0f4c81, I::Key},
    {"hotel", 0x24324a, I::Bed},
    {"fast_food", 0xe0a020, I::Cutlery},
}};

struct Alias {
  std::string_view osm;
  std::string_view kind;
};

constexpr Alias kShopAliases[] = {
    {"bakery", "bakery"},         {"pastry", "bakery"},         {"confectionery", "bakery"},
    {"butcher", "butcher"},       {"deli", "butcher"},          {"clothes", "clothes"},
    {"fashion", "clothes"},       {"boutique", "clothes"},      {"tailor", "clothes"},
    {"shoes", "shoes"},           {"supermarket", "supermarket"}, {"department_store", "supermarket"},
    {"convenience", "convenience"}, {"greengrocer", "convenience"}, {"books", "books"},
    {"stationery", "books"},      {"jewelry", "jewelry"},       {"watches", "jewelry"},
    {"optician", "optician"},     {"hairdresser", "hairdresser"}, {"beauty", "hairdresser"},
    {"cosmetics", "hairdresser"}, {"florist", "florist"},       {"garden_centre", "florist"},
    {"chemist", "pharmacy"},      {"medical_supply", "pharmacy"}, {"electronics", "electronics"},
    {"computer", "electronics"},  {"hifi", "electronics"},      {"mobile_phone", "mobile_phone"},
    {"gift", "gift"},             {"toys", "gift"},             {"souvenir", "gift"},
    {"kiosk", "kiosk"},           {"newsagent", "kiosk"},       {"tobacco", "kiosk"},
    {"beverages", "beverages"},   {"wine", "beverages"},        {"alcohol", "beverages"},
    {"bicycle", "bicycle"},       {"furniture", "furniture"},   {"interior_decoration", "furniture"},
    {"coffee", "cafe"},           {"tea", "cafe"},
};

constexpr Alias kAmenityAliases[] = {
    {"cafe", "cafe"},         {"ice_cream", "cafe"},   {"restaurant", "restaurant"},
    {"fast_food", "fast_food"}, {"bar", "bar"},        {"pub", "bar"},
    {"biergarten", "bar"},    {"pharmacy", "pharmacy"}, {"bank", "bank"},
    {"bureau_de_change", "bank"},
};

}  // namespace

std::span<const ShopKind> shopKinds() { return kKinds; }

uint32_t shopKindFromName(std::string_view name) {
  for (uint32_t i = 0; i < kKinds.size(); ++i)
    if (kKinds[i].name == name) return i;
  return 0xFFFFFFFFu;
}

uint32_t shopKindFromOsmShop(std::string_view value) {
  if (value.empty() || value == "no" || value == "vacant" || value == "none") return 0;
  for (const auto& a : kShopAliases)
    if (a.osm == value) return shopKindFromName(a.kind);
  return 1;
}

uint32_t shopKindFromOsmAmenity(std::string_view value) {
  for (const auto& a : kAmenityAliases)
    if (a.osm == value) return shopKindFromName(a.kind);
  return 0;
}

}  // namespace polis::grammar
