#pragma once

#include <optional>

namespace gratin::gl {

/** @brief The GLX calls the engine needs about other APIs' contexts (a Qt or VTK window's). */
struct LoadedGlx {
    void* (*getCurrentContext)();
    void* (*getCurrentDisplay)();
    unsigned long (*getCurrentDrawable)();
    unsigned long (*getCurrentReadDrawable)();
    int (*makeContextCurrent)(void* display, unsigned long draw, unsigned long read, void* context);
};

/**
 * @brief The GLX functions of a GLX library the process has loaded already (by Qt, VTK or
 *        libepoxy), nullopt when none is: then no GLX context can be current. Asking libepoxy
 *        instead would load libGL, which a headless EGL-only machine may not have.
 */
std::optional<LoadedGlx> loadedGlx();

}  // namespace gratin::gl
