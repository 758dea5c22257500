#include "importers/dem_writer.hpp"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cctype>
#include <string>

#include "importers/gdal_support.hpp"

namespace polis {

bool writeDem(const std::filesystem::path& file, const DemGrid& grid, Diagnostics& diagnostics) {
  auto fail = [&](const std::string& why) {
    diagnostics.warn("dem-write", file.string(), why);
    return false;
  };
  if (grid.width < 1 || grid.height < 1) return fail("grid has no cells");
  if (grid.values.size() != static_cast<std::size_t>(grid.width) * grid.height)
    return fail("grid holds " + std::to_string(grid.values.size()) + " values, expected " +
                std::to_string(grid.width) + "×" + std::to_string(grid.height));
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const char* driver_name = extension == ".tif" || extension == ".tiff" ? "GTiff"
                            : extension == ".asc"                       ? "AAIGrid"
                                                                        : nullptr;
  if (!driver_name) return fail("unsupported extension '" + extension + "' (use .tif or .asc)");

  registerGdalDrivers();
  GdalErrorCapture errors;
  GDALDriver* memory = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(driver_name);
  if (!memory || !driver) return fail(std::string("GDAL lacks the ") + driver_name + " driver");
  // Built in memory and copied out: AAIGrid can only CreateCopy, and so every format takes
  // the same path.
  GDALDatasetUniquePtr staging(
      memory->Create("", grid.width, grid.height, 1, GDT_Float32, nullptr));
  if (!staging) return fail("cannot create the in-memory raster" + errors.reason());
  std::array<double, 6> geotransform = grid.geotransform;
  staging->SetGeoTransform(geotransform.data());
  if (grid.epsg != 0) {
    OGRSpatialReference srs;
    if (srs.importFromEPSG(grid.epsg) != OGRERR_NONE)
      return fail("unknown EPSG code " + std::to_string(grid.epsg) + errors.reason());
    staging->SetSpatialRef(&srs);
  }
  GDALRasterBand* band = staging->GetRasterBand(1);
  if (grid.nodata) band->SetNoDataValue(*grid.nodata);
  band->SetUnitType("m");
  if (band->RasterIO(GF_Write, 0, 0, grid.width, grid.height,
                     const_cast<float*>(grid.values.data()), grid.width, grid.height, GDT_Float32,
                     0, 0, nullptr) != CE_None)
    return fail("cannot fill the in-memory raster" + errors.reason());
  GDALDatasetUniquePtr written(
      driver->CreateCopy(file.c_str(), staging.get(), FALSE, nullptr, nullptr, nullptr));
  if (!written) return fail("GDAL could not write it" + errors.reason());
  return true;
}

}  // namespace polis
