#include "gratin/engine/gl/TextureMemory.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin::gl {
namespace {

std::atomic<std::size_t> liveBytes{0};
std::atomic<std::size_t> peakBytes{0};

std::mutex& budgetMutex() {
    static std::mutex mutex;
    return mutex;
}
std::optional<std::optional<std::size_t>>& chosenBudget() {  // outer: set by the user or not
    static std::optional<std::optional<std::size_t>> budget;
    return budget;
}

std::size_t texelBytes(GLenum format) {
    switch (format) {
        case GL_R8:
            return 1;
        case GL_R16F:
        case GL_RG8:
            return 2;
        case GL_R32F:
        case GL_RG16F:
        case GL_RGBA8:
        case GL_SRGB8_ALPHA8:
        case GL_DEPTH_COMPONENT32F:
        case GL_DEPTH_COMPONENT24:
        case GL_R32I:
        case GL_R32UI:
            return 4;
        case GL_RG32F:
        case GL_RGBA16F:
        case GL_RGBA16:
            return 8;
        case GL_RGB32F:
            return 12;
        default:
            return 16;  // RGBA32F, and the widest for formats not listed
    }
}

/** The memory this process may use: the machine's, or less under a cgroup (a container, a batch
 *  job's allocation), where the OOM killer acts at the cgroup's limit. */
std::optional<std::size_t> usableMemory() {
    std::optional<std::size_t> memory;
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && pageSize > 0) memory = std::size_t(pages) * std::size_t(pageSize);
    for (const char* limitFile : {"/sys/fs/cgroup/memory.max",  // cgroup v2
                                  "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
        std::ifstream in(limitFile);
        unsigned long long limit = 0;
        if (in >> limit && limit > 0 && (!memory || limit < *memory)) memory = std::size_t(limit);
    }
    return memory;
}

std::optional<std::size_t> defaultBudget() {
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string name = renderer ? renderer : "";
    if (name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos) {
        const auto memory = usableMemory();
        return memory ? std::optional(*memory / 2) : std::nullopt;
    }
    if (epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) {
        GLint kilobytes = 0;
        glGetIntegerv(0x9048 /* GPU_MEMORY_INFO_TOTAL_AVAILABLE_MEMORY_NVX */, &kilobytes);
        if (kilobytes > 0) return std::size_t(kilobytes) * 1024;
    }
    return std::nullopt;
}

}  // namespace

std::size_t textureBytes(int width, int height, int depth, GLenum internalFormat, int levels) {
    std::size_t total = 0;
    for (int level = 0; level < levels; ++level)
        total += std::size_t(std::max(1, width >> level)) *
                 std::size_t(std::max(1, height >> level)) *
                 std::size_t(std::max(1, depth >> level)) * texelBytes(internalFormat);
    return total;
}

std::size_t liveTextureBytes() {
    return liveBytes.load();
}

std::size_t peakTextureBytes() {
    return peakBytes.load();
}

void resetPeakTextureBytes() {
    peakBytes = liveBytes.load();
}

void setTextureBudget(std::optional<std::size_t> bytes) {
    std::lock_guard lock(budgetMutex());
    if (bytes)
        chosenBudget() = bytes;
    else
        chosenBudget().reset();
}

std::optional<std::size_t> textureBudget() {
    std::lock_guard lock(budgetMutex());
    if (!chosenBudget()) chosenBudget() = defaultBudget();
    return *chosenBudget();
}

std::optional<std::size_t> parseByteSize(const std::string& text) {
    if (text.empty()) return std::nullopt;
    std::size_t unit = 1;
    std::string number = text;
    switch (text.back()) {
        case 'K':
        case 'k':
            unit = std::size_t(1) << 10;
            break;
        case 'M':
        case 'm':
            unit = std::size_t(1) << 20;
            break;
        case 'G':
        case 'g':
            unit = std::size_t(1) << 30;
            break;
        case 'T':
        case 't':
            unit = std::size_t(1) << 40;
            break;
    }
    if (unit != 1) number.pop_back();
    double value = 0.0;
    if (!parseDouble(number.c_str(), value) || !(value * double(unit) >= 1.0) ||
        value * double(unit) > 1e18)
        return std::nullopt;  // not a number, less than a byte, or more than any machine has
    return std::size_t(std::llround(value * double(unit)));
}

TextureReservation::TextureReservation(std::size_t bytes, const std::string& what) {
    const auto budget = textureBudget();
    // Checked and added in one step: two threads (two contexts) cannot both pass.
    std::size_t held = liveBytes.load();
    do {
        if (budget && (bytes > *budget || held > *budget - bytes))
            throw Error("cannot allocate " + formatBytes(bytes) + " for " + what + ": " +
                        formatBytes(held) + " of textures are held already, and the budget is " +
                        formatBytes(*budget) +
                        " (smaller outputs, fewer nodes, or gratin render --memory-budget)");
    } while (!liveBytes.compare_exchange_weak(held, held + bytes));
    m_bytes = bytes;
    std::size_t peak = peakBytes.load();
    while (held + bytes > peak && !peakBytes.compare_exchange_weak(peak, held + bytes)) {
    }
}

TextureReservation& TextureReservation::operator=(TextureReservation&& other) noexcept {
    if (this != &other) {
        liveBytes -= m_bytes;
        m_bytes = std::exchange(other.m_bytes, 0);
    }
    return *this;
}

TextureReservation::~TextureReservation() {
    liveBytes -= m_bytes;
}

void clearGlErrors() {
    for (int i = 0; i < 32 && glGetError() != GL_NO_ERROR; ++i) {
    }
}

void checkAllocation(std::size_t bytes, const std::string& what) {
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        throw Error("the GPU could not allocate " + formatBytes(bytes) + " for " + what + " (" +
                    (error == GL_OUT_OF_MEMORY ? std::string("GL_OUT_OF_MEMORY")
                                               : "GL error " + std::to_string(error)) +
                    ")");
}

}  // namespace gratin::gl
