#pragma once

#include <memory>

#include "gratin/engine/generic/GenericMeshNode.h"

namespace gratin {

/**
 * @brief The generic grid node (paper Figure 7): a planar grid over [-1, 1]^2 (z = 0) of the
 *        chosen resolution, drawn by GenericMeshNode (height fields, terrain).
 */
class GenericGridNode final : public GenericMeshNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.grid";
    static constexpr int kVersion = 1;
    static constexpr int kMaxResolution = 4096;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit GenericGridNode(const NodeHandle& handle);

    int resolution() const { return m_resolution; }
    /** @brief Quads per side, 1 to kMaxResolution (throws Error otherwise). */
    void setResolution(int quadsPerSide);
    /** @brief The flat grid's square; a displacement in the shaders is not known here. */
    std::optional<std::pair<glm::vec3, glm::vec3>> sceneBounds() const override {
        return std::pair{glm::vec3(-1.f, -1.f, 0.f), glm::vec3(1.f, 1.f, 0.f)};
    }

protected:
    const gl::Mesh& mesh() override;
    void releaseMesh() override { m_mesh.reset(); }

private:
    int m_resolution = 64;
    std::unique_ptr<gl::Mesh> m_mesh;
    int m_meshResolution = 0;
};

/** @brief A grid of @p quadsPerSide^2 quads over [-1, 1]^2 at z = 0, normals +z, texcoords [0, 1].
 */
gl::MeshData makeGrid(int quadsPerSide);

}  // namespace gratin
