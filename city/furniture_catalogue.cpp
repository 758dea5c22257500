#include "city/furniture_catalogue.hpp"

#include <fstream>
#include <optional>
#include <sstream>

#include <toml++/toml.h>

namespace polis {
namespace {

// Taller than any street furniture: a typo like 50 for 5.0 is caught, not drawn.
constexpr double kMaxHeightM = 20;
// One full turn either way; anything beyond is more likely a typo (radians, a stray digit).
constexpr double kMaxYawDeg = 360;

std::optional<FurnitureKind> kindNamed(std::string_view name) {
  for (std::size_t i = 0; i < kFurnitureKindCount; ++i)
    if (kFurnitureKindNames[i] == name) return static_cast<FurnitureKind>(i);
  return std::nullopt;
}

std::optional<FurnitureOrientation> orientationNamed(std::string_view name) {
  if (name == "face_road") return FurnitureOrientation::FaceRoad;
  if (name == "along_road") return FurnitureOrientation::AlongRoad;
  if (name == "free") return FurnitureOrientation::Free;
  return std::nullopt;
}

// The entry for one kind, or the reason it is unusable.
bool readEntry(const toml::table& entry, FurnitureStyle& style, std::string& model,
               std::string& error) {
  FurnitureStyle read = style;
  std::string read_model = model;
  if (const toml::node* m = entry.get("model")) {
    if (!m->is_string()) return error = "model is not a string", false;
    read_model = *m->value<std::string>();
  }
  if (const toml::node* h = entry.get("height")) {
    const std::optional<double> height = h->value<double>();
    if (!height || !(*height > 0 && *height <= kMaxHeightM))
      return error = "height must be a number of metres in (0, 20]", false;
    read.height_m = static_cast<float>(*height);
  }
  if (const toml::node* o = entry.get("orientation")) {
    const std::optional<std::string> name = o->value<std::string>();
    const std::optional<FurnitureOrientation> rule = name ? orientationNamed(*name) : std::nullopt;
    if (!rule) return error = "orientation must be face_road, along_road or free", false;
    read.orientation = *rule;
  }
  if (const toml::node* y = entry.get("yaw_deg")) {
    const std::optional<double> yaw = y->value<double>();
    if (!yaw || !(*yaw >= -kMaxYawDeg && *yaw <= kMaxYawDeg))
      return error = "yaw_deg must be a number of degrees in [-360, 360]", false;
    read.yaw_deg = static_cast<float>(*yaw);
  }
  style = read;
  model = read_model;
  return true;
}

}  // namespace

FurnitureCatalogue defaultFurnitureCatalogue() {
  FurnitureCatalogue catalogue;
  for (std::size_t i = 0; i < kFurnitureKindCount; ++i)
    catalogue.models[i] = std::string(kBuiltinModelPrefix) + std::string(kFurnitureKindNames[i]);
  return catalogue;
}

FurnitureCatalogue parseFurnitureCatalogue(std::string_view text, const std::string& label,
                                           Diagnostics& diagnostics) {
  FurnitureCatalogue catalogue = defaultFurnitureCatalogue();
  toml::table root;
  try {
    root = toml::parse(text, label);
  } catch (const toml::parse_error& e) {
    std::ostringstream where;
    where << label << ":" << e.source().begin.line;
    diagnostics.warn("bad-catalogue", where.str(), std::string(e.description()));
    return catalogue;
  }
  for (const auto& [key, node] : root) {
    const std::string where = label + " [" + std::string(key.str()) + "]";
    const std::optional<FurnitureKind> kind = kindNamed(key.str());
    const toml::table* entry = node.as_table();
    if (!kind || !entry) {
      diagnostics.warn("bad-catalogue", where, "not a furniture kind table; ignored");
      continue;
    }
    const auto index = static_cast<std::size_t>(*kind);
    std::string error;
    if (!readEntry(*entry, catalogue.styles[index], catalogue.models[index], error))
      diagnostics.warn("bad-catalogue", where, error + "; the built-in default is kept");
  }
  return catalogue;
}

FurnitureCatalogue loadFurnitureCatalogue(const std::filesystem::path& file,
                                          Diagnostics& diagnostics) {
  std::ifstream in(file);
  if (!in) return defaultFurnitureCatalogue();
  std::ostringstream text;
  text << in.rdbuf();
  return parseFurnitureCatalogue(text.str(), file.string(), diagnostics);
}

}  // namespace polis
