// The volume readers with their header pre-checks (NRRD, MetaImage with inline data, NIfTI,
// gzipped NIfTI, legacy VTK, VTI, SLC), the format chosen from the content.

#include "FuzzSupport.h"
#include "ReaderChecks.h"
#include "gratin/engine/core/VolumeData.h"
#include "gratin/readers/VolumeReader.h"

namespace {

std::string fileName(std::string_view bytes) {
    using gratin::fuzzing::startsWith;
    using namespace std::string_view_literals;
    if (startsWith(bytes, "NRRD")) return "input.nrrd";
    if (startsWith(bytes, "\x1f\x8b")) return "input.nii.gz";
    // NIfTI-1 and NIfTI-2 header sizes (348, 540), either byte order. Without the sv suffix
    // the big-endian prefixes were empty and every other input was read as NIfTI.
    for (std::string_view size :
         {"\x5c\x01\x00\x00"sv, "\x00\x00\x01\x5c"sv, "\x1c\x02\x00\x00"sv, "\x00\x00\x02\x1c"sv})
        if (startsWith(bytes, size)) return "input.nii";
    if (startsWith(bytes, "# vtk")) return "input.vtk";
    if (startsWith(bytes, "<")) return "input.vti";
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
