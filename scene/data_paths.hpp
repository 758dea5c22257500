#pragma once
// Resolving data files named in scenes: absolute paths as given; relative names are tried in
// $POLIS_DATA, ./data, ../shared/data, then beside the scene file and the source tree.
#include <filesystem>
#include <optional>
#include <vector>

namespace polis {

struct DataLookup {
  std::optional<std::filesystem::path> found;
  std::vector<std::filesystem::path> tried;  // in order, for the "not found" message
};

DataLookup findDataFile(const std::filesystem::path& name,
                        const std::filesystem::path& scene_dir = {});

// Multi-line message listing the paths tried and how to get an OSM extract.
std::string missingDataMessage(const std::filesystem::path& name, const DataLookup& lookup);

}  // namespace polis
