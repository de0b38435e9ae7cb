#pragma once

#include <memory>

#include "gratin/engine/core/Image.h"
#include "gratin/engine/core/Node.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin::nodes {

/**
 * @brief An image handed in by a program (Pipeline::addImage, the Python bindings, the VTK
 *        bridge), offered as an RGBA32F texture. It is uploaded at the first run after each
 *        setImage(), never in steady state. A saved pipeline keeps the node and its place in
 *        the graph, not the pixels: loaded again, it reports that its image must be given.
 */
class ImageInputNode final : public Node {
public:
    static constexpr const char* kTypeId = "gratin.image.input";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit ImageInputNode(const NodeHandle& handle);

    /** @brief The image to offer (linear values, top row first); throws Error when empty. */
    void setImage(Image image);
    const Image& image() const { return m_image; }

    void apply() override;
    void clean() override;
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override;

private:
    Image m_image;
    bool m_uploaded = false;
    gl::Texture2D m_texture{gl::NoCreate};
};

}  // namespace gratin::nodes
