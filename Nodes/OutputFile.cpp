#include "gratin/nodes/OutputFile.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::nodes {

const std::vector<std::string>& outputFileExtensions() {
    static const std::vector<std::string> extensions = [] {
        std::vector<std::string> all = writableImageExtensions();
        all.insert(all.end(), {"tif", "tiff"});
        return all;
    }();
    return extensions;
}

void writeOutputFile(const std::string& path, const std::vector<ImageLayer>& layers,
                     const RasterMetadata* metadata, readers::TiffSamples samples,
                     const ImageText& text) {
    if (layers.empty()) throw Error("nothing to write", ErrorContext{.file = path});
    const std::string ext = lowercaseExtension(path);
    if (ext == ".exr") return writeExr(path, layers, metadata, text);
    if (ext == ".tif" || ext == ".tiff")
        return readers::writeGeoTiff(path, layers.front().image, metadata, samples);
    if (ext == ".png") return writePng(path, layers.front().image, text);
    throw Error("cannot write '" + ext + "' files: write ." + join(outputFileExtensions(), ", ."),
                ErrorContext{.file = path});
}

}  // namespace gratin::nodes
