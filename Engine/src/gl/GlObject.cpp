#include "gratin/engine/gl/GlObject.h"

#include <epoxy/egl.h>

#include <atomic>

#include "LoadedGlx.h"
#include "gratin/engine/core/Log.h"

namespace gratin::gl {

bool hasCurrentContext() {
    // EGL first: Gratin's own contexts; then GLX, for a Qt or VTK window's.
    if (eglGetCurrentContext() != EGL_NO_CONTEXT) return true;
    const std::optional<LoadedGlx> glx = loadedGlx();
    return glx && glx->getCurrentContext() != nullptr;
}

namespace {

std::atomic<long> liveCounts[kGlObjectKinds];

}  // namespace

long liveGlObjects(GlObjectKind kind) {
    return liveCounts[int(kind)].load();
}

long liveGlObjects() {
    long total = 0;
    for (const std::atomic<long>& count : liveCounts) total += count.load();
    return total;
}

void countGlObject(GlObjectKind kind, int delta) {
    liveCounts[int(kind)] += delta;
}

void reportObjectWithoutContext() {
    static std::atomic<bool> reported{false};
    if (reported.exchange(true)) return;
    logWarning(
        "a GL object (texture, buffer, program...) was destroyed with no GL context current, so "
        "it was not deleted (it goes with its context; this is said once): destroy the graph "
        "before its context (gratin::Pipeline does), or make the context current first");
}

}  // namespace gratin::gl
