#pragma once

namespace gratin::gl {

/**
 * @brief For the length of a call into another API's drawing: the context current on this
 *        thread (EGL or GLX, whoever made it) is saved and released; at the end whatever is
 *        current then is released and the saved one made current again, even when the call
 *        throws. libglvnd refuses a context of one API on a thread holding one of the other,
 *        so a Pipeline sharing its thread puts a VTK or Qt window's GLX context aside around
 *        its own work, and the VTK scene node puts Gratin's EGL context aside around VTK's
 *        drawing.
 */
class ContextSetAside {
public:
    ContextSetAside();
    ~ContextSetAside();
    ContextSetAside(const ContextSetAside&) = delete;
    ContextSetAside& operator=(const ContextSetAside&) = delete;

private:
    void* m_eglDisplay = nullptr;
    void* m_eglDraw = nullptr;
    void* m_eglRead = nullptr;
    void* m_eglContext = nullptr;
    void* m_glxDisplay = nullptr;
    unsigned long m_glxDraw = 0;
    unsigned long m_glxRead = 0;
    void* m_glxContext = nullptr;
};

}  // namespace gratin::gl
