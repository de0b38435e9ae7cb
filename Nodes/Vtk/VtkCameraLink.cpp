#include "gratin/vtk/VtkCameraLink.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "gratin/Pipeline.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/vtk/vtkGratinImageFilter.h"

namespace gratin {

void toVtkCamera(const Camera& camera, vtkCamera* vtk) {
    const glm::vec3 eye = camera.eye();
    vtk->SetFocalPoint(camera.target.x, camera.target.y, camera.target.z);
    vtk->SetPosition(eye.x, eye.y, eye.z);
    vtk->SetViewUp(0, 0, 1);
    vtk->SetViewAngle(camera.fovY);
}

Camera fromVtkCamera(vtkCamera* vtk) {
    double p[3], f[3];
    vtk->GetPosition(p);
    vtk->GetFocalPoint(f);
    Camera camera;
    camera.target = glm::vec3(float(f[0]), float(f[1]), float(f[2]));
    const glm::vec3 offset(float(p[0] - f[0]), float(p[1] - f[1]), float(p[2] - f[2]));
    camera.distance = std::max(glm::length(offset), 1e-4f);
    const glm::vec3 d = offset / camera.distance;
    camera.pitch =
        std::clamp(std::asin(std::clamp(d.z, -1.f, 1.f)), -Camera::kMaxPitch, Camera::kMaxPitch);
    camera.yaw = std::atan2(d.y, d.x);
    camera.fovY = float(vtk->GetViewAngle());
    return camera;
}

namespace {

/** The same view within float rounding: a VTK camera event that moved nothing (a new clipping
 *  range) must not re-run the mesh pass. */
bool sameView(const Camera& a, const Camera& b) {
    const float tolerance = 1e-5f * std::max(a.distance, b.distance);
    return glm::length(a.eye() - b.eye()) <= tolerance &&
           glm::length(a.target - b.target) <= tolerance && std::abs(a.fovY - b.fovY) < 1e-4f;
}

}  // namespace

struct VtkCameraLink::State {
    vtkSmartPointer<vtkCamera> camera;
    vtkSmartPointer<vtkGratinImageFilter> filter;
    std::string node;
    vtkNew<vtkCallbackCommand> callback;
    unsigned long observer = 0;
    bool pulling = false;

    GenericCameraNode& meshNode() const {
        return filter->GetPipeline().node<GenericCameraNode>(node);
    }
};

VtkCameraLink::VtkCameraLink(vtkCamera* camera, vtkGratinImageFilter* filter, std::string meshNode)
    : m_state(std::make_unique<State>()) {
    m_state->camera = camera;
    m_state->filter = filter;
    m_state->node = std::move(meshNode);
    m_state->callback->SetClientData(m_state.get());
    m_state->callback->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
        auto* state = static_cast<State*>(data);
        if (state->pulling) return;
        // Inside VTK's event loop: an error is a VTK warning, never an exception through it.
        try {
            const Camera now = fromVtkCamera(state->camera);
            GenericCameraNode& node = state->meshNode();
            if (sameView(now, node.camera())) return;
            node.setCamera(now);
            state->filter->Modified();
        } catch (const std::exception& e) {
            vtkGenericWarningMacro(<< "Gratin camera link: " << e.what());
        }
    });
    m_state->observer = camera->AddObserver(vtkCommand::ModifiedEvent, m_state->callback);
}

VtkCameraLink::~VtkCameraLink() {
    m_state->camera->RemoveObserver(m_state->observer);
}

void VtkCameraLink::pullFromGratin() {
    const Camera camera = m_state->meshNode().camera();  // throws before anything changed
    m_state->pulling = true;
    toVtkCamera(camera, m_state->camera);
    m_state->pulling = false;
}

}  // namespace gratin
