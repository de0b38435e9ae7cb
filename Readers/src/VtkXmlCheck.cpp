#include "VtkXmlCheck.h"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "VtkMessages.h"
#include "gratin/engine/core/Error.h"

namespace gratin::readers {
namespace {

/** The most bytes one array may declare: VTK allocates them before reading its data. */
constexpr std::uint64_t kMaxArrayBytes = std::uint64_t(1) << 30;

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

/**
 * An array's data from its first byte: raw, or base64 text up to the next '<' (inline) or the
 * end (appended). Base64 is decoded as one stream, padding ending a group: VTK encodes a
 * compressed array's header and its blocks separately, each padded.
 */
class DataStream {
public:
    DataStream(std::string_view data, bool base64) : m_data(data), m_base64(base64) {
        if (base64) m_data = m_data.substr(0, std::min(m_data.find('<'), m_data.size()));
    }

    /** The next @p count bytes, or nullopt when fewer are left. */
    std::optional<std::string> read(std::size_t count) {
        if (!m_base64) {
            if (m_data.size() - m_at < count) return std::nullopt;
            const std::string out(m_data.substr(m_at, count));
            m_at += count;
            return out;
        }
        std::string out;
        while (out.size() < count && m_at < m_data.size()) {
            const char c = m_data[m_at++];
            if (c == '=') {
                m_bits = 0;  // the end of a part
                m_held = 0;
                continue;
            }
            const int v = base64Value(c);
            if (v < 0) continue;  // white space
            m_bits = (m_bits << 6) | unsigned(v);
            m_held += 6;
            if (m_held >= 8) {
                m_held -= 8;
                out.push_back(char((m_bits >> m_held) & 0xff));
            }
        }
        if (out.size() < count) return std::nullopt;
        return out;
    }

    /** The bytes left, decoded (for appended base64, an upper bound: later arrays follow). */
    std::uint64_t left() const {
        if (!m_base64) return m_data.size() - m_at;
        std::uint64_t sextets = 0;
        for (std::size_t i = m_at; i < m_data.size(); ++i) sextets += base64Value(m_data[i]) >= 0;
        return (sextets * 6 + std::uint64_t(m_held)) / 8;
    }

private:
    std::string_view m_data;
    bool m_base64;
    std::size_t m_at = 0;
    unsigned m_bits = 0;
    int m_held = 0;
};

/** The bytes of each value of a VTK XML data type; 0 for String, Bit and unknown types. */
std::uint64_t valueBytes(std::string_view type) {
    if (type == "Int8" || type == "UInt8") return 1;
    if (type == "Int16" || type == "UInt16") return 2;
    if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
    if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
    return 0;
}

std::string_view attribute(vtkXMLDataElement& e, const char* name) {
    const char* value = e.GetAttribute(name);
    return value ? value : "";
}

/** A count attribute from 0 to INT_MAX (VTK keeps counts in ints); nullopt otherwise. */
std::optional<std::uint64_t> count(vtkXMLDataElement& e, const char* name, bool missingIsZero) {
    int n = 0;
    if (!e.GetAttribute(name))
        return missingIsZero ? std::optional<std::uint64_t>(0) : std::nullopt;
    if (!e.GetScalarAttribute(name, n) || n < 0) return std::nullopt;
    return std::uint64_t(n);
}

/**
 * The bytes the DataArray @p array needs, where the file says how many tuples it has: a field
 * array its own NumberOfTuples; point and cell arrays and points their Piece's counts (an
 * image's Extent, a poly data's NumberOfPoints and cells), which VTK uses. nullopt where it is
 * not known here (cell connectivity, strings) or a count is not a number.
 */
std::optional<std::uint64_t> arrayBytes(vtkXMLDataElement& array) {
    const std::uint64_t size = valueBytes(attribute(array, "type"));
    std::optional<std::uint64_t> components = count(array, "NumberOfComponents", false);
    if (!array.GetAttribute("NumberOfComponents")) components = 1;
    vtkXMLDataElement* section = array.GetParent();
    if (size == 0 || !components || *components < 1 || !section) return std::nullopt;
    const std::string_view kind = section->GetName() ? section->GetName() : "";
    vtkXMLDataElement* piece = section->GetParent();
    std::optional<std::uint64_t> tuples;
    if (kind == "FieldData") {
        tuples = count(array, "NumberOfTuples", false);
    } else if (piece && std::string_view(piece->GetName() ? piece->GetName() : "") == "Piece") {
        int extent[6];
        if (piece->GetVectorAttribute("Extent", 6, extent) == 6 &&
            (kind == "PointData" || kind == "CellData")) {
            std::uint64_t n = 1;
            for (int axis = 0; axis < 3; ++axis) {
                const std::int64_t points =
                    std::int64_t(extent[2 * axis + 1]) - std::int64_t(extent[2 * axis]) + 1;
                if (points < 1) return std::nullopt;  // VTK refuses it
                const std::int64_t along =
                    kind == "PointData" ? points : std::max<std::int64_t>(points - 1, 1);
                if (__builtin_mul_overflow(n, std::uint64_t(along), &n)) return std::nullopt;
            }
            tuples = n;
        } else if (kind == "Points" || kind == "PointData") {
            tuples = count(*piece, "NumberOfPoints", false);
        } else if (kind == "CellData") {
            std::uint64_t cells = 0;
            for (const char* name :
                 {"NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"}) {
                const auto n = count(*piece, name, true);
                if (!n || __builtin_add_overflow(cells, *n, &cells)) return std::nullopt;
            }
            tuples = cells;
        }
    }
    std::uint64_t bytes = 0;
    if (!tuples || __builtin_mul_overflow(*tuples, *components, &bytes) ||
        __builtin_mul_overflow(bytes, size, &bytes))
        return std::nullopt;
    return bytes;
}

/** Where an element's inline data starts as vtkXMLDataParser finds it: past the first '>'
 *  after the start of its tag, and past white space. */
std::size_t inlineDataPosition(const std::string& file, vtkXMLDataElement& e) {
    std::size_t at = file.find('>', std::size_t(std::max<vtkTypeInt64>(e.GetXMLByteIndex(), 0)));
    if (at == std::string::npos) return file.size();
    at = file.find_first_not_of(" \t\r\n", at + 1);
    return at == std::string::npos ? file.size() : at;
}

/**
 * How many values of VTK XML type @p type the ASCII text of @p file from @p at holds, counted
 * up to @p needed, as a C++ stream reads them one after another (what VTK does): white space
 * between them, and the first that does not read ends them. An integer is digits with an
 * optional sign, in the range of its type; a real is decimal with an optional exponent, finite.
 */
std::uint64_t asciiValues(const std::string& file, std::size_t at, std::string_view type,
                          std::uint64_t needed) {
    const bool real = type == "Float32" || type == "Float64";
    const bool isUnsigned = type.substr(0, 4) == "UInt";
    const int bits = int(valueBytes(type)) * 8;
    std::uint64_t values = 0;
    const char* p = file.c_str() + at;
    const char* end = file.c_str() + file.size();
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    while (values < needed) {
        while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
        const char* q = p;
        if (q < end && (*q == '+' || *q == '-')) ++q;
        const char* digits = q;
        while (q < end && digit(*q)) ++q;
        bool any = q > digits;
        if (real) {
            if (q < end && *q == '.') {
                ++q;
                const char* fraction = q;
                while (q < end && digit(*q)) ++q;
                any = any || q > fraction;
            }
            if (any && q < end && (*q == 'e' || *q == 'E')) {
                const char* e = q + 1;
                if (e < end && (*e == '+' || *e == '-')) ++e;
                if (e < end && digit(*e)) {
                    while (e < end && digit(*e)) ++e;
                    q = e;
                }
            }
        }
        if (!any) break;
        const std::string text(p, q);
        if (real) {
            const double v = std::strtod(text.c_str(), nullptr);
            if (!std::isfinite(v) || (bits == 32 && std::fabs(v) > 3.4028234663852886e38)) break;
        } else {
            // Int8 and UInt8 are read as 16-bit numbers; unsigned values may carry a minus.
            const int readBits = std::max(bits, 16);
            errno = 0;
            const bool negative = text[0] == '-';
            const unsigned long long magnitude =
                std::strtoull(text.c_str() + (text[0] == '-' || text[0] == '+'), nullptr, 10);
            if (errno == ERANGE) break;
            const unsigned long long limit =
                readBits == 64 ? (isUnsigned ? ~0ull : (1ull << 63) - (negative ? 0 : 1))
                               : (isUnsigned ? (1ull << readBits) - 1
                                             : (1ull << (readBits - 1)) - (negative ? 0 : 1));
            if (magnitude > limit) break;
        }
        ++values;
        p = q;
    }
    return values;
}

/** Every array under @p e, in the file's order: each DataArray, and each element of a
 *  PointData or CellData, which VTK reads as an array whatever its name (found by fuzzing: a
 *  'DataAzray' was not checked, and VTK allocated the 5.6 GB its attributes made). */
void collectArrays(vtkXMLDataElement& e, std::vector<vtkXMLDataElement*>& arrays) {
    const std::string_view kind = e.GetName() ? e.GetName() : "";
    for (int i = 0; i < e.GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* nested = e.GetNestedElement(i);
        if (std::string_view(nested->GetName() ? nested->GetName() : "") == "DataArray" ||
            kind == "PointData" || kind == "CellData")
            arrays.push_back(nested);
        else
            collectArrays(*nested, arrays);
    }
}

}  // namespace

void checkVtkXml(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return;  // VTK says it cannot open it
    const std::string file{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    // VTK's own parser (expat, up to the appended data), so that attributes, entities and
    // positions are read exactly as the reader will read them.
    std::istringstream stream(file);
    vtkNew<vtkXMLDataParser> parser;
    parser->SetStream(&stream);
    {
        const VtkMessages quiet;  // a file VTK cannot parse: its reader says so, not the check
        if (!parser->Parse()) return;
    }
    vtkXMLDataElement* root = parser->GetRootElement();
    if (!root) return;
    const bool compressed = root->GetAttribute("compressor") != nullptr;
    const std::size_t word = attribute(*root, "header_type") == "UInt64" ? 8 : 4;
    const bool bigEndian = attribute(*root, "byte_order") == "BigEndian";
    auto value = [&](const std::string& bytes, std::size_t index) {
        std::uint64_t v = 0;
        for (std::size_t k = 0; k < word; ++k) {
            const std::size_t at = index * word + (bigEndian ? k : word - 1 - k);
            v = (v << 8) | static_cast<unsigned char>(bytes[at]);
        }
        return v;
    };
    std::string_view appended;
    bool appendedBase64 = true;
    for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
        if (vtkXMLDataElement* e = root->GetNestedElement(i);
            std::string_view(e->GetName() ? e->GetName() : "") == "AppendedData") {
            appendedBase64 = attribute(*e, "encoding") != "raw";
            const auto start = parser->GetAppendedDataPosition();
            if (start > 0 && std::uint64_t(start) <= file.size())
                appended = std::string_view(file).substr(std::size_t(start));
        }
    // An image's pieces lie inside its whole extent: VTK reads the part of one that is, fails
    // on the rest and leaks the arrays it made (found by fuzzing).
    for (int i = 0; i < root->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* image = root->GetNestedElement(i);
        int whole[6];
        if (std::string_view(image->GetName() ? image->GetName() : "") != "ImageData" ||
            image->GetVectorAttribute("WholeExtent", 6, whole) != 6)
            continue;
        for (int j = 0; j < image->GetNumberOfNestedElements(); ++j) {
            vtkXMLDataElement* piece = image->GetNestedElement(j);
            int extent[6];
            if (piece->GetVectorAttribute("Extent", 6, extent) != 6) continue;
            for (int axis = 0; axis < 3; ++axis)
                if (extent[2 * axis] < whole[2 * axis] ||
                    extent[2 * axis + 1] > whole[2 * axis + 1])
                    throw Error("Piece " + std::to_string(j + 1) + ": its Extent '" +
                                    std::string(attribute(*piece, "Extent")) +
                                    "' is not inside the WholeExtent '" +
                                    std::string(attribute(*image, "WholeExtent")) + "'",
                                ErrorContext{.file = path});
            // A piece VTK skips (an empty one, '0 -1') is not read; one that meets the whole
            // extent on each axis is, and one running backwards on an axis leaked the arrays
            // VTK made for it (found by fuzzing).
            bool read = true;
            for (int axis = 0; axis < 3; ++axis)
                read = read && extent[2 * axis] <= whole[2 * axis + 1] &&
                       extent[2 * axis + 1] >= whole[2 * axis];
            for (int axis = 0; read && axis < 3; ++axis)
                if (extent[2 * axis + 1] < extent[2 * axis])
                    throw Error("Piece " + std::to_string(j + 1) + ": its Extent '" +
                                    std::string(attribute(*piece, "Extent")) +
                                    "' runs backwards on axis " + "xyz"[axis] + " (" +
                                    std::to_string(extent[2 * axis]) + " to " +
                                    std::to_string(extent[2 * axis + 1]) + ")",
                                ErrorContext{.file = path});
        }
    }
    std::vector<vtkXMLDataElement*> arrays;
    collectArrays(*root, arrays);
    // Lines counted once, forward: the arrays come in the file's order.
    std::size_t counted = 0;
    int line = 1;
    for (vtkXMLDataElement* array : arrays) {
        // VTK reads an array with an offset from the appended data, whatever its format says
        // (found by fuzzing: format="cppended" and an offset was not checked, and VTK
        // allocated what its header said); an inline one is base64 when its format is
        // "binary", and ASCII otherwise.
        const std::string_view format = attribute(*array, "format");
        const bool isAppended = array->GetAttribute("offset") != nullptr;
        const bool isAscii = !isAppended && format != "binary";
        std::optional<DataStream> data;
        vtkTypeInt64 offset = 0;
        if (isAppended) {
            if (!array->GetScalarAttribute("offset", offset) || offset < 0)
                offset = -1;
            else
                data.emplace(
                    appended.substr(std::min<std::size_t>(std::size_t(offset), appended.size())),
                    appendedBase64);
        } else if (!isAscii) {
            data.emplace(std::string_view(file).substr(inlineDataPosition(file, *array)), true);
        }
        const auto tag = std::size_t(
            std::clamp<vtkTypeInt64>(array->GetXMLByteIndex(), 0, vtkTypeInt64(file.size())));
        if (tag > counted) {
            line += int(std::count(file.begin() + std::ptrdiff_t(counted),
                                   file.begin() + std::ptrdiff_t(tag), '\n'));
            counted = tag;
        }
        const std::string name(attribute(*array, "Name").empty() ? "(unnamed)"
                                                                 : attribute(*array, "Name"));
        const std::string element(array->GetName() ? array->GetName() : "DataArray");
        auto bad = [&](const std::string& what) {
            throw Error(element + " '" + name + "': " + what,
                        ErrorContext{.file = path, .line = line});
        };
        if (isAppended && offset < 0)
            bad("its offset '" + std::string(attribute(*array, "offset")) +
                "' is not a byte offset");
        const std::optional<std::uint64_t> expected = arrayBytes(*array);
        // VTK allocates every array before it reads any: no more than a stated limit, whatever
        // the data (compressed, it may inflate to it).
        if (expected && *expected > kMaxArrayBytes)
            bad("its " + std::string(attribute(*array, "type")) + " values of " +
                std::string(attribute(*array, "NumberOfComponents").empty()
                                ? "1"
                                : attribute(*array, "NumberOfComponents")) +
                " components make " + std::to_string(*expected) + " bytes, more than the " +
                std::to_string(kMaxArrayBytes >> 30) + " GiB an array may hold");
        if (isAscii) {
            // VTK reads an ASCII array's values up to the first that is not one, and fails on
            // fewer than the array needs, leaking the array (found by fuzzing).
            const std::uint64_t size = valueBytes(attribute(*array, "type"));
            if (!expected || size == 0) continue;
            const std::uint64_t values = asciiValues(file, inlineDataPosition(file, *array),
                                                     attribute(*array, "type"), *expected / size);
            if (values < *expected / size)
                bad("its ASCII data holds " + std::to_string(values) +
                    " values, but the array needs " + std::to_string(*expected / size));
            continue;
        }
        // Where the array's size is not known here, VTK still allocates what a header says:
        // no more than 64 MiB then.
        const std::uint64_t largest = std::max<std::uint64_t>(expected.value_or(0), 1u << 26);
        if (!compressed) {
            // One word, the byte count. VTK fails on fewer bytes than the array needs, and then
            // leaks the array (found by fuzzing).
            const std::optional<std::string> header = data->read(word);
            if (!header) bad("its data ends inside its byte count");
            const std::uint64_t bytes = value(*header, 0);
            if (bytes > data->left())
                bad("its header declares " + std::to_string(bytes) + " bytes, but " +
                    std::to_string(data->left()) + " follow");
            if (expected && bytes < *expected)
                bad("its header declares " + std::to_string(bytes) +
                    " bytes, but the array needs " + std::to_string(*expected));
            continue;
        }
        // Blocks, block size, last block's size (0: a whole block), each block's packed size.
        const std::optional<std::string> start = data->read(3 * word);
        if (!start) bad("its compressed data ends inside its header");
        const std::uint64_t blocks = value(*start, 0);
        const std::uint64_t blockSize = value(*start, 1);
        const std::uint64_t lastSize = value(*start, 2);
        if (blocks > data->left() / word)
            bad("its header declares " + std::to_string(blocks) + " compressed blocks, but " +
                std::to_string(data->left()) + " bytes follow");
        // VTK divides by the block size, reads block sizes past its list when the last block
        // is larger than the others, and allocates a block of each size to inflate into.
        if (blocks > 0 && (blockSize == 0 || lastSize > blockSize))
            bad("its block size " + std::to_string(blockSize) + " and last block size " +
                std::to_string(lastSize) + " do not make blocks");
        if (blocks == 0 && lastSize != 0) bad("it has no blocks but a last block size");
        if (blockSize > largest)
            bad("its block size " + std::to_string(blockSize) + " is larger than the array");
        const std::optional<std::string> sizes = data->read(std::size_t(blocks) * word);
        if (!sizes) bad("its compressed data ends inside its block sizes");
        std::uint64_t packed = 0;
        for (std::size_t b = 0; b < blocks; ++b)
            if (__builtin_add_overflow(packed, value(*sizes, b), &packed))
                bad("its block sizes add up past 2^64");
        if (packed > data->left())
            bad("its blocks declare " + std::to_string(packed) + " compressed bytes, but " +
                std::to_string(data->left()) + " follow");
        std::uint64_t unpacked = 0;
        if (blocks > 0 &&
            (__builtin_mul_overflow(blocks - 1, blockSize, &unpacked) ||
             __builtin_add_overflow(unpacked, lastSize ? lastSize : blockSize, &unpacked)))
            bad("its blocks add up past 2^64 bytes");
        if (expected && unpacked != *expected)
            bad("its blocks hold " + std::to_string(unpacked) + " bytes, but the array needs " +
                std::to_string(*expected));
    }
}

}  // namespace gratin::readers
