#include "importers/gdal_support.hpp"

#include <gdal.h>

#include <mutex>

namespace polis {
namespace {

// Enough for GDAL's reason; a runaway driver must not grow a warning without bound.
constexpr std::size_t kMaxMessageChars = 400;

}  // namespace

void registerGdalDrivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

GdalErrorCapture::GdalErrorCapture() { CPLPushErrorHandlerEx(&GdalErrorCapture::handle, this); }
GdalErrorCapture::~GdalErrorCapture() { CPLPopErrorHandler(); }

std::string GdalErrorCapture::reason() const {
  return m_messages.empty() ? "" : " (GDAL: " + m_messages + ")";
}

void CPL_STDCALL GdalErrorCapture::handle(CPLErr level, CPLErrorNum, const char* message) {
  auto* self = static_cast<GdalErrorCapture*>(CPLGetErrorHandlerUserData());
  if (level < CE_Warning || !self || !message || self->m_messages.size() > kMaxMessageChars) return;
  if (!self->m_messages.empty()) self->m_messages += "; ";
  self->m_messages += message;
}

}  // namespace polis
