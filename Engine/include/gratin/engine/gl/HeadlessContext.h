#pragma once

#include <memory>
#include <string>

namespace gratin::gl {

/**
 * @brief An OpenGL 4.5 core context made through EGL without any window system: the EGL device
 *        platform first (a real GPU preferred over Mesa's software device; Options::gpu and
 *        GRATIN_EGL_DEVICE choose among several), then Mesa's surfaceless platform (llvmpipe).
 * Never the default display, which goes to X when DISPLAY is set. Used by the CLI, the tests,
 * benchmarks and scripted examples.
 */
class HeadlessContext {
public:
    struct Options {
        /** @brief Create a debug context and route KHR_debug messages to the engine log.
         *         Defaults to on in debug builds or when GRATIN_GL_DEBUG=1 is set. */
        bool debug = defaultDebug();
        /** @brief Which GPU, when there are several (one per process of a distributed render:
         *         its local rank): the GPUs of the device platform in EGL's order, this one
         *         modulo their count first. GRATIN_EGL_DEVICE=N, when set, puts EGL device N
         *         (EGL's own numbering, software device included) first instead. */
        int gpu = 0;
    };

    /**
     * @brief Creates the context and makes it current on the calling thread.
     * @throws Error listing every platform and device tried and why each failed.
     */
    static std::unique_ptr<HeadlessContext> create(Options options);
    static std::unique_ptr<HeadlessContext> create() { return create(Options{}); }

    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent();
    /** @brief Leaves the calling thread with no current context. With libglvnd a thread holding
     *         a current EGL context cannot make a GLX one current (BadAccess): release this one
     *         before another API draws (VTK's GLX windows), and makeCurrent() again after. */
    void releaseCurrent();
    /** @brief e.g. "EGL surfaceless, 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15...)". */
    const std::string& description() const { return m_description; }
    const std::string& renderer() const { return m_renderer; }

    static bool defaultDebug();

private:
    HeadlessContext() = default;
    struct Egl;
    std::unique_ptr<Egl> m_egl;
    std::string m_description;
    std::string m_renderer;
};

}  // namespace gratin::gl
