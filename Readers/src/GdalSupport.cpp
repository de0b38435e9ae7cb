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
    // The first few say what went wrong; a driver may repeat one for every line it cannot read
    // (millions for a cut ASCII grid, found by fuzzing), so the others are only counted.
    if (++self->m_count > kKept) return;
    if (!self->m_failures.empty()) self->m_failures += "; ";
    self->m_failures += message;
}

std::string GdalMessages::explain(const std::string& fallback) const {
    if (m_failures.empty()) return fallback;
    const std::string more =
        m_count > kKept ? "; and " + std::to_string(m_count - kKept) + " more" : "";
    return fallback + " (GDAL: " + m_failures + more + ")";
}

}  // namespace gratin::readers
