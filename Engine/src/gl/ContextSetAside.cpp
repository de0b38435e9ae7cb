#include "gratin/engine/gl/ContextSetAside.h"

#include <epoxy/egl.h>

#include "LoadedGlx.h"

namespace gratin::gl {
namespace {

void releaseCurrent() {
    if (eglGetCurrentContext() != EGL_NO_CONTEXT)
        eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (const auto glx = loadedGlx(); glx && glx->getCurrentContext())
        glx->makeContextCurrent(glx->getCurrentDisplay(), 0, 0, nullptr);
}

}  // namespace

ContextSetAside::ContextSetAside()
    : m_eglDisplay(eglGetCurrentDisplay()),
      m_eglDraw(eglGetCurrentSurface(EGL_DRAW)),
      m_eglRead(eglGetCurrentSurface(EGL_READ)),
      m_eglContext(eglGetCurrentContext()) {
    if (const auto glx = loadedGlx(); glx && (m_glxContext = glx->getCurrentContext())) {
        m_glxDisplay = glx->getCurrentDisplay();
        m_glxDraw = glx->getCurrentDrawable();
        m_glxRead = glx->getCurrentReadDrawable();
    }
    releaseCurrent();
}

ContextSetAside::~ContextSetAside() {
    releaseCurrent();
    if (m_glxContext) {
        if (const auto glx = loadedGlx())
            glx->makeContextCurrent(m_glxDisplay, m_glxDraw, m_glxRead, m_glxContext);
    } else if (m_eglContext) {
        eglMakeCurrent(static_cast<EGLDisplay>(m_eglDisplay), static_cast<EGLSurface>(m_eglDraw),
                       static_cast<EGLSurface>(m_eglRead), static_cast<EGLContext>(m_eglContext));
    }
}

}  // namespace gratin::gl
