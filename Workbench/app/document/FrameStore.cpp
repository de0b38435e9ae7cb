#include "document/FrameStore.h"

#include <algorithm>
#include <cmath>

#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/core/Node.h"
#include "gratin/engine/gl/Framebuffer.h"

namespace gratin::workbench {
namespace {

/** How long an output nobody asks for is still copied: the viewer asks at each repaint, which
 *  may be rarer than evaluations during a slider drag. */
constexpr std::chrono::seconds kForgetAfter{3};
constexpr int kForgetAfterFrames = 2;

bool hasOutput(const Node* node, int port) {
    return node && port >= 0 && port < node->outputCount();
}

/** Copy size: the texture itself, or shrunk (never grown) to fit a box of @p box texels. */
Size copySize(const gl::Texture2D& from, int box) {
    if (box <= 0 || std::max(from.width(), from.height()) <= box) return from.size();
    const double scale = double(box) / std::max(from.width(), from.height());
    return {std::max(1, int(std::lround(from.width() * scale))),
            std::max(1, int(std::lround(from.height() * scale)))};
}

/** Copies @p from into @p to (made or remade to fit), shrunk to @p box when it is > 0. */
void copyInto(const gl::Texture2D& from, int box, std::unique_ptr<gl::Texture2D>& to) {
    const Size size = copySize(from, box);
    const bool whole = size == from.size();
    const int levels = whole ? from.levels() : 1;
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

}  // namespace

FrameStore::~FrameStore() {
    clear();
}

const gl::Texture2D* FrameStore::texture(Graph& graph, const std::string& path, int port, int box,
                                         bool liveIsComplete) {
    const Node* node = findNodeByPath(graph, path);
    const Key key{path, port, box};
    auto it = m_copies.find(key);
    if (!hasOutput(node, port)) {
        if (it != m_copies.end()) m_copies.erase(it);
        return nullptr;
    }
    if (it == m_copies.end()) {
        it = m_copies.emplace(key, Copy{}).first;
        if (liveIsComplete && node->outputTexture(port))
            copyInto(*node->outputTexture(port), box, it->second.texture);
    }
    it->second.asked = std::chrono::steady_clock::now();
    it->second.presentsSinceAsked = 0;
    return it->second.texture.get();
}

std::vector<std::string> FrameStore::viewedPaths() const {
    std::vector<std::string> paths;
    for (const auto& [key, copy] : m_copies)
        if (std::get<2>(key) == 0) paths.push_back(std::get<0>(key));
    return paths;
}

void FrameStore::setCopyingAfterEachNode(bool on) {
    m_afterEachNode = on;
    if (on) return;
    for (auto& [key, copy] : m_copies) copy.next.reset();  // a stopped pass's: older than live
}

void FrameStore::afterApply(const Node& node) {
    if (!m_afterEachNode || &outermostNode(node) != &node) return;  // groups keep their insides
    for (auto& [key, copy] : m_copies) {
        const auto& [path, port, box] = key;
        if (path == node.name() && hasOutput(&node, port) && node.outputTexture(port))
            copyInto(*node.outputTexture(port), box, copy.next);
    }
}

void FrameStore::present(Graph& graph) {
    const auto now = std::chrono::steady_clock::now();
    for (auto it = m_copies.begin(); it != m_copies.end();) {
        const auto& [path, port, box] = it->first;
        const Node* node = findNodeByPath(graph, path);
        Copy& copy = it->second;
        // Forgotten when nobody asked for a while and for a few frames, unless it cannot be
        // made again (its node's outputs were dropped).
        const bool forgotten = ++copy.presentsSinceAsked > kForgetAfterFrames &&
                               now - copy.asked > kForgetAfter && node && node->outputTexture(port);
        if (!hasOutput(node, port) || forgotten) {
            it = m_copies.erase(it);
            continue;
        }
        if (copy.next)
            copy.texture = std::move(copy.next);
        else if (node->outputTexture(port))
            copyInto(*node->outputTexture(port), box, copy.texture);
        // else: its outputs were dropped and it did not run: its copy still holds.
        ++it;
    }
}

void FrameStore::clear() {
    m_copies.clear();
}

}  // namespace gratin::workbench
