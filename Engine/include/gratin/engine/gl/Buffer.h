#pragma once

#include <cstddef>

#include "gratin/engine/gl/GlObject.h"

namespace gratin::gl {

struct BufferTraits {
    static constexpr GlObjectKind kind = GlObjectKind::Buffer;
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};

/** @brief An immutable-storage buffer object (vertex, index or uniform data). */
class Buffer : public GlObject<BufferTraits> {
public:
    explicit Buffer(NoCreateT) noexcept : GlObject(NoCreate) {}
    /** @brief Allocates @p size bytes, initialised from @p data when given. */
    Buffer(std::size_t size, const void* data, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT)
        : GlObject(create()), m_size(size) {
        glNamedBufferStorage(id(), GLsizeiptr(size), data, flags);
    }
    Buffer(Buffer&&) noexcept = default;
    Buffer& operator=(Buffer&&) noexcept = default;
    std::size_t size() const { return m_size; }

private:
    static GLuint create() {
        GLuint id = 0;
        glCreateBuffers(1, &id);
        return id;
    }
    std::size_t m_size = 0;
};

}  // namespace gratin::gl
