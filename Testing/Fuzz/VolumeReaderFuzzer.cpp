// The volume readers with their header pre-checks (NRRD, MetaImage with inline data, NIfTI,
// gzipped NIfTI, legacy VTK, VTI, SLC), the format chosen from the content.

#include "FuzzSupport.h"
#include "ReaderChecks.h"
#include "gratin/engine/core/VolumeData.h"
#include "gratin/readers/VolumeReader.h"

namespace {

std::string fileName(std::string_view bytes) {
    auto startsWith = [&](std::string_view prefix) {
        return bytes.substr(0, prefix.size()) == prefix;
    };
    if (startsWith("NRRD")) return "input.nrrd";
    if (startsWith("\x1f\x8b")) return "input.nii.gz";
    if (startsWith("\x5c\x01\x00\x00") || startsWith("\x00\x00\x01\x5c")) return "input.nii";
    if (startsWith("# vtk")) return "input.vtk";
    if (startsWith("<")) return "input.vti";
    if (bytes.find('=') != std::string_view::npos && bytes.find('=') < 64) return "input.mha";
    return "input.slc";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace gratin;
    const std::string_view bytes = fuzzing::text(data, size);
    const std::string path = fuzzing::writeInput(bytes, fileName(bytes));
    VolumeData volume;
    try {
        volume = readers::readVolume(path);
    } catch (const Error&) {
        return 0;
    }
    fuzzing::expectValid(path, [&] { checkVolume(volume); });
    return 0;
}
