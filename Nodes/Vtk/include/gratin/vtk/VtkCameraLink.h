#pragma once

#include <memory>
#include <string>

#include "gratin/engine/core/Camera.h"

class vtkCamera;
class vtkGratinImageFilter;

namespace gratin {

/** @brief @p camera as a VTK camera: eye, target, view angle, z up. */
void toVtkCamera(const Camera& camera, vtkCamera* vtk);
/** @brief A VTK camera as Gratin's (target, distance, yaw, pitch, view angle). Gratin's camera
 *         keeps z up: a roll of the VTK camera is dropped, a pitch past the poles clamped. */
Camera fromVtkCamera(vtkCamera* vtk);

/**
 * @brief A Gratin mesh node that follows a VTK camera, so that a VTK interactor style (the
 *        trackball) turns a Gratin render: every change of @p camera gives node @p meshNode of
 *        @p filter's pipeline that camera and calls the filter's Modified(); the next render
 *        re-runs only what the camera reaches (the mesh pass and what reads it).
 *        pullFromGratin() does the other way once (after the first update, where the node
 *        framed its mesh). The link removes its observer when it dies.
 */
class VtkCameraLink {
public:
    VtkCameraLink(vtkCamera* camera, vtkGratinImageFilter* filter, std::string meshNode);
    ~VtkCameraLink();
    VtkCameraLink(const VtkCameraLink&) = delete;
    VtkCameraLink& operator=(const VtkCameraLink&) = delete;

    /** @brief Sets the VTK camera to the node's camera (without echoing it back). */
    void pullFromGratin();

private:
    struct State;
    std::unique_ptr<State> m_state;
};

}  // namespace gratin
