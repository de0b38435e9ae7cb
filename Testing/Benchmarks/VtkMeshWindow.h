#pragma once

#include <memory>
#include <string>

#include "gratin/engine/core/Camera.h"
#include "gratin/engine/core/MeshData.h"
#include "gratin/engine/core/Size.h"

namespace gratin::testing {

/**
 * @brief VTK's own way of drawing a mesh, as the baseline of the g-buffer benchmark: a
 *        vtkPolyDataMapper with the same points, normals and triangles, in an offscreen
 *        vtkRenderWindow of the same size, seen through the same camera. VTK 9.1 as Debian
 *        builds it renders through GLX only, so this needs an X display (Xvfb in ctest).
 */
class VtkMeshWindow {
public:
    /** @throws std::runtime_error when there is no X display to render with. */
    VtkMeshWindow(const MeshData& mesh, Size size, const Camera& camera);
    /** @brief VTK's own path from a file: vtkPLYReader's output given to the mapper as it is
     *         (no normals: VTK's shaders then shade by the triangles' own). readSeconds() tells
     *         how long the reader took. @throws std::runtime_error without an X display, or
     *         when the reader gives no triangles. */
    VtkMeshWindow(const std::string& plyFile, Size size, const Camera& camera);
    ~VtkMeshWindow();
    VtkMeshWindow(const VtkMeshWindow&) = delete;
    VtkMeshWindow& operator=(const VtkMeshWindow&) = delete;

    /** @brief One frame: vtkRenderWindow::Render(), then glFinish() in VTK's context. */
    void renderAndFinish();
    /** @brief Leaves the thread with no current context (VTK makes its own current again at the
     *         next frame), so that the engine's EGL context can go current. */
    void releaseCurrent();
    /** @brief Hides or shows the mesh (a hidden one leaves VTK's cost of a frame itself). */
    void setMeshVisible(bool visible);
    /** @brief Pixels the mesh covers in the last frame (depth below the far plane). */
    int coveredPixels();
    /** @brief VTK's context's GL_RENDERER and GL_VERSION. */
    std::string renderer();
    double readSeconds() const { return m_readSeconds; }

private:
    struct Vtk;
    std::unique_ptr<Vtk> m_vtk;
    Size m_size;
    double m_readSeconds = 0.0;

    void setUp(const Camera& camera);
};

}  // namespace gratin::testing
