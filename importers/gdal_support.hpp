#pragma once
// GDAL plumbing shared by the DEM reader and writer. Private to importers/: includes GDAL.
#include <cpl_error.h>

#include <string>

namespace polis {

// GDALAllRegister() once per process; safe from any thread.
void registerGdalDrivers();

// Collects GDAL's messages on the current thread while alive, instead of letting them go to
// stderr, so that a bad file yields one Diagnostic carrying GDAL's reason.
class GdalErrorCapture {
 public:
  GdalErrorCapture();
  ~GdalErrorCapture();
  GdalErrorCapture(const GdalErrorCapture&) = delete;
  GdalErrorCapture& operator=(const GdalErrorCapture&) = delete;

  // "" when GDAL said nothing, otherwise " (GDAL: ...)" ready to append to a message.
  std::string reason() const;

 private:
  static void CPL_STDCALL handle(CPLErr level, CPLErrorNum number, const char* message);
  std::string m_messages;
};

}  // namespace polis
