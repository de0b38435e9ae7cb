#pragma once

#include <memory>

#include "gratin/engine/Camera.h"
#include "gratin/engine/GenericNode.h"
#include "gratin/engine/gl/Mesh.h"
#include "gratin/engine/gl/RenderTargets.h"

namespace gratin {

/**
 * @brief The generic grid node (paper Figure 7): a planar grid over [-1, 1]^2 (z = 0) of the
 *        chosen resolution, drawn with the user's vertex and fragment shaders through the node's
 *        trackball camera, with a depth buffer. Several outputs form a g-buffer.
 *
 * Vertex header: `layout(location = 0) in vec3 inVertex`, `layout(location = 1) in vec3
 * inNormal`, `layout(location = 2) in vec2 inTexcoord`, `uniform mat4 model, view, proj`,
 * `uniform mat3 normalMatrix`, the input samplers, parameters, time. Fragment header: the
 * outputs, samplers, parameters, time. Varyings between the stages are the user's.
 */
class GenericGridNode final : public GenericNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.grid";
    static constexpr int kVersion = 1;
    static constexpr int kMaxResolution = 4096;
    static std::unique_ptr<NodeHandle> makeHandle();

    explicit GenericGridNode(const NodeHandle& handle);

    std::vector<gl::ShaderStage> editableStages() const override;
    std::string header(gl::ShaderStage stage) const override;
    std::string defaultSource(gl::ShaderStage stage) const override;

    const Camera& camera() const { return m_camera; }
    void setCamera(const Camera& camera);
    int resolution() const { return m_resolution; }
    /** @brief Quads per side, 1 to kMaxResolution (throws Error otherwise). */
    void setResolution(int quadsPerSide);

    void apply() override;
    void clean() override;
    const gl::Texture2D* outputTexture(int port) const override { return m_targets.texture(port); }
    Size outputSize() const override { return m_targets.size(); }

protected:
    std::vector<gl::ShaderSource> programSources() const override;
    std::vector<std::string> kindSettingAttributes() const override { return {"resolution", "camera"}; }
    void writeKindSettings(pugi::xml_node& settings) const override;
    void readKindSettings(const pugi::xml_node& settings, const SettingsContext& context) override;

private:
    Camera m_camera;
    int m_resolution = 64;
    std::unique_ptr<gl::Mesh> m_mesh;
    int m_meshResolution = 0;
    gl::RenderTargets m_targets;
};

/** @brief A grid of @p quadsPerSide^2 quads over [-1, 1]^2 at z = 0, normals +z, texcoords [0, 1]. */
gl::MeshData makeGrid(int quadsPerSide);

}  // namespace gratin
