#pragma once

namespace gratin {

/**
 * @brief For the length of one Gratin call from inside VTK: the GLX context VTK has current
 *        (a render window updating its input) is put aside, so Gratin can make its EGL one
 *        current (libglvnd refuses a context of one API on a thread holding one of the other);
 *        at the end the EGL context is released and VTK's made current again, even when the
 *        call throws. (X11's headers stay in the .cpp: their macros clash with C++ names.)
 */
class GlxContextGuard {
public:
    GlxContextGuard();
    ~GlxContextGuard();
    GlxContextGuard(const GlxContextGuard&) = delete;
    GlxContextGuard& operator=(const GlxContextGuard&) = delete;

private:
    void* m_display = nullptr;
    unsigned long m_draw = 0;
    unsigned long m_read = 0;
    void* m_context = nullptr;
};

/**
 * @brief The other way round, for the length of VTK drawing inside a Gratin evaluation (the
 *        VTK scene node): Gratin's current EGL context is put aside so VTK can make its GLX one
 *        current; at the end the GLX context VTK left current is released and Gratin's made
 *        current again, even when VTK's call throws.
 */
class EglContextGuard {
public:
    EglContextGuard();
    ~EglContextGuard();
    EglContextGuard(const EglContextGuard&) = delete;
    EglContextGuard& operator=(const EglContextGuard&) = delete;

private:
    void* m_display = nullptr;
    void* m_draw = nullptr;
    void* m_read = nullptr;
    void* m_context = nullptr;
};

}  // namespace gratin
