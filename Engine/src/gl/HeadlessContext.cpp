#include "gratin/engine/gl/HeadlessContext.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/gl/DebugOutput.h"

namespace gratin::gl {

struct HeadlessContext::Egl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

namespace {

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

struct Candidate {
    std::string label;
    EGLenum platform;
    void* nativeDisplay;
    int eglIndex = -1;  ///< the device's number in eglQueryDevicesEXT()'s list
    bool gpu = false;
};

std::string eglErrorName(EGLint error) {
    switch (error) {
        case EGL_SUCCESS:
            return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        default:
            return "EGL error " + std::to_string(error);
    }
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

/** Devices of the EGL device platform, real GPUs first, Mesa's software device last. */
std::vector<Candidate> deviceCandidates(std::string& notes) {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const bool canEnumerate = hasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
                              hasExtension(clientExtensions, "EGL_EXT_device_base");
    if (!canEnumerate || !hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        notes += "  EGL device platform: not offered by this EGL (no EGL_EXT_platform_device)\n";
        return {};
    }
    EGLint count = 0;
    eglQueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(std::size_t(std::max(count, 0)));
    if (count > 0) eglQueryDevicesEXT(count, devices.data(), &count);
    std::vector<Candidate> hardware, software;
    for (EGLint i = 0; i < count; ++i) {
        const char* ext = eglQueryDeviceStringEXT(devices[std::size_t(i)], EGL_EXTENSIONS);
        const bool isSoftware = hasExtension(ext, "EGL_MESA_device_software");
        Candidate c{"EGL device " + std::to_string(i) + (isSoftware ? " (Mesa software)" : ""),
                    EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)], i, !isSoftware};
        (isSoftware ? software : hardware).push_back(c);
    }
    if (count == 0) notes += "  EGL device platform: no devices\n";
    hardware.insert(hardware.end(), software.begin(), software.end());
    return hardware;
}

/** Tries one display; on success fills @p egl, otherwise appends why to @p notes. */
bool tryCandidate(const Candidate& c, bool debug, EGLDisplay& display, EGLContext& context,
                  std::string& notes) {
    auto fail = [&](const std::string& what, EGLint error = eglGetError()) {
        notes += "  " + c.label + ": " + what + " (" + eglErrorName(error) + ")\n";
        if (display != EGL_NO_DISPLAY) eglTerminate(display);
        display = EGL_NO_DISPLAY;
        return false;
    };
    display = eglGetPlatformDisplayEXT(c.platform, c.nativeDisplay, nullptr);
    if (display == EGL_NO_DISPLAY) return fail("no display");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        display = EGL_NO_DISPLAY;
        return fail("eglInitialize failed");
    }
    // Without this, EGL hands out OpenGL ES contexts.
    if (!eglBindAPI(EGL_OPENGL_API)) return fail("no desktop OpenGL API");
    // The default surface type is "window"; ask for pbuffer-capable configs, which both
    // Mesa's surfaceless platform and NVIDIA's device platform offer.
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                    EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &configCount) || configCount == 0) {
        if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
            return fail("no OpenGL config");
        config = EGL_NO_CONFIG_KHR;
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     4,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG,
                                     debug ? EGL_TRUE : EGL_FALSE,
                                     EGL_NONE};
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) return fail("no OpenGL 4.5 core context");
    // Rendering goes to framebuffer objects only, so no surface is needed.
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        const EGLint error = eglGetError();  // before eglDestroyContext resets it
        eglDestroyContext(display, context);
        context = EGL_NO_CONTEXT;
        return fail("cannot make the context current without a surface", error);
    }
    if (epoxy_gl_version() < 45) {
        notes += "  " + c.label + ": context reports OpenGL " + std::to_string(epoxy_gl_version()) +
                 ", 4.5 needed\n";
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        context = EGL_NO_CONTEXT;
        eglTerminate(display);
        display = EGL_NO_DISPLAY;
        return false;
    }
    return true;
}

}  // namespace

bool HeadlessContext::defaultDebug() {
#ifdef GRATIN_GL_DEBUG_DEFAULT
    bool debug = true;
#else
    bool debug = false;
#endif
    if (const char* env = std::getenv("GRATIN_GL_DEBUG")) debug = std::strcmp(env, "0") != 0;
    return debug;
}

std::unique_ptr<HeadlessContext> HeadlessContext::create(Options options) {
    std::string notes;
    std::vector<Candidate> candidates = deviceCandidates(notes);
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
        candidates.push_back({"Mesa surfaceless", EGL_PLATFORM_SURFACELESS_MESA, nullptr});
    else
        notes += "  Mesa surfaceless platform: not offered by this EGL\n";

    // The device asked for goes first: by EGL's number, or the GPU of this process's index.
    auto first = candidates.end();
    if (const char* env = std::getenv("GRATIN_EGL_DEVICE")) {
        first = std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& c) {
            return c.eglIndex >= 0 && std::to_string(c.eglIndex) == env;
        });
        if (first == candidates.end())
            notes += std::string("  GRATIN_EGL_DEVICE=") + env + ": no such EGL device\n";
    } else if (const auto gpus = std::count_if(candidates.begin(), candidates.end(),
                                               [](const Candidate& c) { return c.gpu; });
               gpus > 1) {
        first = candidates.begin() + std::max(options.gpu, 0) % gpus;  // the GPUs come first
    }
    if (first != candidates.end()) std::rotate(candidates.begin(), first, first + 1);

    for (const Candidate& c : candidates) {
        EGLDisplay display = EGL_NO_DISPLAY;
        EGLContext context = EGL_NO_CONTEXT;
        if (!tryCandidate(c, options.debug, display, context, notes)) continue;
        std::unique_ptr<HeadlessContext> result(new HeadlessContext);
        result->m_egl = std::make_unique<Egl>(Egl{display, context});
        result->m_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        result->m_description = c.label + ", OpenGL " +
                                reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
                                result->m_renderer;
        if (options.debug) enableDebugOutput();
        return result;
    }
    throw Error("no OpenGL 4.5 core context could be created through EGL. Tried:\n" + notes +
                "Install Mesa's EGL and DRI drivers (libegl-mesa0, libgl1-mesa-dri) for llvmpipe, "
                "or a GPU driver with EGL support.");
}

HeadlessContext::~HeadlessContext() {
    if (!m_egl) return;
    // Released only when it is the current one: another API's may be (a window's, restored
    // by a Pipeline sharing its thread), and stays.
    if (eglGetCurrentContext() == m_egl->context)
        eglMakeCurrent(m_egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m_egl->display, m_egl->context);
    // No eglTerminate: EGL hands out one display per device, shared by every context on it, and
    // terminating it would break another HeadlessContext still alive on the same device.
}

void HeadlessContext::makeCurrent() {
    if (eglMakeCurrent(m_egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_egl->context) != EGL_TRUE)
        throw Error("cannot make the headless context current (" + eglErrorName(eglGetError()) +
                    "): another API's context is current on this thread? (a GLX window: "
                    "release it first)");
}

void HeadlessContext::releaseCurrent() {
    eglMakeCurrent(m_egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace gratin::gl
