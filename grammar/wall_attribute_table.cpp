// The table's generated parts for C++: the attribute infos, values by index, value names.
#include "grammar/facade_attributes.hpp"
#include "grammar/shop_kinds.hpp"

namespace polis::grammar {
namespace {

// Every value fits its bits, and the packed fields of one component do not overlap.
constexpr bool tableFits() {
  uint32_t used[4] = {0, 0, 0, 0};
#define POLIS_WALL_ATTRIBUTE_FITS(E, member, type, init, name, component, shift, bits, values, \
                                  ...)                                                        \
  if ((bits) > 32 || (shift) + (bits) > 32 || (component) > 3) return false;                  \
  if (uint64_t(values) > (uint64_t(1) << (bits))) return false;                               \
  {                                                                                           \
    const uint32_t mask = uint32_t(((uint64_t(1) << (bits)) - 1) << (shift));                \
    if (used[component] & mask) return false;                                                 \
    used[component] |= mask;                                                                  \
  }
  POLIS_WALL_ATTRIBUTES(POLIS_WALL_ATTRIBUTE_FITS)
#undef POLIS_WALL_ATTRIBUTE_FITS
  return true;
}
static_assert(tableFits(), "wall_attribute_table.hpp: a field overflows its bits or overlaps another");

}  // namespace

#define POLIS_WALL_ATTRIBUTE_INFO(E, member, type, init, name, component, shift, bits, values, \
                                  value_of_name, what)                                        \
  WallAttributeInfo{name, #member, component, shift, bits, values, value_of_name, what},
const std::array<WallAttributeInfo, kWallAttributeCount> kWallAttributes{
    POLIS_WALL_ATTRIBUTES(POLIS_WALL_ATTRIBUTE_INFO)};
#undef POLIS_WALL_ATTRIBUTE_INFO

uint32_t wallAttributeValue(const FacadeAttributes& a, uint32_t index) {
  uint32_t i = 0;
#define POLIS_WALL_ATTRIBUTE_GET(E, member, ...) \
  if (index == i++) return static_cast<uint32_t>(a.member);
  POLIS_WALL_ATTRIBUTES(POLIS_WALL_ATTRIBUTE_GET)
#undef POLIS_WALL_ATTRIBUTE_GET
  return 0;
}

void setWallAttributeValue(FacadeAttributes& a, uint32_t index, uint32_t value) {
  uint32_t i = 0;
#define POLIS_WALL_ATTRIBUTE_SET(E, member, type, ...) \
  if (index == i++) a.member = static_cast<type>(value);
  POLIS_WALL_ATTRIBUTES(POLIS_WALL_ATTRIBUTE_SET)
#undef POLIS_WALL_ATTRIBUTE_SET
}

bool wallAttributeValueValid(uint32_t index, uint32_t value) {
  return index < kWallAttributeCount && value < kWallAttributes[index].values;
}

std::optional<uint32_t> buildingClassValue(std::string_view name) {
  const auto c = buildingClassFromName(name);
  return c ? std::optional<uint32_t>(static_cast<uint32_t>(*c)) : std::nullopt;
}

std::optional<uint32_t> shopKindValue(std::string_view name) {
  const uint32_t k = shopKindFromName(name);
  return k == 0xFFFFFFFFu ? std::nullopt : std::optional<uint32_t>(k);
}

std::optional<uint32_t> wallMaterialValue(std::string_view name) {
  for (uint32_t m = 0; m < kWallMaterialCount; ++m)
    if (wallMaterialName(static_cast<WallMaterial>(m)) == name) return m;
  return std::nullopt;
}

}  // namespace polis::grammar
