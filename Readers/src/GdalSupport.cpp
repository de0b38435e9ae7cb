#include "GdalSupport.h"

#include <cpl_error.h>
#include <gdal.h>

#include <mutex>

namespace gratin::readers {

void ensureGdalRegistered() {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

GdalMessages::GdalMessages() {
    CPLPushErrorHandlerEx([](CPLErr errorClass, CPLErrorNum code,
                             const char* message) { handle(int(errorClass), int(code), message); },
                          this);
}

GdalMessages::~GdalMessages() {
    CPLPopErrorHandler();
}

void GdalMessages::handle(int errorClass, int, const char* message) {
    auto* self = static_cast<GdalMessages*>(CPLGetErrorHandlerUserData());
    if (!self || errorClass < CE_Failure || !message) return;  // warnings and debug: ignored
    if (!self->m_failures.empty()) self->m_failures += "; ";
    self->m_failures += message;
}

std::string GdalMessages::explain(const std::string& fallback) const {
    return m_failures.empty() ? fallback : fallback + " (GDAL: " + m_failures + ")";
}

}  // namespace gratin::readers
