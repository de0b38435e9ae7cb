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
#include <map>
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

namespace {

/** An EXR header's bytes as OpenEXR's Xdr reads them (little-endian), and where they are. */
class HeaderBytes {
public:
    explicit HeaderBytes(std::istream& in) : m_in(in) {
        m_in.seekg(0, std::ios::end);
        m_size = std::int64_t(m_in.tellg());
        m_in.seekg(0);
    }
    std::int64_t left() const { return m_size - m_position; }
    /** A name as Xdr::read(is, Name::MAX_LENGTH, name) reads it: up to 256 bytes with its NUL;
     *  false when the file ends first or there is no NUL (OpenEXR refuses both). */
    bool name(std::string& out) {
        out.clear();
        for (int i = 0; i < 256; ++i) {
            const int c = m_in.get();
            if (c == std::char_traits<char>::eof()) return false;
            ++m_position;
            if (c == 0) return true;
            out.push_back(char(c));
        }
        return false;
    }
    bool int32(std::int32_t& value) {
        unsigned char b[4];
        if (!m_in.read(reinterpret_cast<char*>(b), 4)) return false;
        m_position += 4;
        value = std::int32_t(std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 |
                             std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24);
        return true;
    }
    bool skip(std::int64_t bytes) {
        if (bytes > left()) return false;
        m_position += bytes;
        return bool(m_in.seekg(m_position));
    }
    /** The next byte without reading it; -1 at the end of the file. */
    int peek() {
        const int c = m_in.peek();
        return c == std::char_traits<char>::eof() ? -1 : c;
    }

private:
    std::istream& m_in;
    std::int64_t m_size = 0;
    std::int64_t m_position = 0;
};

/** The bytes OpenEXR 3.1 reads for a value of a fixed-size type, whatever size the file declares
 *  (Box2iAttribute::readValueFrom reads four ints and ignores it); -1 for the other types. */
int fixedValueSize(const std::string& type) {
    // clang-format off
    static const std::pair<const char*, int> kSizes[] = {
        {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1},
        {"deepImageState", 1}, {"double", 8}, {"envmap", 1}, {"float", 4}, {"int", 4},
        {"keycode", 28}, {"lineOrder", 1}, {"m33d", 72}, {"m33f", 36}, {"m44d", 128},
        {"m44f", 64}, {"rational", 8}, {"tiledesc", 9}, {"timecode", 8}, {"v2d", 16},
        {"v2f", 8}, {"v2i", 8}, {"v3d", 24}, {"v3f", 12}, {"v3i", 12}};
    // clang-format on
    for (const auto& [name, size] : kSizes)
        if (type == name) return size;
    return -1;
}

/** A name from the file for a message: other bytes than printable ASCII as \xNN, cut at 32. */
std::string printable(const std::string& name) {
    static const char* const kHex = "0123456789abcdef";
    std::string out;
    for (const char c : name.substr(0, 32)) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
            out += c;
        } else {
            out += "\\x";
            out += kHex[byte >> 4];
            out += kHex[byte & 15];
        }
    }
    return name.size() > 32 ? out + "..." : out;
}

/**
 * One part's header, attribute by attribute as Imf::Header::readFrom reads it; false where
 * OpenEXR itself stops (a name without its NUL, a negative size, the end of the file).
 */
bool checkExrPartHeader(const std::string& path, HeaderBytes& in) {
    Imath::Box2i dataWindow(Imath::V2i(0, 0), Imath::V2i(63, 63));  // Imf::Header's default
    // The types of the attributes so far, the predefined ones first: another type for one of
    // them makes OpenEXR stop ("Unexpected type for image attribute").
    std::map<std::string, std::string> types = {
        {"displayWindow", "box2i"},     {"dataWindow", "box2i"},
        {"pixelAspectRatio", "float"},  {"screenWindowCenter", "v2f"},
        {"screenWindowWidth", "float"}, {"lineOrder", "lineOrder"},
        {"compression", "compression"}, {"channels", "chlist"}};
    std::string name, type;
    while (true) {
        if (!in.name(name)) return false;
        if (name.empty()) break;  // the end of the header
        std::int32_t size = 0;
        if (!in.name(type) || !in.int32(size) || size < 0) return false;
        if (const auto [known, added] = types.emplace(name, type); !added && known->second != type)
            return false;
        if (type == "box2i" && name == "dataWindow") {
            std::int32_t v[4];
            for (std::int32_t& value : v)
                if (!in.int32(value)) return false;
            dataWindow = Imath::Box2i(Imath::V2i(v[0], v[1]), Imath::V2i(v[2], v[3]));
        } else if (const int fixed = fixedValueSize(type); fixed >= 0) {
            if (!in.skip(fixed)) return false;
        } else if (type == "chlist") {  // read up to its empty name, whatever its size says
            while (true) {
                if (!in.name(name)) return false;
                if (name.empty()) break;
                if (!in.skip(16)) return false;  // type, pLinear, 3 reserved, x and y sampling
            }
        } else {
            // A string, a vector, a preview, an ID manifest or an unknown type: OpenEXR
            // allocates the declared size, then reads it.
            if (size > in.left())
                fail(path, "header attribute '" + printable(name) + "' of type '" +
                               printable(type) + "' declares " + std::to_string(size) +
                               " bytes, more than the " + std::to_string(in.left()) +
                               " left in the file");
            if (!in.skip(type == "floatvector" ? size - size % 4 : size)) return false;
        }
    }
    checkDataWindow(path, dataWindow);
    return true;
}

/**
 * Reads the header before OpenEXR does, refusing what it would allocate before reading or
 * checking: an attribute's declared size (a 264-byte file declared one of 1.8 GB) and the line
 * buffers of the data window (one 16.7 million pixels wide made four of 1.6 GB). Pages never
 * touched cost little natively (15 to 40 ms), but 8 to 38 s a file under ASan (found by
 * fuzzing). Whatever else is wrong is left to OpenEXR's own errors. The stream is left at its
 * start.
 */
void checkExrHeader(const std::string& path, std::istream& stream) {
    HeaderBytes in(stream);
    std::int32_t magic = 0, version = 0;
    if (in.int32(magic) && magic == 20000630 && in.int32(version) && (version & 0xff) == 2) {
        const bool multiPart = version & 0x1000;
        // Every part's header comes first, the last followed by an empty one (a NUL).
        while (checkExrPartHeader(path, in) && multiPart && in.peek() > 0) {
        }
    }
    stream.clear();
    stream.seekg(0);
}

}  // namespace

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
        checkExrHeader(path, stream);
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
        checkExrHeader(path, stream);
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
        checkExrHeader(path, stream);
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
        checkExrHeader(path, stream);
        Imf::StdIFStream input(stream, path.c_str());
        Imf::InputFile file(input);
        return extractMetadata(file.header());
    });
}

}  // namespace gratin
