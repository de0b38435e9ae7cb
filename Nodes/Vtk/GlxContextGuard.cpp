#include "GlxContextGuard.h"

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

}  // namespace gratin
