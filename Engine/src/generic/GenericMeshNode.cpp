#include "gratin/engine/generic/GenericMeshNode.h"

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/generic/ShaderHeader.h"

namespace gratin {

GenericMeshNode::GenericMeshNode(const NodeHandle& handle) : GenericCameraNode(handle) {}

std::vector<gl::ShaderStage> GenericMeshNode::editableStages() const {
    return {gl::ShaderStage::Vertex, gl::ShaderStage::TessControl, gl::ShaderStage::TessEvaluation,
            gl::ShaderStage::Geometry, gl::ShaderStage::Fragment};
}

bool GenericMeshNode::isOptionalStage(gl::ShaderStage stage) const {
    return stage != gl::ShaderStage::Vertex && stage != gl::ShaderStage::Fragment;
}

std::string GenericMeshNode::header(gl::ShaderStage stage) const {
    // The mesh's own attributes: their ranges for every stage, the attributes for the vertex one.
    const std::vector<MeshAttribute> own = meshAttributes();
    std::string ranges, attributes;
    for (std::size_t i = 0; i < own.size(); ++i) {
        const char* type[] = {"float", "vec2", "vec3", "vec4"};
        ranges += "uniform vec2 " + own[i].name + "_range;\n";
        attributes += "layout(location = " + std::to_string(gl::Mesh::kFirstAttributeLocation + i) +
                      ") in " + type[std::clamp(own[i].components, 1, 4) - 1] + " " + own[i].name +
                      ";\n";
    }
    const std::string common =
        samplerUniforms(inputNames()) + parameterUniforms(&parameters()) + timeUniforms() + ranges;
    // Any stage before the fragment one may do the final projection: all see the camera, and
    // the output's size in pixels (for screen-space tessellation levels).
    const std::string camera =
        "uniform mat4 model;\nuniform mat4 view;\nuniform mat4 proj;\nuniform mat3 normalMatrix;\n"
        "uniform vec2 viewportSize;\n";
    switch (stage) {
        case gl::ShaderStage::Vertex:
            return versionDirective(glslVersion()) +
                   "layout(location = 0) in vec3 inVertex;\n"
                   "layout(location = 1) in vec3 inNormal;\n"
                   "layout(location = 2) in vec2 inTexcoord;\n"
                   "layout(location = 3) in vec3 inTangent;\n" +
                   attributes + camera + common;
        case gl::ShaderStage::TessControl:
        case gl::ShaderStage::TessEvaluation:
        case gl::ShaderStage::Geometry:
            return versionDirective(glslVersion()) + camera + common;
        case gl::ShaderStage::Fragment:
            return versionDirective(glslVersion()) + fragmentOutputs(outputNames()) + common;
    }
    return {};
}

std::string GenericMeshNode::defaultSource(gl::ShaderStage stage) const {
    if (stage == gl::ShaderStage::Vertex)
        return "out vec3 normalV;\n"
               "out vec2 uv;\n"
               "void main() {\n"
               "    normalV = normalMatrix * inNormal;\n"
               "    uv = inTexcoord;\n"
               "    gl_Position = proj * view * model * vec4(inVertex, 1.0);\n"
               "}\n";
    if (stage != gl::ShaderStage::Fragment) return {};
    std::string body = "in vec3 normalV;\nin vec2 uv;\nvoid main() {\n";
    for (const std::string& out : outputNames())
        body += "    " + out + " = vec4(normalize(normalV) * 0.5 + 0.5, 1.0);\n";
    return body + "}\n";
}

std::vector<gl::ShaderSource> GenericMeshNode::programSources() const {
    std::vector<gl::ShaderSource> sources;
    for (gl::ShaderStage stage : editableStages())
        if (!isOptionalStage(stage) || hasCode(stage))
            sources.push_back({stage, header(stage) + source(stage)});
    return sources;
}

std::optional<gl::ShaderMessage> GenericMeshNode::stageSetError() const {
    // Drivers differ here (some link, some do not): say it the same way everywhere.
    if (hasCode(gl::ShaderStage::TessControl) && !hasCode(gl::ShaderStage::TessEvaluation))
        return gl::ShaderMessage{
            .stage = gl::ShaderStage::TessControl,
            .text =
                "a tess-control shader needs a tess-evaluation shader: write one, or empty "
                "the tess-control stage"};
    return std::nullopt;
}

void GenericMeshNode::apply() {
    const Size size = resolveOutputSize();
    m_targets.ensure(size, outputCount(), true, outputFormat());
    prepareTargets(m_targets, true);
    const gl::Mesh& shape = mesh();
    const gl::Program* program = ensureProgram();
    if (!program) return;
    const glm::mat4 model(1.f);
    const glm::mat4 view = camera().view();
    const glm::mat4 proj = camera().projection(float(size.width) / float(size.height));
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(view * model));
    program->setUniform("model", model);
    program->setUniform("view", view);
    program->setUniform("proj", proj);
    program->setUniform("normalMatrix", normalMatrix);
    program->setUniform("viewportSize", glm::vec2(float(size.width), float(size.height)));
    for (const MeshAttribute& a : meshAttributes()) program->setUniform(a.name + "_range", a.range);
    m_targets.bind();
    gl::applyDepthTest(renderSettings().depth);
    gl::applyBlend(renderSettings().blend);
    program->use();
    bindInputsAndParameters(*program);
    // The program in use decides, not the current code: it may be the last one that compiled.
    const auto& stages = programStages();
    if (!m_drawn) m_drawn = gl::SamplesQuery();
    m_drawn.begin();
    if (std::find(stages.begin(), stages.end(), gl::ShaderStage::TessEvaluation) != stages.end())
        shape.drawPatches();
    else
        shape.draw();
    m_drawn.end();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
}

bool GenericMeshNode::drewNothing() const {
    return m_drawn && m_drawn.anySamplesPassed() == false;
}

void GenericMeshNode::clean() {
    releaseMesh();
    m_targets.release();
    m_drawn = gl::SamplesQuery(gl::NoCreate);
    GenericNode::clean();
}

}  // namespace gratin
