#pragma once

#include <cstdint>
#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <utility>
#include <vector>

namespace gratin {

/** @brief A named per-vertex data array of a mesh (a molecule's charge, a scan's confidence,
 *         colours): 1 to 4 floats per vertex, which the object node gives its vertex shader. */
struct VertexAttribute {
    std::string name;  ///< as the file names it
    int components = 1;
    std::vector<float> values;  ///< components per vertex, vertex after vertex
    glm::vec2 range{0.f};       ///< the smallest and largest value of every component
};

/** @brief Triangle mesh data on the CPU: what readers produce and gl::Mesh uploads (no GL here). */
struct MeshData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;    ///< empty or one per position
    std::vector<glm::vec2> texcoords;  ///< empty or one per position
    std::vector<glm::vec3>
        tangents;  ///< empty or one per position (unit, orthogonal to the normal)
    std::vector<std::uint32_t> indices;       ///< three per triangle
    std::vector<VertexAttribute> attributes;  ///< the file's other per-vertex arrays
};

/** @brief The range of @p values (NaNs skipped); (0, 0) when there is none. */
glm::vec2 valueRange(const std::vector<float>& values);

/** @brief Throws Error unless @p mesh can be drawn: vertices and whole triangles, attributes one
 *         per vertex or none, and indices that name vertices. */
void checkMesh(const MeshData& mesh);

/**
 * @brief Fills @p mesh.normals: the sum of the normals of the triangles around each vertex,
 *        weighted by their areas (the cross product's length), normalised. The triangles'
 *        orientation is trusted (scans and CAD exports keep it consistent); a vertex of no
 *        triangle gets +z. Indices must be valid (checkMesh).
 */
void computeNormals(MeshData& mesh);

/**
 * @brief Fills @p mesh.tangents (normals needed): with texture coordinates, the direction of
 *        increasing u on the surface (per triangle from its uv derivatives, summed at the
 *        vertices, made orthogonal to the normal); without them, or where uv is degenerate,
 *        any unit vector orthogonal to the normal.
 */
void computeTangents(MeshData& mesh);

/** @brief The axis-aligned bounds of the positions; {0, 0} for an empty mesh. */
inline std::pair<glm::vec3, glm::vec3> bounds(const MeshData& mesh) {
    if (mesh.positions.empty()) return {glm::vec3(0.f), glm::vec3(0.f)};
    glm::vec3 lo = mesh.positions.front(), hi = lo;
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return {lo, hi};
}

}  // namespace gratin
