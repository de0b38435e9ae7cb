#include "gratin/readers/ImageReader.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkTIFFReader.h>

#include <filesystem>

#include "JpegFile.h"
#include "VtkMessages.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/readers/ReadCount.h"

namespace gratin::readers {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message) {
    throw Error(message, ErrorContext{.file = path});
}

/** VTK image data as an RGBA float image (rows top-first). */
Image toImage(vtkImageData* data, const std::string& path) {
    int dims[3];
    data->GetDimensions(dims);
    vtkDataArray* scalars = data->GetPointData()->GetScalars();
    if (!scalars || dims[0] <= 0 || dims[1] <= 0) fail(path, "the file holds no image");
    if (dims[2] != 1)
        fail(path, "a volume of " + std::to_string(dims[2]) + " slices, not an image");
    const int components = scalars->GetNumberOfComponents();
    if (components < 1 || components > 4)
        fail(path, std::to_string(components) + " channels are not supported");
    const int type = scalars->GetDataType();
    const bool isFloat = type == VTK_FLOAT || type == VTK_DOUBLE;
    // Integer samples are encoded colour: scaled to [0, 1] by their type's range, then
    // decoded from sRGB. Floating-point samples are data.
    const double scale = isFloat ? 1.0 : 1.0 / scalars->GetDataTypeMax();
    Image image(dims[0], dims[1]);
    for (int y = 0; y < dims[1]; ++y)
        for (int x = 0; x < dims[0]; ++x) {
            const vtkIdType id = vtkIdType(y) * dims[0] + x;
            float* out = image.pixel(x, y);
            float c[4];
            for (int k = 0; k < components; ++k) c[k] = float(scalars->GetComponent(id, k) * scale);
            auto colour = [&](float v) { return isFloat ? v : srgbToLinear(v); };
            if (components <= 2) {
                out[0] = out[1] = out[2] = colour(c[0]);
                out[3] = components == 2 ? c[1] : 1.f;
            } else {
                for (int k = 0; k < 3; ++k) out[k] = colour(c[k]);
                out[3] = components == 4 ? c[3] : 1.f;
            }
        }
    return image;
}

Image readWithVtk(vtkImageReader2* reader, const std::string& path, const char* format) {
    VtkMessages messages;
    if (!reader->CanReadFile(path.c_str())) {
        const std::string said = messages.text();
        fail(path, std::string("not a readable ") + format + " file" +
                       (said.empty() ? "" : " (" + said + ")"));
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    const std::string said = messages.text();
    if (reader->GetErrorCode() != 0 || !said.empty())
        fail(path, std::string("corrupt or unsupported ") + format + " file" +
                       (said.empty() ? "" : ": " + said));
    return toImage(reader->GetOutput(), path);
}

}  // namespace

const std::vector<std::string>& imageFileExtensions() {
    static const std::vector<std::string> extensions{"exr", "png", "jpg", "jpeg", "tif", "tiff"};
    return extensions;
}

Image readImageFile(const std::string& path) {
    countFileRead();
    const std::string ext = lowercaseExtension(path);
    if (ext == ".exr" || ext == ".png") return readImage(path);
    if (ext != ".jpg" && ext != ".jpeg" && ext != ".tif" && ext != ".tiff")
        fail(path, (ext.empty() ? std::string("no file extension")
                                : "unsupported image file type '" + ext + "'") +
                       " (supported: ." + join(imageFileExtensions(), ", .") + ")");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        fail(path, "cannot open the image file: no such file");
    if (ext == ".jpg" || ext == ".jpeg") return readJpeg(path);
    // VTK 9.1's TIFF reader keeps a top-left TIFF's rows in file order (checked against the same
    // picture as PNG: Testing/Data/chelsea-48.tif), so no flip.
    vtkNew<vtkTIFFReader> reader;
    return readWithVtk(reader, path, "TIFF");
}

}  // namespace gratin::readers
