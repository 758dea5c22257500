#pragma once
// DEM files of known content written at test time (shared by the importer and terrain tests),
// and the shared data lookup for the real SRTM tile.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "importers/dem_writer.hpp"

namespace polis::test {

// A per-process scratch folder, so concurrent test runs do not collide; removed by the caller.
inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("polis_dem_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path dataFile(const char* name) {
  if (const char* env = std::getenv("POLIS_DATA")) {
    const auto path = std::filesystem::path(env) / name;
    if (std::filesystem::exists(path)) return path;
  }
  const auto path = std::filesystem::path(POLIS_SOURCE_DIR) / ".." / "shared" / "data" / name;
  if (std::filesystem::exists(path)) return path;
  return {};
}

// A north-up lon/lat grid whose cell centres carry f(lat, lon).
inline DemGrid lonLatGrid(double west_deg, double north_deg, double cell_deg, int width, int height,
                          const std::function<double(double, double)>& f) {
  DemGrid grid;
  grid.width = width;
  grid.height = height;
  grid.geotransform = {west_deg, cell_deg, 0, north_deg, 0, -cell_deg};
  grid.values.resize(static_cast<std::size_t>(width) * height);
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col)
      grid.values[static_cast<std::size_t>(row) * width + col] = static_cast<float>(
          f(north_deg - (row + 0.5) * cell_deg, west_deg + (col + 0.5) * cell_deg));
  return grid;
}

// ESRI ASCII grid written by hand (no .prj, so the reader assumes WGS84 lon/lat).
inline void writeAsc(const std::filesystem::path& file, const DemGrid& grid, double nodata) {
  std::ofstream out(file);
  char header[256];
  std::snprintf(header, sizeof header,
                "ncols %d\nnrows %d\nxllcorner %.12f\nyllcorner %.12f\ncellsize %.12f\n"
                "NODATA_value %g\n",
                grid.width, grid.height, grid.geotransform[0],
                grid.geotransform[3] + grid.height * grid.geotransform[5], grid.geotransform[1],
                nodata);
  out << header;
  out.precision(9);
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col)
      out << grid.values[static_cast<std::size_t>(row) * grid.width + col] << ' ';
    out << '\n';
  }
}

// SRTM .hgt: side × side big-endian int16, row 0 at the north edge, cell centres on the
// whole-degree lines of the tile named in the file name.
inline void writeHgt(const std::filesystem::path& file, int side,
                     const std::function<int16_t(int row, int col)>& value) {
  std::vector<unsigned char> bytes(static_cast<std::size_t>(side) * side * 2);
  for (int row = 0; row < side; ++row) {
    for (int col = 0; col < side; ++col) {
      const auto v = static_cast<uint16_t>(value(row, col));
      const std::size_t i = (static_cast<std::size_t>(row) * side + col) * 2;
      bytes[i] = static_cast<unsigned char>(v >> 8);
      bytes[i + 1] = static_cast<unsigned char>(v & 0xFF);
    }
  }
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

}  // namespace polis::test
