#pragma once

#include "gratin/engine/gl/GlObject.h"

namespace gratin::gl {

struct VertexArrayTraits {
    static constexpr GlObjectKind kind = GlObjectKind::VertexArray;
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};

/** @brief A vertex array object (not shared between contexts, so owned per drawing user). */
class VertexArray : public GlObject<VertexArrayTraits> {
public:
    explicit VertexArray(NoCreateT) noexcept : GlObject(NoCreate) {}
    VertexArray() : GlObject(create()) {}
    VertexArray(VertexArray&&) noexcept = default;
    VertexArray& operator=(VertexArray&&) noexcept = default;
    void bind() const { glBindVertexArray(id()); }

private:
    static GLuint create() {
        GLuint id = 0;
        glCreateVertexArrays(1, &id);
        return id;
    }
};

}  // namespace gratin::gl
