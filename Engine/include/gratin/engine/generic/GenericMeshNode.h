#pragma once

#include <memory>
#include <optional>
#include <utility>

#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/engine/gl/Mesh.h"
#include "gratin/engine/gl/RenderTargets.h"
#include "gratin/engine/gl/SamplesQuery.h"

namespace gratin {

/**
 * @brief Base of the generic kinds that draw a triangle mesh (grid, object): the user's vertex,
 *        optional tessellation control and evaluation, optional geometry, and fragment
 *        shaders, the node's trackball camera, a depth test, and outputs that may form a
 *        g-buffer. Each kind supplies its mesh; the camera is GenericCameraNode's.
 *
 * Vertex header: `layout(location = 0) in vec3 inVertex`, `layout(location = 1) in vec3
 * inNormal`, `layout(location = 2) in vec2 inTexcoord`, `layout(location = 3) in vec3
 * inTangent`, then the camera (`uniform mat4 model, view, proj`, `uniform mat3 normalMatrix`),
 * the input samplers, parameters, time. Tessellation and geometry headers: the camera,
 * samplers, parameters, time (any of them may do the final projection; their layouts are the
 * user's). Fragment header: the outputs, samplers, parameters, time. Varyings between the
 * stages are the user's. With a tess-evaluation stage the triangles are drawn as patches of 3
 * vertices; a tess-control stage needs one.
 */
class GenericMeshNode : public GenericCameraNode {
public:
    /** @brief A vertex attribute the mesh brings besides the four fixed ones: the vertex header
     *         declares `layout(location = 4 + i) in float|vec2|vec3|vec4 NAME;`, and every
     *         stage's `uniform vec2 NAME_range;` (its smallest and largest value). */
    struct MeshAttribute {
        std::string name;  ///< a GLSL identifier (glslIdentifier() of the file's name)
        int components = 1;
        glm::vec2 range{0.f};
        bool operator==(const MeshAttribute&) const = default;
    };

    explicit GenericMeshNode(const NodeHandle& handle);

    std::vector<gl::ShaderStage> editableStages() const override;
    bool isOptionalStage(gl::ShaderStage stage) const override;
    std::string header(gl::ShaderStage stage) const override;
    std::string defaultSource(gl::ShaderStage stage) const override;
    std::vector<std::string> headerNames() const override {
        return {"inVertex", "inNormal", "inTexcoord",   "inTangent",   "model",
                "view",     "proj",     "normalMatrix", "viewportSize"};
    }

    void apply() override;
    void clean() override;
    bool releaseOutputs() override {
        m_targets.release();
        return true;
    }
    const gl::Texture2D* outputTexture(int port) const override { return m_targets.texture(port); }
    Size outputSize() const override { return m_targets.size(); }

    /** @brief The mesh's own attributes, in location order; none by default (the grid). */
    virtual std::vector<MeshAttribute> meshAttributes() const { return {}; }
    /** @brief Whether the last draw covered no pixel at all (the camera looks away from the
     *         mesh, or is inside it); false before the first draw. Asks the GPU (an occlusion
     *         query), so call it after the evaluation, not during it. */
    bool drewNothing() const;

protected:
    /** @brief The mesh to draw, (re)built when its settings changed; throws Error if none. A
     *         mesh whose attributes differ from the last one's invalidates the program. */
    virtual const gl::Mesh& mesh() = 0;
    /** @brief Drops the GPU mesh (clean()). */
    virtual void releaseMesh() = 0;
    std::vector<gl::ShaderSource> programSources() const override;
    std::optional<gl::ShaderMessage> stageSetError() const override;

private:
    gl::RenderTargets m_targets;
    gl::SamplesQuery m_drawn{gl::NoCreate};
};

}  // namespace gratin
