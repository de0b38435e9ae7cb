#include "LoadedGlx.h"

#include <dlfcn.h>

namespace gratin::gl {

std::optional<LoadedGlx> loadedGlx() {
    // RTLD_NOLOAD finds a library loaded with RTLD_LOCAL too, and loads nothing.
    for (const char* name : {"libGLX.so.0", "libGL.so.1"}) {
        void* library = ::dlopen(name, RTLD_LAZY | RTLD_NOLOAD);
        if (!library) continue;
        auto symbol = [library](const char* function) { return ::dlsym(library, function); };
        LoadedGlx glx{
            reinterpret_cast<decltype(LoadedGlx::getCurrentContext)>(
                symbol("glXGetCurrentContext")),
            reinterpret_cast<decltype(LoadedGlx::getCurrentDisplay)>(
                symbol("glXGetCurrentDisplay")),
            reinterpret_cast<decltype(LoadedGlx::getCurrentDrawable)>(
                symbol("glXGetCurrentDrawable")),
            reinterpret_cast<decltype(LoadedGlx::getCurrentReadDrawable)>(
                symbol("glXGetCurrentReadDrawable")),
            reinterpret_cast<decltype(LoadedGlx::makeContextCurrent)>(
                symbol("glXMakeContextCurrent")),
        };
        ::dlclose(library);  // RTLD_NOLOAD took a reference; the library stays loaded
        if (glx.getCurrentContext && glx.getCurrentDisplay && glx.getCurrentDrawable &&
            glx.getCurrentReadDrawable && glx.makeContextCurrent)
            return glx;
    }
    return std::nullopt;
}

}  // namespace gratin::gl
