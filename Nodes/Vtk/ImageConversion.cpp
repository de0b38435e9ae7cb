#include "gratin/vtk/ImageConversion.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin {

vtkSmartPointer<vtkImageData> toVtkImage(const Image& image, VtkPixelEncoding encoding) {
    auto out = vtkSmartPointer<vtkImageData>::New();
    out->SetDimensions(image.width, image.height, 1);
    const vtkIdType count = vtkIdType(image.width) * image.height;
    vtkSmartPointer<vtkDataArray> scalars;
    if (encoding == VtkPixelEncoding::Float) {
        auto values = vtkSmartPointer<vtkFloatArray>::New();
        values->SetNumberOfComponents(4);
        values->SetNumberOfTuples(count);
        float* dst = values->GetPointer(0);
        for (int y = 0; y < image.height; ++y)
            std::copy_n(image.pixel(0, image.height - 1 - y), std::size_t(image.width) * 4,
                        dst + std::size_t(y) * std::size_t(image.width) * 4);
        scalars = values;
    } else {
        auto bytes = vtkSmartPointer<vtkUnsignedCharArray>::New();
        bytes->SetNumberOfComponents(4);
        bytes->SetNumberOfTuples(count);
        unsigned char* dst = bytes->GetPointer(0);
        auto toByte = [](float v) {
            return static_cast<unsigned char>(
                std::lround(std::clamp(std::isnan(v) ? 0.f : v, 0.f, 1.f) * 255.f));
        };
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const float* p = image.pixel(x, image.height - 1 - y);
                unsigned char* q = dst + (std::size_t(y) * std::size_t(image.width) + x) * 4;
                for (int c = 0; c < 3; ++c) q[c] = toByte(linearToSrgb(std::clamp(p[c], 0.f, 1.f)));
                q[3] = toByte(p[3]);
            }
        scalars = bytes;
    }
    scalars->SetName("RGBA");
    out->GetPointData()->SetScalars(scalars);
    return out;
}

Image fromVtkImage(vtkImageData* input) {
    if (!input) throw Error("no VTK image given");
    int dims[3];
    input->GetDimensions(dims);
    if (dims[2] != 1)
        throw Error("a VTK image with " + std::to_string(dims[2]) +
                    " slices is a volume: give one slice (vtkExtractVOI)");
    vtkDataArray* scalars = input->GetPointData()->GetScalars();
    if (!scalars) throw Error("the VTK image has no point scalars");
    const int components = scalars->GetNumberOfComponents();
    std::vector<float> values(std::size_t(scalars->GetNumberOfTuples()) *
                              std::size_t(std::max(components, 0)));
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
        for (int c = 0; c < components; ++c)
            values[std::size_t(i) * std::size_t(components) + std::size_t(c)] =
                float(scalars->GetComponent(i, c));
    return imageFromInterleaved(values.data(), values.size(),
                                {.width = dims[0],
                                 .height = dims[1],
                                 .channels = components,
                                 .srgb8 = scalars->GetDataType() == VTK_UNSIGNED_CHAR,
                                 .bottomRowFirst = true});
}

}  // namespace gratin
