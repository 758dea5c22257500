#pragma once
// A glTF model as an upright CityVertex mesh for instancing, when it can be drawn as it is.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "city/city_mesh.hpp"
#include "importers/diagnostics.hpp"

namespace polis {

// Loads `file` (1 m tall, z up). Returns false, leaving the outputs alone, when the file is
// missing or unreadable (warned) or draws its shape with alpha, which the renderer cannot show;
// callers then use their built-in mesh.
bool loadSolidModel(const std::filesystem::path& file, Diagnostics& diagnostics,
                    std::vector<CityVertex>& vertices, std::vector<uint32_t>& indices);

}  // namespace polis
