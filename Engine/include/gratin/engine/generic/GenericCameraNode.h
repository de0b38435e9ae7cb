#pragma once

#include <glm/vec3.hpp>
#include <optional>
#include <utility>

#include "gratin/engine/core/Camera.h"
#include "gratin/engine/generic/GenericNode.h"

namespace gratin {

/**
 * @brief Base of the generic kinds seen through the node's own trackball camera: the mesh
 *        kinds (grid, object) and the volume kind. The camera is saved with the node, orbited
 *        in the viewer, and framed on what the node draws.
 */
class GenericCameraNode : public GenericNode {
public:
    explicit GenericCameraNode(const NodeHandle& handle) : GenericNode(handle) {}

    const Camera& camera() const { return m_camera; }
    /** @brief The camera chosen by code, a pipeline file or the user's trackball: a node that
     *         frames what it draws keeps it (cameraChosen()). Marks the node dirty. */
    void setCamera(const Camera& camera) {
        cameraChosen();
        if (camera == m_camera) return;
        m_camera = camera;
        markDirty();
    }
    /** @brief What "Frame all" frames: the box of what the node draws, before its shaders move
     *         it (lo, hi); nullopt while the node has none (before its first run, or a kind
     *         that cannot tell). */
    virtual std::optional<std::pair<glm::vec3, glm::vec3>> sceneBounds() const {
        return std::nullopt;
    }

protected:
    /** @brief Told by every setCamera(), before its value is compared. */
    virtual void cameraChosen() {}
    /** @brief Sets the camera inside apply() (framing data read by this run): this very run
     *         draws with it, so the node is not marked dirty again. */
    void frameCamera(const Camera& camera) { m_camera = camera; }

private:
    Camera m_camera;
};

}  // namespace gratin
