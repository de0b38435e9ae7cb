#include "gratin/readers/VolumeReader.h"

#include <vtkDICOMImageReader.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkPointData.h>
#include <vtkSLCReader.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredPoints.h>
#include <vtkStructuredPointsReader.h>
#include <vtkXMLImageDataReader.h>

#include <cstring>
#include <filesystem>
#include <glm/geometric.hpp>

#include "SlcCheck.h"
#include "VolumeHeaderCheck.h"
#include "VtkMessages.h"
#include "VtkXmlCheck.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/readers/ReadCount.h"

namespace gratin::readers {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& message) {
    throw Error(message, ErrorContext{.file = path});
}

std::optional<VoxelType> voxelType(int vtkType) {
    switch (vtkType) {
        case VTK_UNSIGNED_CHAR:
            return VoxelType::UInt8;
        case VTK_CHAR:
        case VTK_SIGNED_CHAR:
            return VoxelType::Int8;
        case VTK_UNSIGNED_SHORT:
            return VoxelType::UInt16;
        case VTK_SHORT:
            return VoxelType::Int16;
        case VTK_UNSIGNED_INT:
            return VoxelType::UInt32;
        case VTK_INT:
            return VoxelType::Int32;
        case VTK_FLOAT:
            return VoxelType::Float32;
        case VTK_DOUBLE:
            return VoxelType::Float64;
        default:
            return std::nullopt;
    }
}

/** The file kind of @p path: its extension, ".nii.gz" as one, ".dcm" and folders as DICOM. */
std::string kindOf(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return "dicom";
    std::string name = fs::path(path).filename().string();
    for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (name.size() > 7 && name.compare(name.size() - 7, 7, ".nii.gz") == 0) return ".nii";
    const std::string ext = lowercaseExtension(path);
    return ext == ".dcm" ? "dicom" : ext;
}

/** The reader for @p kind with its file set, after the header checks VTK does not make. */
vtkSmartPointer<vtkAlgorithm> readerFor(const std::string& kind, const std::string& path) {
    if (kind == ".vti") {
        checkVtkXml(path);  // vtkXMLDataParser allocates what a block header says
        auto r = vtkSmartPointer<vtkXMLImageDataReader>::New();
        r->SetFileName(path.c_str());
        return r;
    }
    if (kind == ".vtk") {
        auto r = vtkSmartPointer<vtkStructuredPointsReader>::New();
        r->SetFileName(path.c_str());
        return r;
    }
    if (kind == "dicom") {
        std::error_code ec;
        const std::string folder =
            fs::is_directory(path, ec) ? path : fs::path(path).parent_path().string();
        auto r = vtkSmartPointer<vtkDICOMImageReader>::New();
        r->SetDirectoryName(folder.c_str());
        return r;
    }
    vtkSmartPointer<vtkImageReader2> r;
    if (kind == ".mhd" || kind == ".mha") {
        checkMetaImage(path);
        r = vtkSmartPointer<vtkMetaImageReader>::New();
    } else if (kind == ".nhdr" || kind == ".nrrd") {
        checkNrrd(path);
        r = vtkSmartPointer<vtkNrrdReader>::New();
    } else if (kind == ".slc") {
        checkSlc(path);  // vtkSLCReader's decoder writes past its buffer on a corrupt run
        r = vtkSmartPointer<vtkSLCReader>::New();
    } else if (kind == ".nii") {
        checkNifti(path);  // the VTK reader allocates what the header declares (found by fuzzing)
        r = vtkSmartPointer<vtkNIFTIImageReader>::New();
    } else {
        fail(path, "unknown volume file type '" + kind +
                       "' (volumes are .vti, .mhd, .mha, .nhdr, .nrrd, .vtk, .slc, .nii, "
                       ".nii.gz, or a DICOM folder)");
    }
    if (!r->CanReadFile(path.c_str()))
        fail(path, "not a " + kind.substr(1) + " volume file (its header is not recognized)");
    r->SetFileName(path.c_str());
    return r;
}

/** NIfTI places the volume in world space by a matrix (qform, else sform) applied to VTK's
 *  data coordinates (origin + spacing * ijk). */
void applyNiftiPlacement(vtkNIFTIImageReader& reader, VolumeData& volume) {
    vtkMatrix4x4* m = reader.GetQFormMatrix() ? reader.GetQFormMatrix() : reader.GetSFormMatrix();
    if (!m) return;
    glm::mat3 rotation(1.f);
    glm::vec3 translation(0.f);
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) rotation[col][row] = float(m->GetElement(row, col));
        translation[row] = float(m->GetElement(row, 3));
    }
    volume.origin = rotation * volume.origin + translation;
    volume.direction = rotation * volume.direction;
    for (int axis = 0; axis < 3; ++axis) {  // an sform may scale: the scale goes to the spacing
        const float length = glm::length(volume.direction[axis]);
        if (length > 0.f) {
            volume.direction[axis] /= length;
            volume.spacing[axis] *= length;
        }
    }
}

}  // namespace

VolumeData volumeFromImageData(vtkImageData* image, const std::string& arrayName) {
    if (!image) throw Error("no image data given");
    vtkPointData* points = image->GetPointData();
    VolumeData volume;
    for (int i = 0; i < points->GetNumberOfArrays(); ++i)
        if (const char* name = points->GetArrayName(i)) volume.arrayNames.emplace_back(name);
    vtkDataArray* array = nullptr;
    if (!arrayName.empty()) {
        array = points->GetArray(arrayName.c_str());
        if (!array) {
            std::string there;
            for (const std::string& name : volume.arrayNames)
                there += (there.empty() ? "" : ", ") + ("'" + name + "'");
            throw Error("no point array '" + arrayName + "' (the volume has " +
                        (there.empty() ? std::string("none") : there) + ")");
        }
    } else {
        array = points->GetScalars() ? points->GetScalars() : points->GetArray(0);
        if (!array) throw Error("the volume holds no point data array");
    }
    const int* dims = image->GetDimensions();
    volume.dims = {dims[0], dims[1], dims[2]};
    volume.components = array->GetNumberOfComponents();
    volume.arrayName = array->GetName() ? array->GetName() : "";
    const std::optional<VoxelType> type = voxelType(array->GetDataType());
    if (!type)
        throw Error("array '" + volume.arrayName + "' is of type " + array->GetDataTypeAsString() +
                    ", not one a volume can be (8-, 16- or 32-bit integers, float or double)");
    volume.type = *type;
    if (volume.components < 1 || volume.components > 4)
        throw Error("array '" + volume.arrayName + "' has " + std::to_string(volume.components) +
                    " components; a volume has 1 to 4");
    if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
        throw Error("the volume is empty (dimensions " + std::to_string(dims[0]) + "x" +
                    std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + ")");
    if (std::size_t(array->GetNumberOfTuples()) != volume.voxelCount())
        throw Error("array '" + volume.arrayName + "' has " +
                    std::to_string(array->GetNumberOfTuples()) + " values for " +
                    std::to_string(volume.voxelCount()) + " voxels");
    volume.voxels.resize(volume.expectedBytes());
    std::memcpy(volume.voxels.data(), array->GetVoidPointer(0), volume.voxels.size());
    const double* spacing = image->GetSpacing();
    const double* origin = image->GetOrigin();
    vtkMatrix3x3* direction = image->GetDirectionMatrix();
    for (int axis = 0; axis < 3; ++axis) {
        volume.spacing[axis] = float(spacing[axis]);
        volume.origin[axis] = float(origin[axis]);
        for (int row = 0; row < 3; ++row)
            volume.direction[axis][row] = float(direction->GetElement(row, axis));
    }
    computeRanges(volume);
    checkVolume(volume);
    return volume;
}

VolumeData readVolume(const std::string& path, const std::string& arrayName) {
    countFileRead();
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(path, "cannot open the volume file: no such file or folder");
    const std::string kind = kindOf(path);
    auto reader = readerFor(kind, path);
    VtkMessages messages;
    // The header first: where VTK already complains of it, its data is not read (VTK reads
    // data past what a header it misread declares).
    reader->UpdateInformation();
    if (const std::string said = messages.text(); !said.empty())
        fail(path, "corrupt or unreadable volume file: " + said);
    reader->Update();
    const std::string said = messages.text();
    if (!said.empty() || reader->GetErrorCode() != 0)
        fail(path, "corrupt or unreadable volume file" + (said.empty() ? "" : ": " + said));
    auto* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    VolumeData volume;
    try {
        volume = volumeFromImageData(image, arrayName);
    } catch (const Error& e) {
        fail(path, e.message());
    }
    if (auto* nifti = vtkNIFTIImageReader::SafeDownCast(reader)) {
        applyNiftiPlacement(*nifti, volume);
        // A qform or sform that is not a placement (found by fuzzing: a singular one).
        try {
            checkVolume(volume);
        } catch (const Error& e) {
            fail(path, "its NIfTI qform/sform does not place the volume: " + e.message());
        }
    }
    return volume;
}

const std::vector<std::string>& volumeFileExtensions() {
    static const std::vector<std::string> extensions = {"vti", "mhd", "mha", "nhdr", "nrrd",
                                                        "vtk", "slc", "nii", "gz",   "dcm"};
    return extensions;
}

}  // namespace gratin::readers
