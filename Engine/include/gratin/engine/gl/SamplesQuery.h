#pragma once

#include <optional>

#include "gratin/engine/gl/GlObject.h"

namespace gratin::gl {

struct QueryTraits {
    static constexpr GlObjectKind kind = GlObjectKind::Query;
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

/**
 * @brief Whether any fragment of the draws between begin() and end() passed (GL's
 *        ANY_SAMPLES_PASSED): a mesh node draws nothing when its camera looks away from the
 *        mesh. The answer is read only when asked, so the draw never waits for it.
 */
class SamplesQuery : public GlObject<QueryTraits> {
public:
    explicit SamplesQuery(NoCreateT) noexcept : GlObject(NoCreate) {}
    SamplesQuery() : GlObject(create()) {}
    SamplesQuery(SamplesQuery&&) noexcept = default;
    SamplesQuery& operator=(SamplesQuery&&) noexcept = default;

    void begin() { glBeginQuery(GL_ANY_SAMPLES_PASSED, id()); }
    void end() {
        glEndQuery(GL_ANY_SAMPLES_PASSED);
        m_ended = true;
    }
    /** @brief nullopt before the first end(); waits for the GPU when it has not answered. */
    std::optional<bool> anySamplesPassed() const {
        if (!m_ended) return std::nullopt;
        GLuint passed = 0;
        glGetQueryObjectuiv(id(), GL_QUERY_RESULT, &passed);
        return passed != 0;
    }

private:
    static GLuint create() {
        GLuint id = 0;
        glCreateQueries(GL_ANY_SAMPLES_PASSED, 1, &id);
        return id;
    }
    bool m_ended = false;
};

}  // namespace gratin::gl
