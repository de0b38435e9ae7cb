#include "gratin/engine/generic/GenericNode.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/generic/ShaderHeader.h"

namespace gratin {
namespace {

constexpr int kMaxOutputs = 8;

}  // namespace

GLenum glFormat(OutputPrecision precision) {
    switch (precision) {
        case OutputPrecision::Rgba16f:
            return GL_RGBA16F;
        case OutputPrecision::Rg32f:
            return GL_RG32F;
        case OutputPrecision::R32f:
            return GL_R32F;
        case OutputPrecision::Rgba32f:
            break;
    }
    return GL_RGBA32F;
}

GenericNode::GenericNode(const NodeHandle& handle) : Node(handle) {
    // One uniform per parameter: adding or removing one changes the header.
    parameters().setStructureCallback([this] { invalidateProgram(); });
    declareSetting(Setting::enumeration("precision", {kOutputPrecisionNames.names.begin(),
                                                      kOutputPrecisionNames.names.end()})
                       .setLabel("Output precision")
                       .setHelp("the outputs' texture format: rgba32f; rgba16f (half floats) "
                                "halves their memory, rg32f keeps two channels, r32f one")
                       .setOmittedAtDefault()
                       .bindText([this] { return std::string(toString(m_precision)); },
                                 [this](const std::string& name) {
                                     setOutputPrecision(*kOutputPrecisionNames.parse(name));
                                 }));
}

void GenericNode::setOutputPrecision(OutputPrecision precision) {
    if (precision == m_precision) return;
    m_precision = precision;
    markDirty();
}

void GenericNode::addUserParameter(Parameter parameter) {
    const std::string& n = parameter.name();
    if (!isGlslIdentifier(n))
        throw Error("parameter name '" + n + "' is not a usable GLSL identifier");
    if (isReservedName(n) || isHeaderName(n))
        throw Error("parameter name '" + n + "' is reserved by the header");
    if (inputIndex(n) >= 0 || outputIndex(n) >= 0)
        throw Error("parameter name '" + n + "' is also the name of a port");
    if (isInputMetadataName(n, inputNames()))
        throw Error("parameter name '" + n + "' is a metadata uniform of an input");
    parameters().add(std::move(parameter));
}

bool GenericNode::isHeaderName(const std::string& name) const {
    const std::vector<std::string> names = headerNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

void GenericNode::removeUserParameter(const std::string& name) {
    parameters().at(name);  // throws when there is no such parameter
    parameters().remove(name);
}

void GenericNode::setRenderSettings(const RenderSettings& settings) {
    if (settings == m_render) return;
    m_render = settings;
    markDirty();
}

void GenericNode::prepareTargets(const gl::RenderTargets& targets, bool clear) const {
    for (int i = 0; i < targets.count(); ++i)
        gl::applySampling(*targets.texture(i), m_render.filter, m_render.wrap);
    if (clear)
        targets.clear(m_render.clear.r, m_render.clear.g, m_render.clear.b, m_render.clear.a);
}

void GenericNode::setGlslVersion(const std::string& version) {
    if (version.empty() || version.find('\n') != std::string::npos)
        throw Error("invalid GLSL version '" + version + "'");
    if (version == m_glslVersion) return;
    m_glslVersion = version;
    invalidateProgram();
}

void GenericNode::setPortNames(std::vector<std::string> inputs, std::vector<std::string> outputs) {
    if (outputs.empty() || outputs.size() > kMaxOutputs)
        throw Error("a generic node needs 1 to " + std::to_string(kMaxOutputs) + " outputs, got " +
                    std::to_string(outputs.size()));
    std::set<std::string> seen;
    for (const auto* names : {&inputs, &outputs}) {
        for (const std::string& name : *names) {
            if (!isGlslIdentifier(name) || isReservedName(name))
                throw Error("port name '" + name + "' is not a usable GLSL identifier");
            if (isHeaderName(name))
                throw Error("port name '" + name + "' is reserved by the header");
            if (!seen.insert(name).second) throw Error("port name '" + name + "' is used twice");
            if (isInputMetadataName(name, inputs))
                throw Error("port name '" + name + "' is a metadata uniform of an input");
            if (parameters().find(name))
                throw Error("port name '" + name + "' is also the name of a parameter");
        }
    }
    for (const Parameter& p : parameters())
        if (isInputMetadataName(p.name(), inputs))
            throw Error("input names make parameter '" + p.name() + "' a metadata uniform");
    // Code still equal to the default of the old ports follows the new ones.
    std::map<gl::ShaderStage, std::string> defaults;
    for (gl::ShaderStage stage : editableStages()) defaults[stage] = defaultSource(stage);
    setPorts(std::move(inputs), std::move(outputs));
    for (auto& [stage, code] : defaults)
        if (source(stage) == code) m_sources[stage] = defaultSource(stage);
    invalidateProgram();
}

const std::string& GenericNode::source(gl::ShaderStage stage) const {
    static const std::string empty;
    auto it = m_sources.find(stage);
    return it == m_sources.end() ? empty : it->second;
}

bool GenericNode::hasCode(gl::ShaderStage stage) const {
    return source(stage).find_first_not_of(" \t\r\n") != std::string::npos;
}

void GenericNode::setSource(gl::ShaderStage stage, std::string code) {
    auto stages = editableStages();
    if (std::find(stages.begin(), stages.end(), stage) == stages.end())
        throw Error(std::string("node '") + name() + "' has no editable " + gl::toString(stage) +
                    " stage");
    m_sources[stage] = std::move(code);
    invalidateProgram();
}

void GenericNode::invalidateProgram() {
    m_programOutOfDate = true;
    markDirty();
}

const gl::Program* GenericNode::ensureProgram() {
    if (m_programOutOfDate) {
        m_programOutOfDate = false;
        const std::vector<gl::ShaderSource> sources = programSources();
        gl::ProgramBuildResult build;
        if (std::optional<gl::ShaderMessage> mistake = stageSetError())
            build.messages.push_back(std::move(*mistake));
        else
            build = gl::Program::build(sources);
        // Report lines of the user's code, not of the generated source.
        m_messages.clear();
        m_buildError.clear();
        const auto editable = editableStages();
        for (gl::ShaderMessage msg : build.messages) {
            const bool generated =
                std::find(editable.begin(), editable.end(), msg.stage) == editable.end();
            // Linker lines mean nothing in the user's code; compiler lines are shifted past the
            // generated header.
            if (msg.fromLinker)
                msg.line = -1;
            else if (msg.line >= 0 && !generated)
                msg.line -= lineCount(header(msg.stage));
            if (msg.isError && m_buildError.empty()) {
                const std::string stage = msg.fromLinker ? "link" : gl::toString(msg.stage);
                Error e(msg.text,
                        ErrorContext{
                            .stage = generated && !msg.fromLinker ? "generated " + stage : stage,
                            .shaderLine = msg.line > 0 && !generated ? std::optional(msg.line)
                                                                     : std::nullopt});
                m_buildError = e.what();
            }
            m_messages.push_back(std::move(msg));
        }
        if (build.ok()) {
            m_program = std::move(build.program);
            m_programStages.clear();
            for (const gl::ShaderSource& s : sources) m_programStages.push_back(s.stage);
            m_usesTime =
                m_program.uniformLocation("time") >= 0 || m_program.uniformLocation("frame") >= 0;
        }
    }
    // An error stays on the node until the code compiles, even when the old program draws.
    if (!m_buildError.empty())
        setError(m_buildError + (m_program ? " (showing the last program that compiled)" : ""));
    return m_program ? &m_program : nullptr;
}

void GenericNode::ensureOutputs(Size size) {
    m_targets.ensure(size, outputCount(), false, outputFormat());
}

void GenericNode::bindInputsAndParameters(const gl::Program& program) const {
    for (int i = 0; i < inputCount(); ++i) {
        if (const gl::Texture2D* t = inputTexture(i))
            t->bind(GLuint(i));
        else
            glBindTextureUnit(GLuint(i), 0);  // unconnected: sampling returns zero
        const std::string& name = inputNames()[std::size_t(i)];
        program.setUniform(name, i);
        static const RasterMetadata kPlain;  // a plain image: unit cells, values in [0, 1]
        const RasterMetadata* m = inputMetadata(i);
        if (!m) m = &kPlain;
        program.setUniform(cellSizeUniform(name), glm::vec2(m->cellSizeMetres));
        program.setUniform(zFactorUniform(name), float(m->zFactor));
        program.setUniform(rangeUniform(name), glm::vec2(float(m->minValue), float(m->maxValue)));
    }
    for (const Parameter& p : parameters()) program.setUniform(p);
    if (graph()) {
        program.setUniform("time", float(graph()->time()));
        program.setUniform("frame", graph()->frame());
    }
}

void GenericNode::clearOutputs() const {
    m_targets.clear();
}

const gl::Texture2D* GenericNode::outputTexture(int port) const {
    return m_targets.texture(port);
}

bool GenericNode::releaseOutputs() {
    m_targets.release();
    return true;
}

void GenericNode::clean() {
    m_targets.release();
    m_program = gl::Program(gl::NoCreate);
    m_programStages.clear();
    m_programOutOfDate = true;
}

}  // namespace gratin
