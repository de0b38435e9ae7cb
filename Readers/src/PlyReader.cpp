#include "PlyReader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "gratin/engine/core/Error.h"

namespace gratin::readers {
namespace {

enum class Format { Ascii, LittleEndian, BigEndian };

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> typeNamed(const std::string& name) {
    static const std::map<std::string, Type> kTypes = {
        {"char", Type::Int8},      {"int8", Type::Int8},       {"uchar", Type::UInt8},
        {"uint8", Type::UInt8},    {"short", Type::Int16},     {"int16", Type::Int16},
        {"ushort", Type::UInt16},  {"uint16", Type::UInt16},   {"int", Type::Int32},
        {"int32", Type::Int32},    {"uint", Type::UInt32},     {"uint32", Type::UInt32},
        {"float", Type::Float32},  {"float32", Type::Float32}, {"double", Type::Float64},
        {"float64", Type::Float64}};
    const auto it = kTypes.find(name);
    return it == kTypes.end() ? std::nullopt : std::optional(it->second);
}

std::size_t sizeOf(Type type) {
    switch (type) {
        case Type::Int8:
        case Type::UInt8:
            return 1;
        case Type::Int16:
        case Type::UInt16:
            return 2;
        case Type::Int32:
        case Type::UInt32:
        case Type::Float32:
            return 4;
        case Type::Float64:
            return 8;
    }
    return 1;
}

struct Property {
    std::string name;
    Type type = Type::Float32;
    bool list = false;
    Type countType = Type::UInt8;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

/** Which element is being read ("vertex 12 of 100"), put in words only for an error: a string
 *  per element would cost more than reading it. */
struct Where {
    const std::string& element;
    std::uint64_t index = 0;
    std::uint64_t count = 0;

    std::string text() const {
        return element + " " + std::to_string(index) + " of " + std::to_string(count);
    }
};

/** The body, read value by value: binary with every byte checked, or ASCII words. */
class Body {
public:
    Body(std::string path, Format format, std::vector<char> bytes, std::size_t start)
        : m_path(std::move(path)), m_format(format), m_bytes(std::move(bytes)), m_at(start) {}

    /** The next value of @p type; @p where says what is being read, for the error. */
    double next(Type type, const Where& where) {
        return m_format == Format::Ascii ? nextWord(where) : nextBinary(type, where);
    }

private:
    [[noreturn]] void truncated(const Where& where) const {
        throw Error("truncated PLY file: it ends in " + where.text(), ErrorContext{.file = m_path});
    }

    double nextWord(const Where& where) {
        while (m_at < m_bytes.size() && std::isspace(static_cast<unsigned char>(m_bytes[m_at])))
            ++m_at;
        if (m_at >= m_bytes.size()) truncated(where);
        const char* begin = m_bytes.data() + m_at;
        const char* end = m_bytes.data() + m_bytes.size();
        double value = 0.0;
        const auto [stop, error] = std::from_chars(begin, end, value);
        if (error != std::errc() ||
            (stop < end && !std::isspace(static_cast<unsigned char>(*stop))))
            throw Error("not a number in " + where.text(), ErrorContext{.file = m_path});
        m_at = std::size_t(stop - m_bytes.data());
        return value;
    }

    template <class T>
    double read(const Where& where) {
        if (m_bytes.size() - m_at < sizeof(T)) truncated(where);
        std::array<char, sizeof(T)> raw;
        std::memcpy(raw.data(), m_bytes.data() + m_at, sizeof(T));
        m_at += sizeof(T);
        const bool swap =
            (m_format == Format::BigEndian) != (std::endian::native == std::endian::big);
        if (swap) std::reverse(raw.begin(), raw.end());
        T value;
        std::memcpy(&value, raw.data(), sizeof(T));
        return double(value);
    }

    double nextBinary(Type type, const Where& where) {
        switch (type) {
            case Type::Int8:
                return read<std::int8_t>(where);
            case Type::UInt8:
                return read<std::uint8_t>(where);
            case Type::Int16:
                return read<std::int16_t>(where);
            case Type::UInt16:
                return read<std::uint16_t>(where);
            case Type::Int32:
                return read<std::int32_t>(where);
            case Type::UInt32:
                return read<std::uint32_t>(where);
            case Type::Float32:
                return read<float>(where);
            case Type::Float64:
                return read<double>(where);
        }
        return 0.0;
    }

    std::string m_path;
    Format m_format;
    std::vector<char> m_bytes;
    std::size_t m_at;

public:
    std::uint64_t remaining() const { return m_bytes.size() - m_at; }
};

constexpr std::uint64_t kMaxElements = std::uint64_t(1) << 31;
constexpr double kMaxPolygon = 1024;  // vertices of one face

/** A value as the file writes it: whole numbers without a fraction. */
std::string formatNumber(double v) {
    std::ostringstream text;
    text << v;
    return text.str();
}

bool isInteger(Type type) {
    return type != Type::Float32 && type != Type::Float64;
}

}  // namespace

MeshData readPly(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open the mesh file", ErrorContext{.file = path});
    std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    // Errors of the header name its line; errors of the body name the element and its number.
    auto fail = [&](int line, const std::string& message) {
        throw Error(
            message,
            ErrorContext{.file = path, .line = line > 0 ? std::optional<int>(line) : std::nullopt});
    };
    // The header: lines up to end_header.
    std::size_t at = 0;
    int lineNumber = 0;
    auto nextLine = [&](std::string& line) {
        if (at >= bytes.size()) return false;
        const auto end = std::find(bytes.begin() + std::ptrdiff_t(at), bytes.end(), '\n');
        line.assign(bytes.begin() + std::ptrdiff_t(at), end);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        at = std::size_t(end - bytes.begin()) + (end == bytes.end() ? 0 : 1);
        ++lineNumber;
        return true;
    };
    std::string line;
    if (!nextLine(line) || line != "ply") fail(1, "not a PLY file (no 'ply' header)");
    std::optional<Format> format;
    std::vector<Element> elements;
    bool ended = false;
    while (!ended && nextLine(line)) {
        std::istringstream words(line);
        std::string word;
        words >> word;
        if (word == "format") {
            std::string name;
            words >> name;
            if (name == "ascii")
                format = Format::Ascii;
            else if (name == "binary_little_endian")
                format = Format::LittleEndian;
            else if (name == "binary_big_endian")
                format = Format::BigEndian;
            else
                fail(lineNumber, "unknown PLY format '" + name + "'");
        } else if (word == "element") {
            Element e;
            long long count = -1;
            if (!(words >> e.name >> count) || count < 0 || std::uint64_t(count) > kMaxElements)
                fail(lineNumber, "an element is 'element NAME COUNT' (COUNT from 0 to 2^31)");
            e.count = std::uint64_t(count);
            elements.push_back(std::move(e));
        } else if (word == "property") {
            if (elements.empty()) fail(lineNumber, "a property before any element");
            Property p;
            std::string type;
            words >> type;
            if (type == "list") {
                std::string countType, itemType;
                words >> countType >> itemType >> p.name;
                const auto c = typeNamed(countType), i = typeNamed(itemType);
                if (!c || !i || !isInteger(*c) || p.name.empty())
                    fail(lineNumber, "a list property is 'property list COUNT_TYPE TYPE NAME'");
                p.list = true;
                p.countType = *c;
                p.type = *i;
            } else {
                const auto t = typeNamed(type);
                words >> p.name;
                if (!t || p.name.empty()) fail(lineNumber, "unknown property type '" + type + "'");
                p.type = *t;
            }
            elements.back().properties.push_back(std::move(p));
        } else if (word == "end_header") {
            ended = true;
        } else if (word != "comment" && word != "obj_info" && !word.empty()) {
            fail(lineNumber, "unknown PLY header line: " + line);
        }
    }
    if (!ended) fail(lineNumber, "the PLY header has no end_header");
    if (!format) fail(lineNumber, "the PLY header has no format line");
    Body body(path, *format, std::move(bytes), at);

    MeshData mesh;
    std::uint64_t vertexCount = 0;
    bool haveVertices = false;
    for (const Element& e : elements) {
        const bool vertices = e.name == "vertex", faces = e.name == "face";
        if (vertices) {
            // Where each property goes: positions, normals, texture coordinates, colour, or an
            // attribute of its own.
            haveVertices = true;
            vertexCount = e.count;
            std::map<std::string, int> slot;  // property -> index in e.properties
            for (std::size_t i = 0; i < e.properties.size(); ++i)
                slot[e.properties[i].name] = int(i);
            for (const char* axis : {"x", "y", "z"})
                if (!slot.count(axis) || e.properties[std::size_t(slot[axis])].list)
                    fail(0, std::string("the vertices have no '") + axis + "' property");
            auto has = [&](std::initializer_list<const char*> names) {
                for (const char* n : names)
                    if (!slot.count(n) || e.properties[std::size_t(slot[n])].list) return false;
                return true;
            };
            const bool normals = has({"nx", "ny", "nz"});
            const char* uv[2] = {nullptr, nullptr};
            for (auto pair :
                 {std::pair{"u", "v"}, std::pair{"s", "t"}, std::pair{"texture_u", "texture_v"},
                  std::pair{"texture_s", "texture_t"}})
                if (has({pair.first, pair.second})) {
                    uv[0] = pair.first;
                    uv[1] = pair.second;
                    break;
                }
            const bool colour = has({"red", "green", "blue"});
            const bool alpha = colour && has({"alpha"});
            std::vector<std::string> known = {"x", "y", "z"};
            if (normals) known.insert(known.end(), {"nx", "ny", "nz"});
            if (uv[0]) known.insert(known.end(), {uv[0], uv[1]});
            if (colour) known.insert(known.end(), {"red", "green", "blue"});
            if (alpha) known.push_back("alpha");
            std::vector<int> attributeOf(e.properties.size(), -1);
            for (std::size_t i = 0; i < e.properties.size(); ++i) {
                const Property& p = e.properties[i];
                if (p.list || std::find(known.begin(), known.end(), p.name) != known.end())
                    continue;
                attributeOf[i] = int(mesh.attributes.size());
                mesh.attributes.push_back({p.name, 1, {}, {}});
            }
            int colourAttribute = -1;
            if (colour) {
                colourAttribute = int(mesh.attributes.size());
                mesh.attributes.push_back({"color", alpha ? 4 : 3, {}, {}});
            }
            // Enough bytes for the count before anything is allocated: a short header may
            // declare two billion vertices.
            std::uint64_t least = 0;
            for (const Property& p : e.properties)
                least += *format == Format::Ascii ? 2 : sizeOf(p.list ? p.countType : p.type);
            if (body.remaining() / std::max<std::uint64_t>(least, 1) < e.count)
                fail(0, "truncated PLY file: " + std::to_string(e.count) + " vertices declared, " +
                            std::to_string(body.remaining()) + " bytes left");
            mesh.positions.resize(std::size_t(e.count));
            if (normals) mesh.normals.resize(std::size_t(e.count));
            if (uv[0]) mesh.texcoords.resize(std::size_t(e.count));
            std::vector<double> values(e.properties.size());
            // The properties' places, looked up once (a missing one is never read).
            auto at = [&](const char* name) { return name && slot.count(name) ? slot[name] : 0; };
            const int x = at("x"), y = at("y"), z = at("z"), nx = at("nx"), ny = at("ny"),
                      nz = at("nz"), u = at(uv[0]), t = at(uv[1]);
            for (std::uint64_t v = 0; v < e.count; ++v) {
                const Where where{e.name, v, e.count};
                for (std::size_t i = 0; i < e.properties.size(); ++i) {
                    const Property& p = e.properties[i];
                    if (!p.list) {
                        values[i] = body.next(p.type, where);
                        continue;
                    }
                    const double n = body.next(p.countType, where);
                    if (!(n >= 0 && n <= kMaxPolygon) || n != std::floor(n))
                        fail(0, "a list of " + formatNumber(n) + " values in " + where.text());
                    for (int k = 0; k < int(n); ++k) body.next(p.type, where);
                }
                auto value = [&](int i) { return float(values[std::size_t(i)]); };
                mesh.positions[v] = {value(x), value(y), value(z)};
                if (normals) mesh.normals[v] = {value(nx), value(ny), value(nz)};
                if (uv[0]) mesh.texcoords[v] = {value(u), value(t)};
                for (std::size_t i = 0; i < e.properties.size(); ++i)
                    if (attributeOf[i] >= 0)
                        mesh.attributes[std::size_t(attributeOf[i])].values.push_back(
                            float(values[i]));
                if (colour) {
                    auto channel = [&](const char* name) {
                        const Property& p = e.properties[std::size_t(slot[name])];
                        const double scale = p.type == Type::UInt8    ? 255.0
                                             : p.type == Type::UInt16 ? 65535.0
                                                                      : 1.0;
                        return float(values[std::size_t(slot[name])] / scale);
                    };
                    auto& c = mesh.attributes[std::size_t(colourAttribute)].values;
                    c.insert(c.end(), {channel("red"), channel("green"), channel("blue")});
                    if (alpha) c.push_back(channel("alpha"));
                }
            }
        } else {
            // Faces (triangulated), and the elements read past (one without properties
            // holds nothing to read, whatever its count).
            if (e.properties.empty()) continue;
            int indexList = -1;
            if (faces)
                for (std::size_t i = 0; i < e.properties.size(); ++i)
                    if (e.properties[i].list && (e.properties[i].name == "vertex_indices" ||
                                                 e.properties[i].name == "vertex_index"))
                        indexList = int(i);
            if (faces && !haveVertices) fail(0, "the faces come before the vertices");
            std::vector<std::uint32_t> polygon;
            // Triangles mostly: three indices per face, reserved when the bytes left can hold
            // that many triangles (4 bytes at least each), and for at most 2^26 of them (768 MiB),
            // since a hostile file's first face may already be wrong.
            if (faces && indexList >= 0 && body.remaining() / 4 >= e.count)
                mesh.indices.reserve(
                    std::size_t(3 * std::min<std::uint64_t>(e.count, std::uint64_t(1) << 26)));
            for (std::uint64_t f = 0; f < e.count; ++f) {
                const Where where{e.name, f, e.count};
                for (std::size_t i = 0; i < e.properties.size(); ++i) {
                    const Property& p = e.properties[i];
                    if (!p.list) {
                        body.next(p.type, where);
                        continue;
                    }
                    const double n = body.next(p.countType, where);
                    if (!(n >= 0 && n <= kMaxPolygon) || n != std::floor(n))
                        fail(0, "a list of " + formatNumber(n) + " values in " + where.text());
                    polygon.clear();
                    for (int k = 0; k < int(n); ++k) {
                        const double index = body.next(p.type, where);
                        if (int(i) != indexList) continue;
                        if (index < 0 || index >= double(vertexCount) || index != std::floor(index))
                            fail(0, where.text() + " names vertex " + formatNumber(index) + " of " +
                                        std::to_string(vertexCount));
                        polygon.push_back(std::uint32_t(index));
                    }
                    for (std::size_t k = 2; int(i) == indexList && k < polygon.size(); ++k)
                        mesh.indices.insert(mesh.indices.end(),
                                            {polygon[0], polygon[k - 1], polygon[k]});
                }
            }
        }
    }
    if (mesh.indices.empty()) throw Error("the mesh has no triangles", ErrorContext{.file = path});
    for (VertexAttribute& a : mesh.attributes) a.range = valueRange(a.values);
    return mesh;
}

}  // namespace gratin::readers
