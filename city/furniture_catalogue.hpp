#pragma once
// The furniture catalogue (scenes/furniture.toml): per kind, the model (a glTF path for the data
// lookup, or "builtin:<kind>" for the generated mesh of city/furniture_mesh.hpp), its height in
// metres and its orientation rule. One table per kind, keyed by kFurnitureKindNames:
//   [bench]
//   model = "models/kenney-cc0/retro_urban_kit/detail-bench.glb"
//   height = 0.9
//   orientation = "face_road"   # face_road | along_road | free
//   yaw_deg = 90                # optional model-space turn before the rule (default 0)
// Kinds the file leaves out, and entries it gets wrong ("bad-catalogue" warning), keep the
// built-in defaults; the rest of the file still counts.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "city/street_furniture.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

inline constexpr std::string_view kBuiltinModelPrefix = "builtin:";

struct FurnitureCatalogue {
  FurnitureStyles styles = defaultFurnitureStyles();
  std::array<std::string, kFurnitureKindCount> models;  // empty or "builtin:...": generated
};

FurnitureCatalogue defaultFurnitureCatalogue();

// Parses catalogue text; `label` names it in warnings. Unparsable text warns and gives defaults.
FurnitureCatalogue parseFurnitureCatalogue(std::string_view text, const std::string& label,
                                           Diagnostics& diagnostics);

// Reads and parses `file`; a missing file gives the defaults without a warning.
FurnitureCatalogue loadFurnitureCatalogue(const std::filesystem::path& file,
                                          Diagnostics& diagnostics);

}  // namespace polis
