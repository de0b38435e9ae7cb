#include "VtkMeshWindow.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <chrono>
#include <stdexcept>

#include "VtkWindowSupport.h"

namespace gratin::testing {

struct VtkMeshWindow::Vtk {
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderWindow> window;
};

namespace {

void fill(vtkPolyData* poly, const MeshData& mesh) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(vtkIdType(mesh.positions.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        points->SetPoint(vtkIdType(i), mesh.positions[i].x, mesh.positions[i].y,
                         mesh.positions[i].z);
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(vtkIdType(mesh.normals.size()));
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
        normals->SetTuple3(vtkIdType(i), mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z);
    vtkNew<vtkCellArray> triangles;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const vtkIdType ids[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        triangles->InsertNextCell(3, ids);
    }
    poly->SetPoints(points);
    poly->SetPolys(triangles);
    if (!mesh.normals.empty()) poly->GetPointData()->SetNormals(normals);
}

}  // namespace

VtkMeshWindow::VtkMeshWindow(const MeshData& mesh, Size size, const Camera& camera)
    : m_vtk(std::make_unique<Vtk>()), m_size(size) {
    requireXDisplay();  // without one, VTK's X window aborts the process
    fill(m_vtk->poly, mesh);
    setUp(camera);
}

VtkMeshWindow::VtkMeshWindow(const std::string& plyFile, Size size, const Camera& camera)
    : m_vtk(std::make_unique<Vtk>()), m_size(size) {
    requireXDisplay();
    const auto start = std::chrono::steady_clock::now();
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(plyFile.c_str());
    reader->Update();
    m_readSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (reader->GetOutput()->GetNumberOfPolys() == 0)
        throw std::runtime_error("vtkPLYReader read no triangles from " + plyFile);
    m_vtk->poly->ShallowCopy(reader->GetOutput());
    setUp(camera);
}

void VtkMeshWindow::setUp(const Camera& camera) {
    m_vtk->mapper->SetInputData(m_vtk->poly);
    m_vtk->mapper->StaticOn();  // the data never changes: no pipeline check per frame
    m_vtk->actor->SetMapper(m_vtk->mapper);
    m_vtk->renderer->AddActor(m_vtk->actor);
    m_vtk->renderer->SetBackground(0, 0, 0);
    vtkCamera* view = m_vtk->renderer->GetActiveCamera();
    const glm::vec3 eye = camera.eye();
    view->SetPosition(eye.x, eye.y, eye.z);
    view->SetFocalPoint(camera.target.x, camera.target.y, camera.target.z);
    view->SetViewUp(0, 0, 1);  // Gratin's trackball is z up
    view->SetViewAngle(camera.fovY);
    m_vtk->renderer->ResetCameraClippingRange();
    m_vtk->window->SetOffScreenRendering(1);
    m_vtk->window->SetMultiSamples(0);  // Gratin's targets are not multisampled either
    m_vtk->window->SetSize(m_size.width, m_size.height);
    m_vtk->window->AddRenderer(m_vtk->renderer);
    m_vtk->window->Render();
}

VtkMeshWindow::~VtkMeshWindow() {
    m_vtk->window->Finalize();  // releases and destroys VTK's context: another can go current
}

void VtkMeshWindow::renderAndFinish() {
    m_vtk->window->Render();
    m_vtk->window->WaitForCompletion();  // glFinish() in VTK's context
}

void VtkMeshWindow::releaseCurrent() {
    m_vtk->window->ReleaseCurrent();
}

void VtkMeshWindow::setMeshVisible(bool visible) {
    m_vtk->actor->SetVisibility(visible);
}

int VtkMeshWindow::coveredPixels() {
    vtkNew<vtkFloatArray> depth;
    m_vtk->window->GetZbufferData(0, 0, m_size.width - 1, m_size.height - 1, depth);
    int covered = 0;
    for (vtkIdType i = 0; i < depth->GetNumberOfTuples(); ++i) covered += depth->GetValue(i) < 1.f;
    return covered;
}

std::string VtkMeshWindow::renderer() {
    return glRenderer(m_vtk->window, true);
}

}  // namespace gratin::testing
