#include "VtkVolumeWindow.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cstring>
#include <stdexcept>

#include "VtkWindowSupport.h"
#include "gratin/vtk/VtkCameraLink.h"

namespace gratin::testing {

struct VtkVolumeWindow::Vtk {
    vtkNew<vtkImageData> image;
    vtkNew<vtkGPUVolumeRayCastMapper> mapper;
    vtkNew<vtkColorTransferFunction> colour;
    vtkNew<vtkPiecewiseFunction> opacity;
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkVolume> volume;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderWindow> window;
};

namespace {

int vtkTypeOf(VoxelType type) {
    switch (type) {
        case VoxelType::UInt8:
            return VTK_UNSIGNED_CHAR;
        case VoxelType::Int8:
            return VTK_SIGNED_CHAR;
        case VoxelType::UInt16:
            return VTK_UNSIGNED_SHORT;
        case VoxelType::Int16:
            return VTK_SHORT;
        case VoxelType::UInt32:
            return VTK_UNSIGNED_INT;
        case VoxelType::Int32:
            return VTK_INT;
        case VoxelType::Float32:
            return VTK_FLOAT;
        case VoxelType::Float64:
            return VTK_DOUBLE;
    }
    return VTK_UNSIGNED_CHAR;
}

}  // namespace

VtkVolumeWindow::VtkVolumeWindow(const VolumeData& volume, const VolumeLook& look, Size size,
                                 const Camera& camera)
    : m_vtk(std::make_unique<Vtk>()), m_size(size) {
    requireXDisplay();
    if (volume.components != 1) throw std::runtime_error("the VTK baseline takes one component");
    Vtk& v = *m_vtk;
    v.image->SetDimensions(volume.dims[0], volume.dims[1], volume.dims[2]);
    v.image->SetSpacing(volume.spacing.x, volume.spacing.y, volume.spacing.z);
    v.image->SetOrigin(volume.origin.x, volume.origin.y, volume.origin.z);
    vtkSmartPointer<vtkDataArray> scalars =
        vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkTypeOf(volume.type)));
    scalars->SetNumberOfComponents(1);
    scalars->SetNumberOfTuples(vtkIdType(volume.voxelCount()));
    std::memcpy(scalars->GetVoidPointer(0), volume.voxels.data(), volume.voxels.size());
    v.image->GetPointData()->SetScalars(scalars);
    // The ramp in scalar units: positions are in the volume's normalized range.
    const double lo = volume.ranges.at(0).x, hi = volume.ranges.at(0).y;
    for (const nodes::TransferPoint& p : look.points) {
        const double x = lo + double(p.position) * (hi - lo);
        v.colour->AddRGBPoint(x, p.color.r, p.color.g, p.color.b);
        v.opacity->AddPoint(x, p.color.a);
    }
    v.property->SetColor(v.colour);
    v.property->SetScalarOpacity(v.opacity);
    v.property->SetScalarOpacityUnitDistance(look.opacityUnit);
    v.property->SetInterpolationTypeToLinear();
    v.property->ShadeOff();
    v.mapper->SetInputData(v.image);
    v.mapper->SetBlendModeToComposite();
    v.mapper->AutoAdjustSampleDistancesOff();
    v.mapper->SetSampleDistance(look.stepSize);
    v.mapper->SetUseJittering(0);
    v.volume->SetMapper(v.mapper);
    v.volume->SetProperty(v.property);
    v.renderer->AddVolume(v.volume);
    v.renderer->SetBackground(0, 0, 0);
    toVtkCamera(camera, v.renderer->GetActiveCamera());
    v.renderer->ResetCameraClippingRange();
    v.window->SetOffScreenRendering(1);
    v.window->SetMultiSamples(0);
    v.window->SetSize(size.width, size.height);
    v.window->AddRenderer(v.renderer);
    v.window->Render();
}

VtkVolumeWindow::~VtkVolumeWindow() {
    m_vtk->window->Finalize();
}

void VtkVolumeWindow::renderAndFinish() {
    m_vtk->window->Render();
    m_vtk->window->WaitForCompletion();
}

void VtkVolumeWindow::releaseCurrent() {
    m_vtk->window->ReleaseCurrent();
}

Image VtkVolumeWindow::pixels() {
    vtkNew<vtkFloatArray> rgba;
    m_vtk->window->GetRGBAPixelData(0, 0, m_size.width - 1, m_size.height - 1, 0, rgba);
    Image image(m_size.width, m_size.height);
    for (int y = 0; y < m_size.height; ++y)  // VTK's rows bottom first
        std::memcpy(image.pixel(0, m_size.height - 1 - y),
                    rgba->GetPointer(vtkIdType(y) * m_size.width * 4),
                    sizeof(float) * 4 * std::size_t(m_size.width));
    return image;
}

std::string VtkVolumeWindow::renderer() {
    return glRenderer(m_vtk->window);
}

}  // namespace gratin::testing
