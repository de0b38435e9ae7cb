#include "gratin/engine/gl/GlObject.h"

#include <epoxy/egl.h>
#include <epoxy/glx.h>

#include <atomic>

#include "gratin/engine/core/Log.h"

namespace gratin::gl {

bool hasCurrentContext() {
    // EGL first: Gratin's own contexts; GLX for a Qt or VTK window's.
    return eglGetCurrentContext() != EGL_NO_CONTEXT || glXGetCurrentContext() != nullptr;
}

void reportObjectWithoutContext() {
    static std::atomic<bool> reported{false};
    if (reported.exchange(true)) return;
    logWarning(
        "a GL object (texture, buffer, program...) was destroyed with no GL context current: "
        "destroy the graph before its context (gratin::Pipeline does), or make the context "
        "current first");
}

}  // namespace gratin::gl
