#include "gratin/engine/gl/ContextSetAside.h"

#include <epoxy/egl.h>

#include "LoadedGlx.h"

namespace gratin::gl {
namespace {

void releaseCurrent(const std::optional<LoadedGlx>& glx) {
    if (eglGetCurrentContext() != EGL_NO_CONTEXT)
        eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (glx && glx->getCurrentContext())
        glx->makeContextCurrent(glx->getCurrentDisplay(), 0, 0, nullptr);
}

}  // namespace

ContextSetAside::ContextSetAside()
    : m_eglDisplay(eglGetCurrentDisplay()),
      m_eglDraw(eglGetCurrentSurface(EGL_DRAW)),
      m_eglRead(eglGetCurrentSurface(EGL_READ)),
      m_eglContext(eglGetCurrentContext()) {
    const std::optional<LoadedGlx> glx = loadedGlx();
    if (glx && (m_glxContext = glx->getCurrentContext())) {
        m_glxDisplay = glx->getCurrentDisplay();
        m_glxDraw = glx->getCurrentDrawable();
        m_glxRead = glx->getCurrentReadDrawable();
    }
    releaseCurrent(glx);
}

ContextSetAside::~ContextSetAside() {
    const std::optional<LoadedGlx> glx = loadedGlx();  // VTK may have loaded GLX meanwhile
    releaseCurrent(glx);
    if (m_glxContext && glx)
        glx->makeContextCurrent(m_glxDisplay, m_glxDraw, m_glxRead, m_glxContext);
    else if (m_eglContext)
        eglMakeCurrent(static_cast<EGLDisplay>(m_eglDisplay), static_cast<EGLSurface>(m_eglDraw),
                       static_cast<EGLSurface>(m_eglRead), static_cast<EGLContext>(m_eglContext));
}

}  // namespace gratin::gl
