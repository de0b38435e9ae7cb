#include "gratin/vtk/VtkSceneNode.h"

#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cstdlib>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/gl/ContextSetAside.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin {

struct VtkSceneNode::Vtk {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderWindow> window;
};

std::shared_ptr<NodeHandle> VtkSceneNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "VTK scene";
    info.path = "VTK/";
    info.description =
        "The props of a VTK renderer (scalar bar, text, axes, volumes) as a texture.";
    info.help =
        "Drawn by VTK offscreen at the node's size, transparent background, colour premultiplied\n"
        "by alpha and decoded from sRGB to linear. Made by a program (see\n"
        "Documentation/scripting.md): the props come from code. Needs an X display.";
    info.outputs = {"scene"};
    return makeNodeHandle<VtkSceneNode>(std::move(info));
}

VtkSceneNode::VtkSceneNode(const NodeHandle& handle)
    : Node(handle), m_vtk(std::make_unique<Vtk>()) {
    m_vtk->renderer->SetBackground(0, 0, 0);
    m_vtk->renderer->SetBackgroundAlpha(0.0);
    m_vtk->window->SetOffScreenRendering(1);
    m_vtk->window->SetAlphaBitPlanes(1);
    m_vtk->window->SetMultiSamples(0);
    m_vtk->window->AddRenderer(m_vtk->renderer);
}

VtkSceneNode::~VtkSceneNode() {
    // VTK's GL objects go in VTK's context, with Gratin's put aside meanwhile.
    const gl::ContextSetAside gratinContext;
    m_vtk.reset();
}

vtkRenderer* VtkSceneNode::renderer() const {
    return m_vtk->renderer;
}

void VtkSceneNode::apply() {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        throw Error(
            "the VTK scene is drawn by a VTK window, which needs an X display: DISPLAY "
            "is not set (run under xvfb-run -a)");
    const Size size = resolveOutputSize();
    vtkNew<vtkFloatArray> pixels;
    {
        const gl::ContextSetAside gratinContext;
        m_vtk->window->SetSize(size.width, size.height);
        m_vtk->window->Render();
        m_vtk->window->GetRGBAPixelData(0, 0, size.width - 1, size.height - 1, 0, pixels);
    }
    if (pixels->GetNumberOfTuples() != vtkIdType(size.width) * size.height)
        throw Error("VTK drew no picture of " + size.toString());
    // VTK's rows start at the bottom; its colours are display values, premultiplied.
    Image image(size.width, size.height);
    const float* src = pixels->GetPointer(0);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const float* in = src + (std::size_t(y) * std::size_t(size.width) + x) * 4;
            float* out = image.pixel(x, size.height - 1 - y);
            const float a = in[3];
            for (int c = 0; c < 3; ++c) out[c] = a > 0.f ? srgbToLinear(in[c] / a) * a : 0.f;
            out[3] = a;
        }
    gl::replaceImage(m_texture, image);
}

void VtkSceneNode::clean() {
    m_texture = gl::Texture2D(gl::NoCreate);
}

const gl::Texture2D* VtkSceneNode::outputTexture(int port) const {
    return port == 0 && m_texture ? &m_texture : nullptr;
}

Size VtkSceneNode::outputSize() const {
    return m_texture ? m_texture.size() : Size{};
}

}  // namespace gratin
