#include "document/FrameStore.h"

#include <algorithm>
#include <cmath>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/core/Node.h"
#include "gratin/engine/gl/Framebuffer.h"

namespace gratin::workbench {
namespace {

/** How long an output nobody asks for is still copied: the viewer asks at each repaint, which
 *  may be rarer than evaluations during a slider drag. */
constexpr std::chrono::seconds kForgetAfter{3};

const gl::Texture2D* liveOutput(Graph& graph, const std::string& path, int port) {
    Node* node = findNodeByPath(graph, path);
    if (!node || port < 0 || port >= node->outputCount()) return nullptr;
    return node->outputTexture(port);
}

/** Copy size: the texture itself, or shrunk (never grown) to fit a box of @p box texels. */
Size copySize(const gl::Texture2D& from, int box) {
    if (box <= 0 || std::max(from.width(), from.height()) <= box) return from.size();
    const double scale = double(box) / std::max(from.width(), from.height());
    return {std::max(1, int(std::lround(from.width() * scale))),
            std::max(1, int(std::lround(from.height() * scale)))};
}

}  // namespace

FrameStore::~FrameStore() {
    clear();
}

const gl::Texture2D* FrameStore::texture(Graph& graph, const std::string& path, int port, int box,
                                         bool liveIsComplete) {
    const gl::Texture2D* live = liveOutput(graph, path, port);
    const Key key{path, port, box};
    auto it = m_copies.find(key);
    if (!live) {
        if (it != m_copies.end()) m_copies.erase(it);
        return nullptr;
    }
    if (it == m_copies.end()) {
        it = m_copies.emplace(key, Copy{}).first;
        if (liveIsComplete) copyInto(*live, box, it->second);
    }
    it->second.asked = std::chrono::steady_clock::now();
    return it->second.texture.get();
}

void FrameStore::present(Graph& graph) {
    const auto now = std::chrono::steady_clock::now();
    for (auto it = m_copies.begin(); it != m_copies.end();) {
        const auto& [path, port, box] = it->first;
        const gl::Texture2D* live = liveOutput(graph, path, port);
        if (!live || now - it->second.asked > kForgetAfter) {
            it = m_copies.erase(it);
            continue;
        }
        copyInto(*live, box, it->second);
        ++it;
    }
}

void FrameStore::clear() {
    m_copies.clear();
}

void FrameStore::copyInto(const gl::Texture2D& from, int box, Copy& copy) {
    const Size size = copySize(from, box);
    const bool whole = size == from.size();
    const int levels = whole ? from.levels() : 1;
    auto& to = copy.texture;
    if (!to || to->size() != size || to->levels() != levels ||
        to->internalFormat() != from.internalFormat())
        to =
            std::make_unique<gl::Texture2D>(size.width, size.height, from.internalFormat(), levels);
    if (whole) {
        for (int level = 0; level < levels; ++level)
            glCopyImageSubData(from.id(), GL_TEXTURE_2D, level, 0, 0, 0, to->id(), GL_TEXTURE_2D,
                               level, 0, 0, 0, std::max(1, from.width() >> level),
                               std::max(1, from.height() >> level), 1);
        return;
    }
    const gl::Framebuffer read({&from}), draw({to.get()});
    glBlitNamedFramebuffer(read.id(), draw.id(), 0, 0, from.width(), from.height(), 0, 0,
                           size.width, size.height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

}  // namespace gratin::workbench
