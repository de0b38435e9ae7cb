#include "gratin/engine/generic/GenericSplatNode.h"

#include <glm/vec2.hpp>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/generic/ShaderHeader.h"

namespace gratin {
namespace {}  // namespace

std::shared_ptr<NodeHandle> GenericSplatNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Splat";
    info.path = "Generic/";
    info.description = "Point sprites placed and shaded by your shaders, blended into the outputs.";
    info.help =
        "Draws 'count' splats (0 = one per output pixel). The vertex shader gets inVertex, the\n"
        "splat's pixel centre in [0, 1]^2 of the output, and sets gl_Position and gl_PointSize;\n"
        "outputSize and splatCount are given. An optional geometry shader may emit more points\n"
        "(paper Figure 8 emits three per splat). Outputs start at 0 and splats are blended:\n"
        "'add' sums them (histograms, densities), 'alpha' paints over, 'none' overwrites.";
    info.inputs = {"image"};
    info.outputs = {"splats"};
    return makeNodeHandle<GenericSplatNode>(std::move(info));
}

GenericSplatNode::GenericSplatNode(const NodeHandle& handle) : GenericNode(handle) {
    declareSetting(Setting::integer("count", 0, kMaxSplats)
                       .setLabel("Splats")
                       .setHelp("number of splats drawn; 0 draws one per output pixel")
                       .bindInteger([this] { return m_count; }, [this](int n) { setCount(n); }));
    setRenderSettings(defaultRenderSettings());
    for (gl::ShaderStage stage : editableStages()) setSource(stage, defaultSource(stage));
}

std::vector<gl::ShaderStage> GenericSplatNode::editableStages() const {
    return {gl::ShaderStage::Vertex, gl::ShaderStage::Geometry, gl::ShaderStage::Fragment};
}

std::string GenericSplatNode::header(gl::ShaderStage stage) const {
    const std::string common =
        samplerUniforms(inputNames()) + parameterUniforms(&parameters()) + timeUniforms();
    switch (stage) {
        case gl::ShaderStage::Vertex:
            return versionDirective(glslVersion()) +
                   "layout(location = 0) in vec2 inVertex;\n"
                   "uniform ivec2 outputSize;\nuniform int splatCount;\n" +
                   common;
        case gl::ShaderStage::Geometry:
            return versionDirective(glslVersion()) +
                   "uniform ivec2 outputSize;\nuniform int splatCount;\n" + common;
        case gl::ShaderStage::Fragment:
            return versionDirective(glslVersion()) + fragmentOutputs(outputNames()) + common;
        default:
            return {};
    }
}

std::string GenericSplatNode::defaultSource(gl::ShaderStage stage) const {
    if (stage == gl::ShaderStage::Vertex)
        return "out vec4 colour;\n"
               "void main() {\n"
               "    // One splat per pixel, where it comes from, with that pixel's colour.\n" +
               std::string(inputNames().empty()
                               ? "    colour = vec4(inVertex, 0.0, 1.0);\n"
                               : "    colour = texture(" + inputNames()[0] + ", inVertex);\n") +
               "    gl_PointSize = 1.0;\n"
               "    gl_Position = vec4(2.0 * inVertex - 1.0, 0.0, 1.0);\n"
               "}\n";
    if (stage == gl::ShaderStage::Fragment) {
        std::string body = "in vec4 colour;\nvoid main() {\n";
        for (const std::string& out : outputNames()) body += "    " + out + " = colour;\n";
        return body + "}\n";
    }
    return {};  // no geometry stage unless written
}

std::vector<gl::ShaderSource> GenericSplatNode::programSources() const {
    std::vector<gl::ShaderSource> sources{
        {gl::ShaderStage::Vertex,
         header(gl::ShaderStage::Vertex) + source(gl::ShaderStage::Vertex)}};
    if (hasCode(gl::ShaderStage::Geometry))
        sources.push_back({gl::ShaderStage::Geometry,
                           header(gl::ShaderStage::Geometry) + source(gl::ShaderStage::Geometry)});
    sources.push_back({gl::ShaderStage::Fragment,
                       header(gl::ShaderStage::Fragment) + source(gl::ShaderStage::Fragment)});
    return sources;
}

void GenericSplatNode::setCount(int count) {
    if (count < 0 || count > kMaxSplats)
        throw Error("count must be between 0 (one per pixel) and " + std::to_string(kMaxSplats) +
                    ", got " + std::to_string(count));
    if (count == m_count) return;
    m_count = count;
    markDirty();
}

RenderSettings GenericSplatNode::defaultRenderSettings() const {
    RenderSettings settings;
    settings.blend = Blend::Add;  // splats add up: counts, histograms, densities
    return settings;
}

void GenericSplatNode::apply() {
    const Size size = resolveOutputSize();
    m_targets.ensure(size, outputCount(), false, outputFormat());
    prepareTargets(m_targets, true);
    const int splats = m_count > 0 ? m_count : size.width * size.height;
    if (!m_vao || splats != m_splats || size != m_splatGrid) {
        // Splat i sits at the centre of pixel i of the output, row by row (wrapping when there
        // are more splats than pixels).
        std::vector<glm::vec2> positions(static_cast<std::size_t>(splats));
        for (int i = 0; i < splats; ++i) {
            const int pixel = i % (size.width * size.height);
            positions[std::size_t(i)] = {(float(pixel % size.width) + 0.5f) / float(size.width),
                                         (float(pixel / size.width) + 0.5f) / float(size.height)};
        }
        m_vao = gl::VertexArray();
        m_positions = gl::Buffer(positions.size() * sizeof(glm::vec2), positions.data(), 0);
        glVertexArrayVertexBuffer(m_vao.id(), 0, m_positions.id(), 0, GLsizei(sizeof(glm::vec2)));
        glVertexArrayAttribFormat(m_vao.id(), 0, 2, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(m_vao.id(), 0, 0);
        glEnableVertexArrayAttrib(m_vao.id(), 0);
        m_splats = splats;
        m_splatGrid = size;
    }
    const gl::Program* program = ensureProgram();
    if (!program) return;
    program->setUniform("outputSize", glm::ivec2(size.width, size.height));
    program->setUniform("splatCount", splats);
    m_targets.bind();
    glDisable(GL_DEPTH_TEST);
    gl::applyBlend(renderSettings().blend);
    glEnable(GL_PROGRAM_POINT_SIZE);
    program->use();
    bindInputsAndParameters(*program);
    m_vao.bind();
    glDrawArrays(GL_POINTS, 0, splats);
    glDisable(GL_BLEND);
    glDisable(GL_PROGRAM_POINT_SIZE);
}

void GenericSplatNode::clean() {
    m_targets.release();
    m_vao = gl::VertexArray(gl::NoCreate);
    m_positions = gl::Buffer(gl::NoCreate);
    m_splats = 0;
    m_splatGrid = {};
    GenericNode::clean();
}

}  // namespace gratin
