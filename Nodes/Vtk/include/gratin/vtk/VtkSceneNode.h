#pragma once

#include <memory>

#include "gratin/engine/core/Node.h"
#include "gratin/engine/gl/Texture.h"

class vtkRenderer;
class vtkRenderWindow;

namespace gratin {

/**
 * @brief A VTK scene as a Gratin texture: the props of renderer() (actors, VTK's volume mapper,
 *        glyphs, text, axes, a scalar bar...) drawn by VTK in an offscreen render window of
 *        the node's output size, read back and uploaded (one transfer per run), so VTK's
 *        annotation tooling composites into a pipeline. The background is transparent, and
 *        colour is premultiplied by alpha: over an image, out = scene + (1 - scene.a) * image.
 *        VTK's colours are display (sRGB) values; the texture holds them decoded to linear, so
 *        a PNG written by Gratin shows what VTK's own window shows.
 *
 * The scene is the program's: made in code (Pipeline::addType(VtkSceneNode::makeHandle()),
 * then add<VtkSceneNode>()), not read from a file. It renders again when told that the scene
 * changed (sceneChanged()), or when its size changes. VTK's windows use GLX: it needs an X
 * display (Xvfb headless), and the node puts Gratin's EGL context aside while VTK draws.
 */
class VtkSceneNode final : public Node {
public:
    static constexpr const char* kTypeId = "gratin.vtk.scene";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit VtkSceneNode(const NodeHandle& handle);
    ~VtkSceneNode() override;

    /** @brief The renderer to add props to (its camera is VTK's). */
    vtkRenderer* renderer() const;
    /** @brief The scene was edited: draw it again at the next evaluation. */
    void sceneChanged() { markDirty(); }

    void apply() override;
    void clean() override;
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override;

private:
    struct Vtk;
    std::unique_ptr<Vtk> m_vtk;
    gl::Texture2D m_texture{gl::NoCreate};
};

}  // namespace gratin
