#pragma once

#include <epoxy/gl.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "gratin/engine/gl/Texture.h"

namespace gratin {
class Graph;
}

namespace gratin::workbench {

/**
 * @brief The last complete frame of what the UI shows: copies of node outputs, taken on the
 *        engine thread when an evaluation ends. The viewer, the probe and the thumbnails draw
 *        and read these while the next evaluation writes the nodes' own textures.
 *
 * An output is copied from the first time it is asked for until it has not been for a few
 * seconds. Thumbnails are copies shrunk to a box (one level); views are whole copies, every
 * level. Used with the engine held (see EngineThread), in the engine's context.
 */
class FrameStore {
public:
    FrameStore() = default;
    ~FrameStore();
    FrameStore(const FrameStore&) = delete;
    FrameStore& operator=(const FrameStore&) = delete;

    /**
     * @brief The copy of output @p port of node @p path (@p box > 0: shrunk to fit a box of
     *        that many texels); nullptr when the node has no such output. An output not
     *        copied yet is copied now when @p liveIsComplete (the nodes hold a whole frame),
     *        else at the end of the running evaluation.
     */
    const gl::Texture2D* texture(Graph& graph, const std::string& path, int port, int box,
                                 bool liveIsComplete);
    /** @brief Whether output @p port of @p path is copied (or waits for the next present()). */
    bool holds(const std::string& path, int port, int box) const {
        return m_copies.contains({path, port, box});
    }
    /** @brief After a complete evaluation: copies every output asked for lately (call it after
     *         GpuContext::waitForReaders()). */
    void present(Graph& graph);
    /** @brief Frees every copy (another pipeline is open). */
    void clear();

private:
    using Key = std::tuple<std::string, int, int>;  // path, port, box
    struct Copy {
        std::unique_ptr<gl::Texture2D> texture;
        std::chrono::steady_clock::time_point asked;
    };
    /** Copies @p from into @p copy, shrunk to @p box when it is > 0. */
    void copyInto(const gl::Texture2D& from, int box, Copy& copy);

    std::map<Key, Copy> m_copies;
};

}  // namespace gratin::workbench
