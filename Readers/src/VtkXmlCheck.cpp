#include "VtkXmlCheck.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <string_view>
#include <vector>

#include "gratin/engine/core/Error.h"

namespace gratin::readers {
namespace {

/** The value of attribute @p name in the start tag @p tag, if it is there. */
std::optional<std::string> attribute(std::string_view tag, const std::string& name) {
    for (std::size_t at = tag.find(name + "="); at != std::string_view::npos;
         at = tag.find(name + "=", at + 1)) {
        if (at > 0 && !std::isspace(static_cast<unsigned char>(tag[at - 1]))) continue;
        const std::size_t open = at + name.size() + 1;
        if (open >= tag.size() || (tag[open] != '"' && tag[open] != '\'')) return std::nullopt;
        const std::size_t close = tag.find(tag[open], open + 1);
        if (close == std::string_view::npos) return std::nullopt;
        return std::string(tag.substr(open + 1, close - open - 1));
    }
    return std::nullopt;
}

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

/** Where an array's data is: raw bytes, or base64 text that stops at '<' (VTK's encoding
 *  starts again at each part, so a part is decoded from where the previous one ended). */
class DataStream {
public:
    DataStream(std::string_view data, bool base64) : m_data(data), m_base64(base64) {}

    /** The next @p count bytes, or nullopt when fewer are left. */
    std::optional<std::string> read(std::size_t count) {
        if (!m_base64) {
            if (m_data.size() - m_at < count) return std::nullopt;
            const std::string out(m_data.substr(m_at, count));
            m_at += count;
            return out;
        }
        std::string out;
        unsigned bits = 0;
        int held = 0;
        while (out.size() < count && m_at < m_data.size() && m_data[m_at] != '<') {
            const char c = m_data[m_at++];
            const int v = base64Value(c);
            if (v < 0) continue;  // white space, '=' padding
            bits = (bits << 6) | unsigned(v);
            held += 6;
            if (held >= 8) {
                held -= 8;
                out.push_back(char((bits >> held) & 0xff));
            }
        }
        // A part ends on a whole group of 4 characters: skip its padding.
        while (m_at < m_data.size() && (m_data[m_at] == '=')) ++m_at;
        if (out.size() < count) return std::nullopt;
        return out;
    }

    /** The bytes left, decoded (an upper bound for base64: its characters × 3 / 4). */
    std::uint64_t left() const {
        if (!m_base64) return m_data.size() - m_at;
        const std::size_t end = std::min(m_data.find('<', m_at), m_data.size());
        return std::uint64_t(end - m_at) * 3 / 4;
    }

private:
    std::string_view m_data;
    bool m_base64;
    std::size_t m_at = 0;
};

/** The bytes of each value of a VTK XML data type; 0 for String, Bit and unknown types. */
std::uint64_t valueBytes(const std::string& type) {
    if (type == "Int8" || type == "UInt8") return 1;
    if (type == "Int16" || type == "UInt16") return 2;
    if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
    if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
    return 0;
}

/** Whole numbers from @p text ("0 23 0 23 0 23"); nullopt when one is not a number. */
std::optional<std::vector<std::int64_t>> numbers(const std::optional<std::string>& text) {
    if (!text) return std::nullopt;
    std::vector<std::int64_t> out;
    std::size_t at = 0;
    while (at < text->size()) {
        while (at < text->size() && std::isspace(static_cast<unsigned char>((*text)[at]))) ++at;
        if (at == text->size()) break;
        std::size_t used = 0;
        try {
            out.push_back(std::stoll(text->substr(at), &used));
        } catch (const std::exception&) {
            return std::nullopt;
        }
        at += used;
    }
    return out;
}

/**
 * The bytes the DataArray at @p tag needs, where the file says how many tuples it has: its own
 * NumberOfTuples, or its section's (PointData, CellData, Points) count from the enclosing
 * Piece (an image's Extent, a poly data's NumberOfPoints and cell counts). nullopt where it is
 * not known here (cell connectivity, strings), or a count is not a number.
 */
std::optional<std::uint64_t> arrayBytes(const std::string& file, std::size_t tag,
                                        std::string_view element) {
    const std::uint64_t size = valueBytes(attribute(element, "type").value_or(""));
    const auto components = numbers(attribute(element, "NumberOfComponents").value_or("1"));
    if (size == 0 || !components || components->size() != 1 || (*components)[0] < 1)
        return std::nullopt;
    std::optional<std::uint64_t> tuples;
    if (const auto own = numbers(attribute(element, "NumberOfTuples")))
        if (own->size() == 1 && (*own)[0] >= 0) tuples = std::uint64_t((*own)[0]);
    const std::size_t piece = file.rfind("<Piece", tag);
    if (!tuples && piece != std::string::npos) {
        const std::string_view pieceTag =
            std::string_view(file).substr(piece, file.find('>', piece) - piece);
        // The innermost section: the latest of these to open before the array.
        std::string section;
        std::size_t opened = piece;
        for (const char* name : {"<PointData", "<CellData", "<Points", "<Verts", "<Lines",
                                 "<Strips", "<Polys", "<FieldData"})
            if (const std::size_t at = file.rfind(name, tag);
                at != std::string::npos && at > opened) {
                opened = at;
                section = name + 1;
            }
        // A cell count that is not there is 0; the points' count must be there.
        auto count = [&](const char* name) -> std::optional<std::uint64_t> {
            const auto n = numbers(attribute(pieceTag, name)
                                       .value_or(std::string(name) == "NumberOfPoints" ? "" : "0"));
            if (!n || n->size() != 1 || (*n)[0] < 0) return std::nullopt;
            return std::uint64_t((*n)[0]);
        };
        if (const auto extent = numbers(attribute(pieceTag, "Extent"));
            extent && extent->size() == 6 && (section == "PointData" || section == "CellData")) {
            std::uint64_t n = 1;
            for (int axis = 0; axis < 3; ++axis) {
                const std::int64_t points = (*extent)[2 * axis + 1] - (*extent)[2 * axis] + 1;
                if (points < 1) return std::nullopt;  // VTK refuses it
                const std::uint64_t along =
                    section == "PointData" ? std::uint64_t(points)
                                           : std::uint64_t(std::max<std::int64_t>(points - 1, 1));
                if (__builtin_mul_overflow(n, along, &n)) return std::nullopt;
            }
            tuples = n;
        } else if (section == "Points" || section == "PointData") {
            tuples = count("NumberOfPoints");
        } else if (section == "CellData") {
            std::uint64_t cells = 0;
            for (const char* name :
                 {"NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"}) {
                const auto n = count(name);
                if (!n || __builtin_add_overflow(cells, *n, &cells)) return std::nullopt;
            }
            tuples = cells;
        }
    }
    std::uint64_t bytes = 0;
    if (!tuples || __builtin_mul_overflow(*tuples, std::uint64_t((*components)[0]), &bytes) ||
        __builtin_mul_overflow(bytes, size, &bytes))
        return std::nullopt;
    return bytes;
}

}  // namespace

void checkVtkXml(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return;  // VTK says it cannot open it
    const std::string file{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::size_t fileTag = file.find("<VTKFile");
    if (fileTag == std::string::npos) return;  // VTK says it is not a VTK XML file
    const std::string_view header =
        std::string_view(file).substr(fileTag, file.find('>', fileTag) - fileTag);
    const bool compressed = attribute(header, "compressor").has_value();
    const std::size_t word = attribute(header, "header_type") == "UInt64" ? 8 : 4;
    const bool bigEndian = attribute(header, "byte_order") == "BigEndian";
    auto value = [&](const std::string& bytes, std::size_t index) {
        std::uint64_t v = 0;
        for (std::size_t k = 0; k < word; ++k) {
            const std::size_t at = index * word + (bigEndian ? k : word - 1 - k);
            v = (v << 8) | static_cast<unsigned char>(bytes[at]);
        }
        return v;
    };
    // The appended section: its data start after the '_' that follows the tag.
    std::string_view appended;
    bool appendedBase64 = false;
    if (const std::size_t tag = file.find("<AppendedData"); tag != std::string::npos) {
        const std::size_t tagEnd = file.find('>', tag);
        const std::size_t mark = file.find('_', tagEnd);
        if (tagEnd != std::string::npos && mark != std::string::npos) {
            appendedBase64 =
                attribute(std::string_view(file).substr(tag, tagEnd - tag), "encoding") != "raw";
            appended = std::string_view(file).substr(mark + 1);
        }
    }
    for (std::size_t tag = file.find("<DataArray"); tag != std::string::npos;
         tag = file.find("<DataArray", tag + 1)) {
        const std::size_t tagEnd = file.find('>', tag);
        if (tagEnd == std::string::npos) return;  // VTK's XML parser says where
        const std::string_view element = std::string_view(file).substr(tag, tagEnd - tag);
        const std::optional<std::string> format = attribute(element, "format");
        std::optional<DataStream> data;
        if (format == "binary") {
            data.emplace(std::string_view(file).substr(tagEnd + 1), true);
        } else if (format == "appended") {
            std::uint64_t offset = 0;
            try {
                offset = std::stoull(attribute(element, "offset").value_or("0"));
            } catch (const std::exception&) {
                continue;  // VTK reports it
            }
            if (offset > appended.size()) offset = appended.size();
            data.emplace(appended.substr(offset), appendedBase64);
        } else {
            continue;  // ASCII
        }
        const int line =
            int(std::count(file.begin(), file.begin() + std::ptrdiff_t(tag), '\n')) + 1;
        const std::string name = attribute(element, "Name").value_or("(unnamed)");
        auto bad = [&](const std::string& what) {
            throw Error("DataArray '" + name + "': " + what,
                        ErrorContext{.file = path, .line = line});
        };
        const std::optional<std::uint64_t> expected = arrayBytes(file, tag, element);
        if (!compressed) {
            // One word: the byte count. VTK fails on fewer bytes than the array needs, and then
            // leaks the array (found by fuzzing).
            const std::optional<std::string> count = data->read(word);
            if (!count) bad("its data ends inside its byte count");
            const std::uint64_t bytes = value(*count, 0);
            if (bytes > data->left())
                bad("its header declares " + std::to_string(bytes) + " bytes, but " +
                    std::to_string(data->left()) + " follow");
            if (expected && bytes < *expected)
                bad("its header declares " + std::to_string(bytes) +
                    " bytes, but the array needs " + std::to_string(*expected));
            continue;
        }
        // Blocks, block size, last block's size, then each block's compressed size.
        const std::optional<std::string> start = data->read(3 * word);
        if (!start) bad("its compressed data ends inside its header");
        const std::uint64_t blocks = value(*start, 0);
        const std::uint64_t blockSize = value(*start, 1);
        const std::uint64_t lastSize = value(*start, 2);
        if (blocks > data->left() / word)
            bad("its header declares " + std::to_string(blocks) + " compressed blocks, but " +
                std::to_string(data->left()) + " bytes follow");
        const std::optional<std::string> sizes = data->read(std::size_t(blocks) * word);
        if (!sizes) bad("its compressed data ends inside its block sizes");
        std::uint64_t packed = 0;
        for (std::size_t b = 0; b < blocks; ++b)
            if (__builtin_add_overflow(packed, value(*sizes, b), &packed))
                bad("its block sizes add up past 2^64");
        if (packed > data->left())
            bad("its blocks declare " + std::to_string(packed) + " compressed bytes, but " +
                std::to_string(data->left()) + " follow");
        // VTK allocates a block of blockSize to inflate into: no larger than the array (or,
        // where the array's size is not known here, than 64 MiB).
        std::uint64_t unpacked = 0;
        if (blocks > 0 &&
            (__builtin_mul_overflow(blocks - 1, blockSize, &unpacked) ||
             __builtin_add_overflow(unpacked, lastSize ? lastSize : blockSize, &unpacked)))
            bad("its blocks add up past 2^64 bytes");
        if (expected && unpacked != *expected)
            bad("its blocks hold " + std::to_string(unpacked) + " bytes, but the array needs " +
                std::to_string(*expected));
        if (blockSize > std::max<std::uint64_t>(expected.value_or(0), std::uint64_t(1) << 26))
            bad("its block size " + std::to_string(blockSize) + " is larger than the array");
    }
}

}  // namespace gratin::readers
