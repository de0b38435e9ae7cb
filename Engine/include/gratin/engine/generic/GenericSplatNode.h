#pragma once

#include <memory>

#include "gratin/engine/generic/GenericNode.h"
#include "gratin/engine/gl/Buffer.h"
#include "gratin/engine/gl/RenderTargets.h"
#include "gratin/engine/gl/VertexArray.h"

namespace gratin {

/**
 * @brief The generic splat node (paper Figure 8): point sprites positioned, sized and shaded by
 *        the user's vertex, optional geometry, and fragment shaders, blended into the outputs.
 *        By default one splat per output pixel.
 *
 * Vertex header: `layout(location = 0) in vec2 inVertex` (the splat's pixel centre in [0, 1]^2
 * of the output, row by row), `uniform ivec2 outputSize`, `uniform int splatCount`, the input
 * samplers, parameters and time; the vertex shader sets gl_Position (and gl_PointSize). A
 * geometry stage is used when its code is not empty (declare its layouts yourself). Fragment
 * header: the outputs, samplers, parameters, time. Outputs are cleared to the clear colour, then
 * splats are blended: `add` by default (counts, histograms), else as RenderSettings says.
 */
class GenericSplatNode final : public GenericNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.splat";
    static constexpr int kVersion = 1;
    static constexpr int kMaxSplats = 1 << 26;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit GenericSplatNode(const NodeHandle& handle);

    std::vector<gl::ShaderStage> editableStages() const override;
    std::string header(gl::ShaderStage stage) const override;
    std::string defaultSource(gl::ShaderStage stage) const override;

    /** @brief Number of splats; 0 (the default) = one per output pixel. */
    int count() const { return m_count; }
    void setCount(int count);

    void apply() override;
    void clean() override;
    bool releaseOutputs() override {
        m_targets.release();
        return true;
    }
    const gl::Texture2D* outputTexture(int port) const override { return m_targets.texture(port); }
    Size outputSize() const override { return m_targets.size(); }

protected:
    std::vector<gl::ShaderSource> programSources() const override;
    RenderSettings defaultRenderSettings() const override;

private:
    int m_count = 0;
    gl::RenderTargets m_targets;
    gl::VertexArray m_vao{gl::NoCreate};
    gl::Buffer m_positions{gl::NoCreate};
    int m_splats = 0;  // splats in m_positions
    Size m_splatGrid;  // the output size they were laid out for
};

}  // namespace gratin
