#include "gratin/engine/gl/Mesh.h"

#include <algorithm>

#include "gratin/engine/core/Error.h"

namespace gratin::gl {
namespace {

template <class T>
Buffer attribute(const VertexArray& vao, GLuint location, const std::vector<T>& values,
                 GLint components, GLsizei stride = GLsizei(sizeof(T))) {
    Buffer buffer(values.size() * sizeof(T), values.data(), 0);
    glVertexArrayVertexBuffer(vao.id(), location, buffer.id(), 0, stride);
    glVertexArrayAttribFormat(vao.id(), location, components, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao.id(), location, location);
    glEnableVertexArrayAttrib(vao.id(), location);
    return buffer;
}

}  // namespace

Mesh::Mesh(const MeshData& data)
    : m_vertexCount(data.positions.size()), m_indexCount(data.indices.size()) {
    checkMesh(data);
    m_positions = attribute(m_vao, kPositionLocation, data.positions, 3);
    // Missing attributes read as constants: normal +z, texture coordinates 0.
    if (!data.normals.empty()) m_normals = attribute(m_vao, kNormalLocation, data.normals, 3);
    if (!data.texcoords.empty())
        m_texcoords = attribute(m_vao, kTexcoordLocation, data.texcoords, 2);
    if (!data.tangents.empty()) m_tangents = attribute(m_vao, kTangentLocation, data.tangents, 3);
    if (data.attributes.size() > kMaxAttributes)
        throw Error("a mesh has at most " + std::to_string(kMaxAttributes) +
                    " vertex attributes besides positions, normals, texture coordinates and "
                    "tangents, not " +
                    std::to_string(data.attributes.size()));
    for (std::size_t i = 0; i < data.attributes.size(); ++i) {
        const VertexAttribute& a = data.attributes[i];
        m_attributes.push_back(attribute(m_vao, kFirstAttributeLocation + GLuint(i), a.values,
                                         a.components, GLsizei(sizeof(float)) * a.components));
    }
    m_indices = Buffer(data.indices.size() * sizeof(std::uint32_t), data.indices.data(), 0);
    glVertexArrayElementBuffer(m_vao.id(), m_indices.id());
}

std::size_t Mesh::gpuBytes() const {
    std::size_t bytes = m_positions.size() + m_normals.size() + m_texcoords.size() +
                        m_tangents.size() + m_indices.size();
    for (const Buffer& attribute : m_attributes) bytes += attribute.size();
    return bytes;
}

void Mesh::draw() const {
    drawElements(GL_TRIANGLES);
}

void Mesh::drawPatches() const {
    glPatchParameteri(GL_PATCH_VERTICES, 3);
    drawElements(GL_PATCHES);
}

void Mesh::drawElements(GLenum mode) const {
    m_vao.bind();
    // A missing attribute reads the context's current value, which is not part of the vertex
    // array: set it for every draw.
    if (!m_normals) glVertexAttrib3f(kNormalLocation, 0.f, 0.f, 1.f);
    if (!m_texcoords) glVertexAttrib2f(kTexcoordLocation, 0.f, 0.f);
    if (!m_tangents) glVertexAttrib3f(kTangentLocation, 1.f, 0.f, 0.f);
    glDrawElements(mode, GLsizei(m_indexCount), GL_UNSIGNED_INT, nullptr);
}

}  // namespace gratin::gl
