#pragma once

#include <epoxy/gl.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin::workbench {

/**
 * @brief The last complete frame of what the UI shows: copies of node outputs, taken on the
 *        engine thread when an evaluation ends. The viewer, the probe and the thumbnails draw
 *        and read these while the next evaluation writes the nodes' own textures.
 *
 * An output is copied from the first time it is asked for until it has not been for a few
 * seconds and a few frames (views ask when they repaint, after each frame), while its node
 * holds it. Thumbnails are copies shrunk to a box (one level); views are whole copies, every
 * level. When outputs are dropped once read (transient outputs), the copies of a node are taken
 * right after it runs (it is an apply observer), before its outputs go, and shown when the
 * evaluation ends; a node that did not run keeps its copies. Used with the engine held (see
 * EngineThread), in the engine's context.
 */
class FrameStore final : public ApplyObserver {
public:
    FrameStore() = default;
    ~FrameStore() override;
    FrameStore(const FrameStore&) = delete;
    FrameStore& operator=(const FrameStore&) = delete;

    /**
     * @brief The copy of output @p port of node @p path (@p box > 0: shrunk to fit a box of
     *        that many texels); nullptr when the node has no such output, or none is copied
     *        yet. An output asked for the first time is copied now when @p liveIsComplete and
     *        the node holds it, else at the end of the next evaluation.
     */
    const gl::Texture2D* texture(Graph& graph, const std::string& path, int port, int box,
                                 bool liveIsComplete);
    /** @brief Whether output @p port of @p path is copied (or waits for the next present()). */
    bool holds(const std::string& path, int port, int box) const {
        return m_copies.contains({path, port, box});
    }
    /** @brief The nodes shown whole (views and the probe, not thumbnails). */
    std::vector<std::string> viewedPaths() const;
    /** @brief Copies right after each node runs (on for transient outputs). */
    void setCopyingAfterEachNode(bool on);
    void beforeApply(const Node&) override {}
    void afterApply(const Node& node) override;
    /** @brief After a complete evaluation: shows the copies taken after each node, and copies
     *         every other output asked for lately that its node holds (call it after
     *         GpuContext::waitForReaders()). */
    void present(Graph& graph);
    /** @brief Frees every copy (another pipeline is open). */
    void clear();

private:
    using Key = std::tuple<std::string, int, int>;  // path, port, box
    struct Copy {
        std::unique_ptr<gl::Texture2D> texture;
        std::unique_ptr<gl::Texture2D> next;  // taken after its node ran, shown at present()
        std::chrono::steady_clock::time_point asked;
        int presentsSinceAsked = 0;
    };

    std::map<Key, Copy> m_copies;
    bool m_afterEachNode = false;
};

}  // namespace gratin::workbench
