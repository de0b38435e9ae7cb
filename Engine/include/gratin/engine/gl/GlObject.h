#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace gratin::gl {

/** @brief Tag for constructors that create no GL object (members built later, or no context yet).
 */
struct NoCreateT {
    explicit constexpr NoCreateT() = default;
};
inline constexpr NoCreateT NoCreate{};

/** @brief True when the calling thread has a current GL context (EGL or GLX). */
bool hasCurrentContext();
/** @brief What a GL object does when it dies after its context: nothing to delete (the driver
 *         freed it with the context), a warning in the log once, instead of a call into GL
 *         without a context (which aborts inside libepoxy). */
void reportObjectWithoutContext();

/** @brief The kinds of GL object the wrappers own. */
enum class GlObjectKind { Texture, Program, Framebuffer, Buffer, VertexArray, Query };
inline constexpr int kGlObjectKinds = 6;

/** @brief GL objects of @p kind owned by wrappers now, in the whole process: what leak tests
 *         compare before and after (a texture per output, a program per node...). */
long liveGlObjects(GlObjectKind kind);
/** @brief Every kind's liveGlObjects(), added. */
long liveGlObjects();
/** @brief Counts one more (@p delta = 1) or one less (-1) live object (GlObject does). */
void countGlObject(GlObjectKind kind, int delta);

/**
 * @brief Move-only owner of one GL object name. @p Traits provides `static void destroy(GLuint)`.
 *        A move empties the source, so each name is deleted exactly once. @p Traits::kind
 *        is what the object counts as (liveGlObjects()).
 */
template <class Traits>
class GlObject {
public:
    explicit GlObject(NoCreateT) noexcept {}
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    GlObject(GlObject&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            m_id = std::exchange(other.m_id, 0);
        }
        return *this;
    }
    ~GlObject() { reset(); }

    GLuint id() const { return m_id; }
    explicit operator bool() const { return m_id != 0; }

    /** @brief Gives up ownership without deleting the GL object. */
    GLuint release() {
        if (m_id != 0) countGlObject(Traits::kind, -1);
        return std::exchange(m_id, 0);
    }

protected:
    explicit GlObject(GLuint id) noexcept : m_id(id) {
        if (m_id != 0) countGlObject(Traits::kind, 1);
    }
    void reset() {
        if (m_id != 0) {
            if (hasCurrentContext())
                Traits::destroy(m_id);
            else
                reportObjectWithoutContext();
            countGlObject(Traits::kind, -1);
        }
        m_id = 0;
    }

private:
    GLuint m_id = 0;
};

}  // namespace gratin::gl
