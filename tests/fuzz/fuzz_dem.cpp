// Elevation models through GDAL and our checks (importers/dem_reader): a mosaic, or the file
// skipped with a counted warning; queries on whatever loaded stay finite. The first byte picks
// the format of the rest: 0 an ESRI ASCII grid, 1 the start of an SRTM .hgt tile (repeated or
// cut to the 1201 x 1201 size, so mutations reach the samples, not the size check), 2 a
// GeoTIFF, 3 an .hgt of the raw length.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "importers/dem_reader.hpp"

namespace {

std::filesystem::path scratchDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("polis-fuzz-dem-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t format = data[0] % 4;
  std::vector<uint8_t> bytes(data + 1, data + size);
  const char* names[] = {"grid.asc", "N43E007.hgt", "grid.tif", "N43E007.hgt"};
  if (format == 1) {
    // The given samples repeat to fill the tile: voids then come from the input alone (an
    // all-void padding would spend each run in the void filler).
    constexpr size_t kHgtBytes = 1201u * 1201u * 2u;
    const size_t given = bytes.size() & ~size_t(1);
    if (given == 0) return 0;
    bytes.resize(kHgtBytes);
    for (size_t i = given; i < kHgtBytes; ++i) bytes[i] = bytes[i % given];
  }
  const std::filesystem::path file = scratchDir() / names[format];
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));

  polis::Diagnostics diagnostics;
  const polis::GeoPoint origin{43.5, 7.5};
  // SRTM tiles are read as a city reads them, a window about the scene (a whole tile per run
  // would leave the fuzzer at one execution a second); grids and GeoTIFFs whole.
  polis::DemLoadOptions options;
  if (format == 1 || format == 3) {
    options.area = polis::LocalBounds{{-300.0, -300.0}, {300.0, 300.0}};
    options.margin_m = 200;
  }
  const polis::DemMosaic mosaic = polis::loadDemMosaic({file}, origin, diagnostics, options);
  for (double x : {-20000.0, 0.0, 150.0, 30000.0})
    for (double y : {-20000.0, 0.0, 75.0, 30000.0})
      if (!std::isfinite(mosaic.heightAt(x, y))) std::abort();
  if (!std::isfinite(mosaic.cellSizeM())) std::abort();
  std::filesystem::remove(file);
  return 0;
}
