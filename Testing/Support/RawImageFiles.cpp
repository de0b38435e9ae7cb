#include "RawImageFiles.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace gratin::testing {
namespace {

std::uint16_t toHalf(float value) {
    // Enough for the test values: zero and normal numbers with at most 11 significant bits.
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    const std::uint16_t sign = std::uint16_t((bits >> 16) & 0x8000u);
    if ((bits & 0x7fffffffu) == 0) return sign;
    const int exponent = int((bits >> 23) & 0xffu) - 127 + 15;
    return std::uint16_t(sign | (exponent << 10) | ((bits >> 13) & 0x3ffu));
}

class ByteWriter {
public:
    void u8(unsigned v) { bytes.push_back(static_cast<unsigned char>(v)); }
    void le32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) u8((v >> (8 * i)) & 0xffu);
    }
    void le64(std::uint64_t v) {
        for (int i = 0; i < 8; ++i) u8(unsigned((v >> (8 * i)) & 0xffu));
    }
    void f32(float v) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        le32(bits);
    }
    void text(const std::string& s) {  // with its terminating zero
        bytes.insert(bytes.end(), s.begin(), s.end());
        u8(0);
    }
    void append(const std::vector<unsigned char>& more) {
        bytes.insert(bytes.end(), more.begin(), more.end());
    }
    std::vector<unsigned char> bytes;
};

}  // namespace

std::vector<unsigned char> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out.good()) throw std::runtime_error("cannot write " + path);
}

// ------------------------------------------------------------------------------------------------
// A minimal EXR encoder: one part, scan lines, no compression, HALF or FLOAT channels.

// @p channels must be sorted by name, as the format requires; @p value(channel, x, y).
void writeRawExr(const std::string& path, const std::vector<RawExrChannel>& channels, int x0,
                 int y0, int width, int height,
                 const std::function<float(std::size_t, int, int)>& value) {
    ByteWriter out;
    out.le32(20000630);  // magic
    out.le32(2);         // version 2, single-part scan lines
    auto attribute = [&](const std::string& name, const std::string& type,
                         const std::vector<unsigned char>& data) {
        out.text(name);
        out.text(type);
        out.le32(std::uint32_t(data.size()));
        out.append(data);
    };
    ByteWriter list;
    for (const RawExrChannel& c : channels) {
        list.text(c.name);
        list.le32(std::uint32_t(c.type));
        list.le32(0);  // pLinear + reserved
        list.le32(std::uint32_t(c.xSampling));
        list.le32(std::uint32_t(c.ySampling));
    }
    list.u8(0);
    attribute("channels", "chlist", list.bytes);
    attribute("compression", "compression", {0});
    ByteWriter box;
    box.le32(std::uint32_t(x0));
    box.le32(std::uint32_t(y0));
    box.le32(std::uint32_t(x0 + width - 1));
    box.le32(std::uint32_t(y0 + height - 1));
    attribute("dataWindow", "box2i", box.bytes);
    attribute("displayWindow", "box2i", box.bytes);
    attribute("lineOrder", "lineOrder", {0});
    ByteWriter one;
    one.f32(1.f);
    attribute("pixelAspectRatio", "float", one.bytes);
    ByteWriter centre;
    centre.f32(0.f);
    centre.f32(0.f);
    attribute("screenWindowCenter", "v2f", centre.bytes);
    attribute("screenWindowWidth", "float", one.bytes);
    out.u8(0);  // end of header

    std::vector<ByteWriter> lines(static_cast<std::size_t>(height));
    for (int row = 0; row < height; ++row) {
        const int y = y0 + row;
        ByteWriter& line = lines[std::size_t(row)];
        for (std::size_t c = 0; c < channels.size(); ++c) {
            if (y % channels[c].ySampling != 0) continue;
            for (int x = x0; x < x0 + width; ++x) {
                if (x % channels[c].xSampling != 0) continue;
                const float v = value(c, x, y);
                if (channels[c].type == 1) {
                    const std::uint16_t h = toHalf(v);
                    line.u8(h & 0xffu);
                    line.u8(unsigned(h >> 8));
                } else {
                    line.f32(v);
                }
            }
        }
    }
    std::uint64_t offset = out.bytes.size() + 8 * std::size_t(height);
    for (const ByteWriter& line : lines) {
        out.le64(offset);
        offset += 8 + line.bytes.size();
    }
    for (int row = 0; row < height; ++row) {
        out.le32(std::uint32_t(y0 + row));
        out.le32(std::uint32_t(lines[std::size_t(row)].bytes.size()));
        out.append(lines[std::size_t(row)].bytes);
    }
    writeBytes(path, out.bytes);
}

// The header attributes of an EXR file, to check what writeExr() put there.
std::map<std::string, std::pair<std::string, std::vector<unsigned char>>> exrAttributes(
    const std::string& path) {
    const std::vector<unsigned char> bytes = readBytes(path);
    std::map<std::string, std::pair<std::string, std::vector<unsigned char>>> attributes;
    std::size_t at = 8;
    auto text = [&] {
        std::string s;
        while (at < bytes.size() && bytes[at] != 0) s += char(bytes[at++]);
        ++at;
        return s;
    };
    while (at < bytes.size() && bytes[at] != 0) {
        const std::string name = text();
        const std::string type = text();
        if (at + 4 > bytes.size()) break;
        std::uint32_t size = 0;
        for (int i = 0; i < 4; ++i) size |= std::uint32_t(bytes[at + std::size_t(i)]) << (8 * i);
        at += 4;
        if (at + size > bytes.size()) break;
        attributes[name] = {type, {bytes.begin() + long(at), bytes.begin() + long(at + size)}};
        at += size;
    }
    return attributes;
}

// (name, pixel type) of each channel in a "chlist" attribute.
std::vector<std::pair<std::string, int>> parseChannelList(const std::vector<unsigned char>& data) {
    std::vector<std::pair<std::string, int>> channels;
    std::size_t at = 0;
    while (at < data.size() && data[at] != 0) {
        std::string name;
        while (at < data.size() && data[at] != 0) name += char(data[at++]);
        ++at;
        if (at + 16 > data.size()) break;
        channels.emplace_back(name, int(data[at]));
        at += 16;
    }
    return channels;
}

std::uint32_t crc32(const unsigned char* data, std::size_t size, std::uint32_t crc) {
    crc = ~crc;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

namespace {

// ------------------------------------------------------------------------------------------------
// A minimal PNG encoder: zlib "stored" blocks, filter 0; any colour type and bit depth >= 8.

void be32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int i = 3; i >= 0; --i) out.push_back(static_cast<unsigned char>((v >> (8 * i)) & 0xffu));
}

void pngChunk(std::vector<unsigned char>& out, const char type[5],
              const std::vector<unsigned char>& data) {
    be32(out, std::uint32_t(data.size()));
    std::vector<unsigned char> body(type, type + 4);
    body.insert(body.end(), data.begin(), data.end());
    out.insert(out.end(), body.begin(), body.end());
    be32(out, crc32(body.data(), body.size()));
}

}  // namespace

// @p rows: the raw bytes of each row (without the filter byte).
std::vector<unsigned char> makePng(int width, int height, int bitDepth, int colourType,
                                   const std::vector<std::vector<unsigned char>>& rows,
                                   const std::vector<unsigned char>& palette,
                                   const std::vector<unsigned char>& transparency) {
    std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<unsigned char> header;
    be32(header, std::uint32_t(width));
    be32(header, std::uint32_t(height));
    header.insert(header.end(), {static_cast<unsigned char>(bitDepth),
                                 static_cast<unsigned char>(colourType), 0, 0, 0});
    pngChunk(png, "IHDR", header);
    if (!palette.empty()) pngChunk(png, "PLTE", palette);
    if (!transparency.empty()) pngChunk(png, "tRNS", transparency);

    std::vector<unsigned char> raw;
    for (const auto& row : rows) {
        raw.push_back(0);  // filter: none
        raw.insert(raw.end(), row.begin(), row.end());
    }
    std::vector<unsigned char> zlib = {0x78, 0x01};
    std::size_t at = 0;
    do {
        const std::size_t n = std::min<std::size_t>(raw.size() - at, 65535);
        const bool last = at + n == raw.size();
        zlib.push_back(last ? 1 : 0);
        zlib.push_back(static_cast<unsigned char>(n & 0xff));
        zlib.push_back(static_cast<unsigned char>(n >> 8));
        zlib.push_back(static_cast<unsigned char>(~n & 0xff));
        zlib.push_back(static_cast<unsigned char>((~n >> 8) & 0xff));
        zlib.insert(zlib.end(), raw.begin() + long(at), raw.begin() + long(at + n));
        at += n;
    } while (at < raw.size());
    std::uint32_t a = 1, b = 0;  // Adler-32
    for (unsigned char byte : raw) {
        a = (a + byte) % 65521;
        b = (b + a) % 65521;
    }
    be32(zlib, (b << 16) | a);
    pngChunk(png, "IDAT", zlib);
    pngChunk(png, "IEND", {});
    return png;
}

}  // namespace gratin::testing
