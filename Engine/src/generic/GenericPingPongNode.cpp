#include "gratin/engine/generic/GenericPingPongNode.h"

#include "gratin/engine/core/Error.h"

namespace gratin {

std::shared_ptr<NodeHandle> GenericPingPongNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Ping-pong";
    info.path = "Generic/";
    info.description = "A fragment shader of yours applied several times, each pass on the last.";
    info.help =
        "Runs your fragment shader 'passes' times. The header adds, per output N, a\n"
        "`uniform sampler2D pingpongN` holding output N of the previous pass, and\n"
        "`uniform int numPass` (0 for the first pass, which sees only the inputs).\n"
        "Iterative filters, diffusion, accumulation: what an acyclic graph cannot loop on.";
    info.inputs = {"image"};
    info.outputs = {"result"};
    return makeNodeHandle<GenericPingPongNode>(std::move(info));
}

GenericPingPongNode::GenericPingPongNode(const NodeHandle& handle) : FullscreenGenericNode(handle) {
    declareSetting(
        Setting::integer("passes", 1, kMaxPasses)
            .setLabel("Passes")
            .setHelp("how many times the shader runs, each pass reading the previous one")
            .bindInteger([this] { return m_passes; }, [this](int n) { setPasses(n); }));
    setSource(gl::ShaderStage::Fragment,
              "void main() {\n"
              "    // The first pass copies the input; the others average the previous pass.\n"
              "    if (numPass == 0) {\n"
              "        result = texture(image, texcoord);\n"
              "    } else {\n"
              "        vec2 d = 1.0 / vec2(textureSize(pingpong0, 0));\n"
              "        result = 0.25 * (texture(pingpong0, texcoord + vec2(d.x, 0)) + "
              "texture(pingpong0, texcoord - vec2(d.x, 0)) +\n"
              "                         texture(pingpong0, texcoord + vec2(0, d.y)) + "
              "texture(pingpong0, texcoord - vec2(0, d.y)));\n"
              "    }\n"
              "}\n");
}

void GenericPingPongNode::setPasses(int passes) {
    if (passes < 1 || passes > kMaxPasses)
        throw Error("passes must be between 1 and " + std::to_string(kMaxPasses) + ", got " +
                    std::to_string(passes));
    if (passes == m_passes) return;
    m_passes = passes;
    markDirty();
}

std::string GenericPingPongNode::kindDeclarations() const {
    std::string out;
    for (int i = 0; i < outputCount(); ++i)
        out += "uniform sampler2D pingpong" + std::to_string(i) + ";\n";
    return out + "uniform int numPass;\n";
}

void GenericPingPongNode::apply() {
    const Size size = resolveOutputSize();
    m_targets[0].ensure(size, outputCount(), false, outputFormat());
    m_targets[1].ensure(size, outputCount(), false, outputFormat());
    for (const gl::RenderTargets& t : m_targets)
        prepareTargets(t, renderSettings().blend != Blend::None);
    const gl::Program* program = ensureProgram();
    if (!program) {
        m_targets[0].clear();
        m_last = 0;
        return;
    }
    for (int pass = 0; pass < m_passes; ++pass) {
        const int write = pass % 2;
        // Units after the inputs' hold the previous pass (none before the first).
        for (int i = 0; i < outputCount(); ++i) {
            const GLuint unit = GLuint(inputCount() + i);
            if (pass == 0)
                glBindTextureUnit(unit, 0);
            else
                m_targets[1 - write].texture(i)->bind(unit);
            program->setUniform("pingpong" + std::to_string(i), GLint(unit));
        }
        program->setUniform("numPass", pass);
        drawPass(*program, m_targets[write].framebuffer());
        m_last = write;
    }
}

bool GenericPingPongNode::releaseOutputs() {
    m_targets[0].release();
    m_targets[1].release();
    return FullscreenGenericNode::releaseOutputs();
}

void GenericPingPongNode::clean() {
    releaseOutputs();
    FullscreenGenericNode::clean();
}

const gl::Texture2D* GenericPingPongNode::outputTexture(int port) const {
    return m_targets[m_last].texture(port);
}

Size GenericPingPongNode::outputSize() const {
    return m_targets[m_last].size();
}

}  // namespace gratin
