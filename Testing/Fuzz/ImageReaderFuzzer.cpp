// EXR, PNG, JPEG and TIFF reading (and the text chunks and attributes provenance reads), the
// format chosen from the file's magic number.

#include "FuzzSupport.h"
#include "ReaderChecks.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/readers/ImageReader.h"

namespace {

std::string fileName(std::string_view bytes, std::uint8_t fallback) {
    using gratin::fuzzing::startsWith;
    if (startsWith(bytes, "\x89PNG")) return "input.png";
    if (startsWith(bytes, "\x76\x2f\x31\x01")) return "input.exr";
    if (startsWith(bytes, "\xff\xd8")) return "input.jpg";
    if (startsWith(bytes, "II*") || startsWith(bytes, "MM")) return "input.tif";
    static const char* const kAny[] = {"input.png", "input.exr", "input.jpg", "input.tif"};
    return kAny[fallback % 4];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace gratin;
    const std::string_view bytes = fuzzing::text(data, size);
    const std::string path = fuzzing::writeInput(bytes, fileName(bytes, size ? data[size - 1] : 0));
    try {
        fuzzing::checkImage(readers::readImageFile(path), path);
    } catch (const Error&) {
    }
    const std::string ext = path.substr(path.size() - 3);
    if (ext == "png" || ext == "exr") {
        try {
            readImageText(path);
        } catch (const Error&) {
        }
    }
    if (ext == "exr") {
        try {
            for (const std::string& layer : exrLayerNames(path))
                fuzzing::checkImage(readExrLayer(path, layer), path + " layer '" + layer + "'");
        } catch (const Error&) {
        }
    }
    return 0;
}
