#include "gratin/engine/GenericGridNode.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "XmlValues.h"
#include "gratin/engine/Error.h"
#include "gratin/engine/ShaderHeader.h"

namespace gratin {

gl::MeshData makeGrid(int n) {
    gl::MeshData grid;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const glm::vec2 uv(float(i) / float(n), float(j) / float(n));
            grid.positions.emplace_back(2.f * uv - 1.f, 0.f);
            grid.normals.emplace_back(0.f, 0.f, 1.f);
            grid.texcoords.push_back(uv);
        }
    auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            for (std::uint32_t v : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
                grid.indices.push_back(v);
    return grid;
}

std::unique_ptr<NodeHandle> GenericGridNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Grid";
    info.path = "Generic/";
    info.description = "A planar grid drawn with your vertex and fragment shaders (height fields).";
    info.help =
        "A grid over [-1, 1]^2 at z = 0 ('resolution' quads per side) is drawn through the node's\n"
        "camera with a depth test. Displace its vertices in the vertex shader (inVertex,\n"
        "inNormal, inTexcoord; model, view, proj, normalMatrix are set), shade in the fragment\n"
        "shader; several outputs make a g-buffer. The camera is saved with the node.";
    info.inputs = {};
    info.outputs = {"color"};
    return makeNodeHandle<GenericGridNode>(std::move(info));
}

GenericGridNode::GenericGridNode(const NodeHandle& handle) : GenericNode(handle) {
    for (gl::ShaderStage stage : editableStages()) setSource(stage, defaultSource(stage));
}

std::vector<gl::ShaderStage> GenericGridNode::editableStages() const {
    return {gl::ShaderStage::Vertex, gl::ShaderStage::Fragment};
}

std::string GenericGridNode::header(gl::ShaderStage stage) const {
    const std::string common = samplerUniforms(inputNames()) + parameterUniforms(&parameters()) + timeUniforms();
    if (stage == gl::ShaderStage::Vertex)
        return versionDirective(glslVersion()) +
               "layout(location = 0) in vec3 inVertex;\n"
               "layout(location = 1) in vec3 inNormal;\n"
               "layout(location = 2) in vec2 inTexcoord;\n"
               "uniform mat4 model;\nuniform mat4 view;\nuniform mat4 proj;\nuniform mat3 normalMatrix;\n" + common;
    if (stage == gl::ShaderStage::Fragment) return versionDirective(glslVersion()) + fragmentOutputs(outputNames()) + common;
    return {};
}

std::string GenericGridNode::defaultSource(gl::ShaderStage stage) const {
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
    for (const std::string& out : outputNames()) body += "    " + out + " = vec4(normalize(normalV) * 0.5 + 0.5, 1.0);\n";
    return body + "}\n";
}

std::vector<gl::ShaderSource> GenericGridNode::programSources() const {
    return {{gl::ShaderStage::Vertex, header(gl::ShaderStage::Vertex) + source(gl::ShaderStage::Vertex)},
            {gl::ShaderStage::Fragment, header(gl::ShaderStage::Fragment) + source(gl::ShaderStage::Fragment)}};
}

void GenericGridNode::setCamera(const Camera& camera) {
    if (camera == m_camera) return;
    m_camera = camera;
    markDirty();
}

void GenericGridNode::setResolution(int quadsPerSide) {
    if (quadsPerSide < 1 || quadsPerSide > kMaxResolution)
        throw Error("resolution must be between 1 and " + std::to_string(kMaxResolution) + ", got " +
                    std::to_string(quadsPerSide));
    if (quadsPerSide == m_resolution) return;
    m_resolution = quadsPerSide;
    markDirty();
}

void GenericGridNode::apply() {
    const Size size = resolveOutputSize();
    m_targets.ensure(size, outputCount(), true);
    if (!m_mesh || m_meshResolution != m_resolution) {
        m_mesh = std::make_unique<gl::Mesh>(makeGrid(m_resolution));
        m_meshResolution = m_resolution;
    }
    m_targets.clear();
    const gl::Program* program = ensureProgram();
    if (!program) return;
    const glm::mat4 model(1.f);
    const glm::mat4 view = m_camera.view();
    const glm::mat4 proj = m_camera.projection(float(size.width) / float(size.height));
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(view * model));
    auto matrix = [&](const char* name, const glm::mat4& m) {
        if (GLint l = program->uniformLocation(name); l >= 0) glProgramUniformMatrix4fv(program->id(), l, 1, GL_FALSE, glm::value_ptr(m));
    };
    matrix("model", model);
    matrix("view", view);
    matrix("proj", proj);
    if (GLint l = program->uniformLocation("normalMatrix"); l >= 0)
        glProgramUniformMatrix3fv(program->id(), l, 1, GL_FALSE, glm::value_ptr(normalMatrix));
    m_targets.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    program->use();
    bindInputsAndParameters(*program);
    m_mesh->draw();
    glDisable(GL_DEPTH_TEST);
}

void GenericGridNode::clean() {
    m_mesh.reset();
    m_meshResolution = 0;
    m_targets.release();
    GenericNode::clean();
}

void GenericGridNode::writeKindSettings(pugi::xml_node& settings) const {
    settings.append_attribute("resolution") = m_resolution;
    settings.append_attribute("camera") = m_camera.format().c_str();
}

void GenericGridNode::readKindSettings(const pugi::xml_node& settings, const SettingsContext& context) {
    if (pugi::xml_attribute a = settings.attribute("resolution")) {
        int n = 0;
        if (!parseInt(a.value(), n)) context.fail(settings, std::string("attribute 'resolution' must be an integer, got '") + a.value() + "'");
        try {
            setResolution(n);
        } catch (const Error& e) {
            context.fail(settings, e.message());
        }
    }
    if (pugi::xml_attribute a = settings.attribute("camera")) {
        const auto camera = Camera::parse(a.value());
        if (!camera)
            context.fail(settings, std::string("attribute 'camera' must be 'tx ty tz distance yaw pitch fov' "
                                               "(distance > 0, 0 < fov < 180), got '") + a.value() + "'");
        setCamera(*camera);
    }
}

}  // namespace gratin
