#include "ContextGuards.h"

#include <epoxy/egl.h>
#include <epoxy/glx.h>

namespace gratin {

GlxContextGuard::GlxContextGuard()
    : m_display(glXGetCurrentDisplay()),
      m_draw(glXGetCurrentDrawable()),
      m_read(glXGetCurrentReadDrawable()),
      m_context(glXGetCurrentContext()) {
    if (m_context) glXMakeContextCurrent(static_cast<Display*>(m_display), None, None, nullptr);
}

GlxContextGuard::~GlxContextGuard() {
    if (eglGetCurrentContext() != EGL_NO_CONTEXT)
        eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (m_context)
        glXMakeContextCurrent(static_cast<Display*>(m_display), m_draw, m_read,
                              static_cast<GLXContext>(m_context));
}

EglContextGuard::EglContextGuard()
    : m_display(eglGetCurrentDisplay()),
      m_draw(eglGetCurrentSurface(EGL_DRAW)),
      m_read(eglGetCurrentSurface(EGL_READ)),
      m_context(eglGetCurrentContext()) {
    if (m_context)
        eglMakeCurrent(static_cast<EGLDisplay>(m_display), EGL_NO_SURFACE, EGL_NO_SURFACE,
                       EGL_NO_CONTEXT);
}

EglContextGuard::~EglContextGuard() {
    if (glXGetCurrentContext()) glXMakeContextCurrent(glXGetCurrentDisplay(), None, None, nullptr);
    if (m_context)
        eglMakeCurrent(static_cast<EGLDisplay>(m_display), static_cast<EGLSurface>(m_draw),
                       static_cast<EGLSurface>(m_read), static_cast<EGLContext>(m_context));
}

}  // namespace gratin
