#pragma once

#include <cstdint>
#include <vector>

#include "gratin/engine/core/MeshData.h"
#include "gratin/engine/gl/Buffer.h"
#include "gratin/engine/gl/VertexArray.h"

namespace gratin::gl {

using gratin::MeshData;

/**
 * @brief A triangle mesh on the GPU: one vertex buffer per attribute and an index buffer in a
 *        vertex array, with the attribute locations generic object nodes declare:
 *        0 position (vec3), 1 normal (vec3), 2 texture coordinates (vec2), 3 tangent (vec3),
 *        then the data's own attributes (MeshData::attributes) from location 4.
 */
class Mesh {
public:
    /** @brief Uploads @p data (throws Error for inconsistent sizes or out-of-range indices). */
    explicit Mesh(const MeshData& data);

    static constexpr GLuint kPositionLocation = 0;
    static constexpr GLuint kNormalLocation = 1;
    static constexpr GLuint kTexcoordLocation = 2;
    static constexpr GLuint kTangentLocation = 3;
    /** @brief The data's vertex attributes follow, one location each, in their order. */
    static constexpr GLuint kFirstAttributeLocation = 4;
    /** @brief At most this many (GL guarantees 16 locations). */
    static constexpr std::size_t kMaxAttributes = 12;

    std::size_t vertexCount() const { return m_vertexCount; }
    std::size_t triangleCount() const { return m_indexCount / 3; }
    /** @brief Bytes of GPU memory its buffers hold (vertex data and 32-bit indices). */
    std::size_t gpuBytes() const;
    /** @brief Draws every triangle with the program and framebuffer currently bound. */
    void draw() const;
    /** @brief Draws every triangle as a patch of 3 vertices, for a program with tessellation
     *         stages. */
    void drawPatches() const;

private:
    void drawElements(GLenum mode) const;

    VertexArray m_vao;
    Buffer m_positions{NoCreate}, m_normals{NoCreate}, m_texcoords{NoCreate}, m_tangents{NoCreate},
        m_indices{NoCreate};
    std::vector<Buffer> m_attributes;
    std::size_t m_vertexCount = 0;
    std::size_t m_indexCount = 0;
};

}  // namespace gratin::gl
