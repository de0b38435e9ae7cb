#include "gratin/engine/generic/GenericPyramidNode.h"

#include <algorithm>

#include "gratin/engine/core/Error.h"

namespace gratin {

std::shared_ptr<NodeHandle> GenericPyramidNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Pyramid";
    info.path = "Generic/";
    info.description = "Mipmapped outputs, each level computed by a fragment shader of yours.";
    info.help =
        "Your fragment shader runs once per mipmap level, from the finest (numLevel 0, the\n"
        "output size) to the coarsest (1x1), or the other way round ('order'). The header adds\n"
        "`uniform int nbLevels, numLevel`, `uniform bool isFinest, isCoarsest` and, per output N,\n"
        "`uniform sampler2D prevLevelN`: the level computed just before (read it with texture()\n"
        "or texelFetch(..., 0)). Downstream nodes read any level with textureLod().";
    info.inputs = {"image"};
    info.outputs = {"pyramid"};
    return makeNodeHandle<GenericPyramidNode>(std::move(info));
}

GenericPyramidNode::GenericPyramidNode(const NodeHandle& handle) : FullscreenGenericNode(handle) {
    declareSetting(
        Setting::enumeration("order", {"fine-to-coarse", "coarse-to-fine"})
            .setLabel("Order")
            .setHelp("the level the passes start from")
            .bindText(
                [this] {
                    return std::string(m_order == Order::FineToCoarse ? "fine-to-coarse"
                                                                      : "coarse-to-fine");
                },
                [this](const std::string& order) {
                    setOrder(order == "fine-to-coarse" ? Order::FineToCoarse : Order::CoarseToFine);
                }));
    setSource(gl::ShaderStage::Fragment,
              "void main() {\n"
              "    // A mean pyramid: the image at the finest level, then 2x2 averages.\n"
              "    if (isFinest) {\n"
              "        pyramid = texture(image, texcoord);\n"
              "    } else {\n"
              "        ivec2 p = 2 * ivec2(gl_FragCoord.xy);\n"
              "        ivec2 last = textureSize(prevLevel0, 0) - 1;\n"
              "        pyramid = 0.25 * (texelFetch(prevLevel0, min(p, last), 0) + "
              "texelFetch(prevLevel0, min(p + ivec2(1, 0), last), 0) +\n"
              "                          texelFetch(prevLevel0, min(p + ivec2(0, 1), last), 0) + "
              "texelFetch(prevLevel0, min(p + ivec2(1, 1), last), 0));\n"
              "    }\n"
              "}\n");
}

int GenericPyramidNode::levelCount(Size size) {
    int levels = 1;
    for (int side = std::max(size.width, size.height); side > 1; side /= 2) ++levels;
    return levels;
}

void GenericPyramidNode::setOrder(Order order) {
    if (order == m_order) return;
    m_order = order;
    markDirty();
}

std::string GenericPyramidNode::kindDeclarations() const {
    std::string out;
    for (int i = 0; i < outputCount(); ++i)
        out += "uniform sampler2D prevLevel" + std::to_string(i) + ";\n";
    return out +
           "uniform int nbLevels;\nuniform int numLevel;\nuniform bool isFinest;\nuniform bool "
           "isCoarsest;\n";
}

void GenericPyramidNode::allocate(Size size) {
    if (size == m_size && int(m_outputs.size()) == outputCount() &&
        (m_outputs.empty() || m_outputs.front().internalFormat() == outputFormat()))
        return;
    const int levels = levelCount(size);
    m_levels.clear();
    m_outputs.clear();
    for (int i = 0; i < outputCount(); ++i)
        m_outputs.emplace_back(size.width, size.height, outputFormat(), levels);
    std::vector<const gl::Texture2D*> targets;
    for (const gl::Texture2D& t : m_outputs) targets.push_back(&t);
    for (int level = 0; level < levels; ++level) m_levels.emplace_back(targets, level);
    m_size = size;
}

void GenericPyramidNode::apply() {
    allocate(resolveOutputSize());
    for (const gl::Texture2D& t : m_outputs)
        gl::applySampling(t, renderSettings().filter, renderSettings().wrap);
    const gl::Program* program = ensureProgram();
    const int levels = int(m_levels.size());
    if (!program) {
        const float zero[4] = {0, 0, 0, 0};
        for (const gl::Framebuffer& fb : m_levels)
            for (int i = 0; i < outputCount(); ++i)
                glClearNamedFramebufferfv(fb.id(), GL_COLOR, i, zero);
        return;
    }
    program->setUniform("nbLevels", levels);
    for (int step = 0; step < levels; ++step) {
        const int level = m_order == Order::FineToCoarse ? step : levels - 1 - step;
        const int previous = m_order == Order::FineToCoarse ? level - 1 : level + 1;
        // prevLevelN samples only the level computed just before: the one being drawn is not
        // visible to it (base = max level), so reading and writing one texture is no feedback.
        for (int i = 0; i < outputCount(); ++i) {
            const GLuint unit = GLuint(inputCount() + i);
            const gl::Texture2D& t = m_outputs[std::size_t(i)];
            if (step == 0) {
                glBindTextureUnit(unit, 0);
            } else {
                glTextureParameteri(t.id(), GL_TEXTURE_BASE_LEVEL, previous);
                glTextureParameteri(t.id(), GL_TEXTURE_MAX_LEVEL, previous);
                t.bind(unit);
            }
            program->setUniform("prevLevel" + std::to_string(i), GLint(unit));
        }
        program->setUniform("numLevel", level);
        program->setUniform("isFinest", int(level == 0));
        program->setUniform("isCoarsest", int(level == levels - 1));
        drawPass(*program, m_levels[std::size_t(level)]);
    }
    for (const gl::Texture2D& t : m_outputs) {
        glTextureParameteri(t.id(), GL_TEXTURE_BASE_LEVEL, 0);
        glTextureParameteri(t.id(), GL_TEXTURE_MAX_LEVEL, levels - 1);
    }
    for (int i = 0; i < outputCount(); ++i) glBindTextureUnit(GLuint(inputCount() + i), 0);
}

bool GenericPyramidNode::releaseOutputs() {
    m_levels.clear();
    m_outputs.clear();
    m_size = {};
    return FullscreenGenericNode::releaseOutputs();
}

void GenericPyramidNode::clean() {
    releaseOutputs();
    FullscreenGenericNode::clean();
}

const gl::Texture2D* GenericPyramidNode::outputTexture(int port) const {
    return port >= 0 && port < int(m_outputs.size()) ? &m_outputs[std::size_t(port)] : nullptr;
}

}  // namespace gratin
