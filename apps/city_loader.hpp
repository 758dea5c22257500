#pragma once
// OSM file -> records -> city mesh, with timings, a progress line and the import summary.
#include <filesystem>
#include <optional>

#include "city/city_builder.hpp"
#include "city/city_mesh.hpp"
#include "city/height_estimator.hpp"
#include "city/roof_inference.hpp"
#include "importers/diagnostics.hpp"
#include "importers/osm_import.hpp"

namespace polis {

struct LoadedCity {
  OsmImportResult import;
  CityMesh mesh;
  CityBuildStats stats;
  std::size_t estimated_heights = 0;  // buildings without height/levels, height from neighbours
  RoofInferenceStats inferred_roofs;
  double geometry_seconds = 0;
};

// Throws OsmImportError when the file is unusable. Prints a progress line on stderr for
// imports longer than a second when stderr is a terminal.
struct CityOptions {
  bool infer_roofs = true;  // pitched roofs for untagged houses (city/roof_inference.hpp)
};

LoadedCity loadCity(const std::filesystem::path& osm, std::optional<GeoPoint> origin,
                    Diagnostics& diagnostics, const CityOptions& options = {});

// One line: estimated heights and inferred roofs.
std::string generationSummary(const LoadedCity& city);

}  // namespace polis
