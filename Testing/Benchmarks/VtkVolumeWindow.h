#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gratin/engine/core/Camera.h"
#include "gratin/engine/core/Image.h"
#include "gratin/engine/core/Size.h"
#include "gratin/engine/core/VolumeData.h"
#include "gratin/nodes/TransferFunction.h"

namespace gratin::testing {

/** @brief What both renderers are told: the same ramp, step and opacity unit. */
struct VolumeLook {
    std::vector<nodes::TransferPoint> points;  ///< positions in the volume's normalized range
    float stepSize = 1.f;                      ///< world units between samples
    float opacityUnit = 1.f;                   ///< the distance a point's opacity is for
};

/**
 * @brief VTK's own way of drawing a volume, as the baseline of the volume benchmark: a
 *        vtkGPUVolumeRayCastMapper compositing the same voxels through the same colour and
 *        opacity ramp (scalar units), with the same sample distance and opacity unit distance,
 *        no jittering, no shading, in an offscreen vtkRenderWindow of the same size and camera.
 *        VTK renders through GLX only: an X display is needed (Xvfb).
 */
class VtkVolumeWindow {
public:
    /** @throws std::runtime_error without an X display. */
    VtkVolumeWindow(const VolumeData& volume, const VolumeLook& look, Size size,
                    const Camera& camera);
    ~VtkVolumeWindow();
    VtkVolumeWindow(const VtkVolumeWindow&) = delete;
    VtkVolumeWindow& operator=(const VtkVolumeWindow&) = delete;

    /** @brief One frame: Render(), then glFinish() in VTK's context. */
    void renderAndFinish();
    void releaseCurrent();
    /** @brief The last frame's RGBA (top row first), as VTK composited it. */
    Image pixels();
    /** @brief VTK's context's GL_RENDERER. */
    std::string renderer();

private:
    struct Vtk;
    std::unique_ptr<Vtk> m_vtk;
    Size m_size;
};

}  // namespace gratin::testing
