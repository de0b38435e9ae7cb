// OpenEXR files: 32-bit float RGBA layers in, any layer (and luminance/chroma files) out.
#include <OpenEXR/ImfArray.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <algorithm>
#include <cerrno>
#include <set>
#include <sstream>

#include "ImageFormats.h"
#include "gratin/engine/core/Size.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/AtomicFile.h"

namespace gratin {
namespace imagefile {
std::vector<std::string> layerNamesOf(const Imf::ChannelList& channels) {
    std::vector<std::string> names;
    std::set<std::string> seen;
    for (auto it = channels.begin(); it != channels.end(); ++it) {
        const std::string channel = it.name();
        const std::size_t dot = channel.rfind('.');
        std::string layer = dot == std::string::npos ? std::string() : channel.substr(0, dot);
        if (seen.insert(layer).second) names.push_back(std::move(layer));
    }
    return names;
}

bool hasColourChannel(const Imf::ChannelList& channels, const std::string& prefix) {
    for (const char* c : {"R", "G", "B", "A", "Y"})
        if (channels.findChannel(prefix + c)) return true;
    return false;
}

std::string joinLayerNames(const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& name : names) {
        if (!text.empty()) text += ", ";
        text += name.empty() ? "(unnamed)" : "'" + name + "'";
    }
    return text.empty() ? "none" : text;
}

/** Refuses a data window no texture holds (each side at most kMaxTextureSize): a header of a few
 *  bytes may declare billions of pixels, which would be allocated before reading. */
void checkDataWindow(const std::string& path, const Imath::Box2i& dw) {
    const std::int64_t width = std::int64_t(dw.max.x) - dw.min.x + 1;
    const std::int64_t height = std::int64_t(dw.max.y) - dw.min.y + 1;
    if (width <= 0 || height <= 0 || width > kMaxTextureSize || height > kMaxTextureSize)
        throw Error("unsupported data window size " + std::to_string(width) + "x" +
                        std::to_string(height) + " (at most " + std::to_string(kMaxTextureSize) +
                        " a side, the largest texture)",
                    ErrorContext{.file = path});
}

// Luminance/chroma files (Y, RY, BY, chroma subsampled) need OpenEXR's own reconstruction; they
// are half precision by nature, so going through Imf::Rgba loses nothing.
Image readExrLuminanceChroma(const std::string& path, const std::string& layer) {
    std::ifstream stream = openForReading(path);
    Imf::StdIFStream input(stream, path.c_str());
    Imf::RgbaInputFile file(input, layer);
    const Imath::Box2i dw = file.dataWindow();
    checkDataWindow(path, dw);
    const int width = dw.max.x - dw.min.x + 1;
    const int height = dw.max.y - dw.min.y + 1;
    Imf::Array2D<Imf::Rgba> rgba(height, width);
    // OpenEXR addresses base + x + y * width in data-window coordinates; the base pointer lies
    // outside the array, so it is computed on integers (pointer arithmetic there would be UB).
    const std::ptrdiff_t origin = dw.min.x + std::ptrdiff_t(dw.min.y) * width;
    auto* base = reinterpret_cast<Imf::Rgba*>(reinterpret_cast<std::uintptr_t>(&rgba[0][0]) -
                                              std::uintptr_t(origin) * sizeof(Imf::Rgba));
    file.setFrameBuffer(base, 1, std::size_t(width));
    file.readPixels(dw.min.y, dw.max.y);
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const Imf::Rgba& in = rgba[y][x];
            float* out = image.pixel(x, y);
            out[0] = in.r;
            out[1] = in.g;
            out[2] = in.b;
            out[3] = (file.channels() & Imf::WRITE_A) ? float(in.a) : 1.f;
        }
    }
    return image;
}

// Reads one layer ("" = unprefixed channels). With @p fallBack, a file without unprefixed colour
// channels reads its first layer that has some instead of failing.
Image readExr(const std::string& path, const std::string& requestedLayer, bool fallBack) {
    std::ifstream stream = openForReading(path);
    return guarded(path, "cannot read EXR file", [&]() -> Image {
        Imf::StdIFStream input(stream, path.c_str());
        Imf::InputFile file(input);
        const Imf::Header& header = file.header();
        const Imf::ChannelList& channels = header.channels();

        std::string layer = requestedLayer;
        if (!hasColourChannel(channels, layer.empty() ? "" : layer + ".")) {
            const std::vector<std::string> names = layerNamesOf(channels);
            const auto usable = std::find_if(names.begin(), names.end(), [&](const auto& name) {
                return hasColourChannel(channels, name.empty() ? "" : name + ".");
            });
            if (!fallBack || usable == names.end()) {
                const bool known = std::find(names.begin(), names.end(), layer) != names.end();
                std::string what = layer.empty() ? "no unprefixed R, G, B, A or Y channel"
                                   : known ? "layer '" + layer + "' has no R, G, B, A or Y channel"
                                           : "no layer '" + layer + "'";
                fail(path, what + " (layers: " + joinLayerNames(names) + ")");
            }
            layer = *usable;
        }
        const std::string prefix = layer.empty() ? "" : layer + ".";
        auto find = [&](const char* c) { return channels.findChannel(prefix + c); };

        const bool rgb = find("R") || find("G") || find("B");
        const bool luminance = !rgb && find("Y");
        if (luminance && (find("RY") || find("BY"))) {
            stream.close();
            return readExrLuminanceChroma(path, layer);
        }
        for (const char* c : {"R", "G", "B", "A", "Y"}) {
            const Imf::Channel* channel = find(c);
            if (channel && (channel->xSampling != 1 || channel->ySampling != 1))
                fail(path, "subsampled channel '" + prefix + c + "' is not supported");
        }

        const Imath::Box2i dw = header.dataWindow();
        checkDataWindow(path, dw);
        const std::int64_t width = std::int64_t(dw.max.x) - dw.min.x + 1;
        const std::int64_t height = std::int64_t(dw.max.y) - dw.min.y + 1;

        Image image(static_cast<int>(width), static_cast<int>(height));
        Imf::FrameBuffer frameBuffer;
        // FLOAT slices make OpenEXR convert half and uint samples; absent channels get the fill.
        auto insert = [&](const std::string& name, int component, double fill) {
            frameBuffer.insert(
                name,
                Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + component, dw, 4 * sizeof(float),
                                 4 * sizeof(float) * std::size_t(width), 1, 1, fill));
        };
        if (luminance) {
            insert(prefix + "Y", 0, 0.0);
        } else {
            insert(prefix + "R", 0, 0.0);
            insert(prefix + "G", 1, 0.0);
            insert(prefix + "B", 2, 0.0);
        }
        insert(prefix + "A", 3, 1.0);
        file.setFrameBuffer(frameBuffer);
        file.readPixels(dw.min.y, dw.max.y);

        if (luminance) {
            for (std::size_t i = 0; i < image.pixels.size(); i += 4)
                image.pixels[i + 1] = image.pixels[i + 2] = image.pixels[i];
        }
        return image;
    });
}

/** The raster's georeferencing as header attributes (see readExrMetadata()). */
void insertMetadata(Imf::Header& header, const RasterMetadata& m) {
    std::string transform;
    for (double v : m.geoTransform) transform += (transform.empty() ? "" : " ") + formatDouble(v);
    header.insert("geoTransform", Imf::StringAttribute(transform));
    if (!m.crsWkt.empty()) header.insert("crsWkt", Imf::StringAttribute(m.crsWkt));
    header.insert("cellSizeMetres",
                  Imf::V2dAttribute(Imath::V2d(m.cellSizeMetres.x, m.cellSizeMetres.y)));
    header.insert("zFactor", Imf::DoubleAttribute(m.zFactor));
    header.insert("valueRange", Imf::V2dAttribute(Imath::V2d(m.minValue, m.maxValue)));
    if (!m.valueUnit.empty()) header.insert("valueUnit", Imf::StringAttribute(m.valueUnit));
}

std::optional<RasterMetadata> extractMetadata(const Imf::Header& header) {
    const auto* transform = header.findTypedAttribute<Imf::StringAttribute>("geoTransform");
    if (!transform) return std::nullopt;
    RasterMetadata m;
    std::istringstream numbers(transform->value());
    for (double& v : m.geoTransform) numbers >> v;
    if (!numbers) return std::nullopt;  // not ours: six numbers are expected
    if (const auto* a = header.findTypedAttribute<Imf::StringAttribute>("crsWkt"))
        m.crsWkt = a->value();
    if (const auto* a = header.findTypedAttribute<Imf::V2dAttribute>("cellSizeMetres"))
        m.cellSizeMetres = {a->value().x, a->value().y};
    if (const auto* a = header.findTypedAttribute<Imf::DoubleAttribute>("zFactor"))
        m.zFactor = a->value();
    if (const auto* a = header.findTypedAttribute<Imf::V2dAttribute>("valueRange"))
        m.minValue = a->value().x, m.maxValue = a->value().y;
    if (const auto* a = header.findTypedAttribute<Imf::StringAttribute>("valueUnit"))
        m.valueUnit = a->value();
    return m;
}

void writeExrFile(const std::string& path, const std::string& temporary,
                  const std::vector<LayerView>& layers, const RasterMetadata* metadata,
                  const ImageText& text) {
    const int width = layers.front().image.width;
    const int height = layers.front().image.height;

    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    if (metadata) insertMetadata(header, *metadata);
    for (const auto& [key, value] : text) header.insert(key, Imf::StringAttribute(value));
    Imf::FrameBuffer frameBuffer;
    for (const LayerView& layer : layers) {
        const std::string prefix = layer.name.empty() ? "" : layer.name + ".";
        const char* names[] = {"R", "G", "B", "A"};
        for (int c = 0; c < 4; ++c) {
            const std::string name = prefix + names[c];
            header.channels().insert(name, Imf::Channel(Imf::FLOAT));
            frameBuffer.insert(
                name, Imf::Slice::Make(Imf::FLOAT, layer.image.pixels.data() + c, Imath::V2i(0, 0),
                                       width, height, 4 * sizeof(float),
                                       4 * sizeof(float) * std::size_t(width)));
        }
    }

    // Our own ofstream, so that a failure to flush on close is seen: OutputFile's destructor,
    // which writes the line offset table, swallows errors.
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream) fail(path, "cannot create " + temporary + ": " + errnoMessage(errno));
    {
        Imf::StdOFStream output(stream, temporary.c_str());
        Imf::OutputFile file(output, header);
        file.setFrameBuffer(frameBuffer);
        file.writePixels(height);
    }
    stream.close();
    if (!stream) fail(path, "error writing " + temporary);
}

void writeExrLayers(const std::string& path, const std::vector<LayerView>& layers,
                    const RasterMetadata* metadata, const ImageText& text) {
    if (layers.empty()) fail(path, "no layers to write");
    std::set<std::string> names;
    for (const LayerView& layer : layers) {
        const std::string what = layer.name.empty() ? "" : " '" + layer.name + "'";
        checkImageForWriting(path, layer.image, what);
        const Image& first = layers.front().image;
        if (layer.image.width != first.width || layer.image.height != first.height)
            fail(path, "layer sizes differ: " + sizeText(first.width, first.height) + " vs " +
                           sizeText(layer.image.width, layer.image.height));
        if (!names.insert(layer.name).second)
            fail(path, "duplicate layer name '" + layer.name + "'");
    }
    guarded(path, "cannot write EXR file", [&] {
        writeAtomically(path, [&](const std::string& temporary) {
            writeExrFile(path, temporary, layers, metadata, text);
        });
    });
}

}  // namespace imagefile

using namespace imagefile;

Image readExrLayer(const std::string& path, const std::string& layer) {
    return readExr(path, layer, false);
}

std::vector<std::string> exrLayerNames(const std::string& path) {
    std::ifstream stream = openForReading(path);
    return guarded(path, "cannot read EXR file", [&] {
        Imf::StdIFStream input(stream, path.c_str());
        Imf::InputFile file(input);
        return layerNamesOf(file.header().channels());
    });
}

void writeExr(const std::string& path, const std::vector<ImageLayer>& layers,
              const RasterMetadata* metadata, const ImageText& text) {
    std::vector<LayerView> views;
    views.reserve(layers.size());
    for (const ImageLayer& layer : layers) views.push_back({layer.name, layer.image});
    writeExrLayers(path, views, metadata, text);
}

namespace imagefile {

ImageText readExrText(const std::string& path) {
    std::ifstream stream = openForReading(path);
    return guarded(path, "cannot read EXR file", [&] {
        Imf::StdIFStream input(stream, path.c_str());
        Imf::InputFile file(input);
        ImageText text;
        for (auto it = file.header().begin(); it != file.header().end(); ++it)
            if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
                text.emplace_back(it.name(), s->value());
        return text;
    });
}

}  // namespace imagefile

std::optional<RasterMetadata> readExrMetadata(const std::string& path) {
    std::ifstream stream = openForReading(path);
    return guarded(path, "cannot read EXR file", [&] {
        Imf::StdIFStream input(stream, path.c_str());
        Imf::InputFile file(input);
        return extractMetadata(file.header());
    });
}

}  // namespace gratin
