#include "GltfCheck.h"

#include <vtk_jsoncpp.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin::readers {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& message) {
    throw Error(message, ErrorContext{.file = path});
}

std::uint32_t littleEndian32(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | std::uint8_t(bytes[at + std::size_t(i)]);
    return v;
}

/** The JSON text of a file, and the size of its binary chunk (a .glb's buffer 0). */
struct GltfParts {
    std::string json;
    std::uint64_t binaryChunk = 0;
    bool hasBinaryChunk = false;
};

GltfParts splitGlb(const std::string& path, const std::string& bytes) {
    constexpr std::uint32_t kMagic = 0x46546C67, kJson = 0x4E4F534A, kBin = 0x004E4942;
    if (bytes.size() < 20 || littleEndian32(bytes, 0) != kMagic)
        fail(path, "not a binary glTF file (no 'glTF' header)");
    if (littleEndian32(bytes, 4) != 2)
        fail(path, "binary glTF version " + std::to_string(littleEndian32(bytes, 4)) +
                       " (only 2 is supported)");
    if (littleEndian32(bytes, 8) != bytes.size())
        fail(path, "truncated binary glTF file: " + std::to_string(littleEndian32(bytes, 8)) +
                       " bytes declared, " + std::to_string(bytes.size()) + " found");
    GltfParts parts;
    for (std::size_t at = 12; at < bytes.size();) {
        if (at + 8 > bytes.size()) fail(path, "truncated chunk header in binary glTF file");
        const std::uint64_t length = littleEndian32(bytes, at),
                            type = littleEndian32(bytes, at + 4);
        if (at + 8 + length > bytes.size())
            fail(path,
                 "truncated binary glTF chunk: " + std::to_string(length) + " bytes declared");
        if (at == 12 && type != kJson) fail(path, "binary glTF file without its JSON chunk first");
        if (type == kJson && at == 12) parts.json = bytes.substr(at + 8, length);
        if (type == kBin && !parts.hasBinaryChunk) {
            parts.binaryChunk = length;
            parts.hasBinaryChunk = true;
        }
        at += 8 + length;
    }
    return parts;
}

/** jsoncpp's "* Line 1, Column 44\n  Missing '}'\n" as "Line 1, Column 44: Missing '}'". */
std::string oneLine(std::string text) {
    if (text.rfind("* ", 0) == 0) text.erase(0, 2);
    for (std::size_t at; (at = text.find("\n  ")) != std::string::npos;) text.replace(at, 3, ": ");
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    for (char& c : text)
        if (c == '\n') c = ' ';
    return text;
}

/** Bytes a base64 payload decodes to; -1 when it is not base64. */
std::int64_t base64Size(const std::string& payload) {
    if (payload.size() % 4 != 0) return -1;
    std::size_t padding = 0;
    for (std::size_t i = 0; i < payload.size(); ++i) {
        const char c = payload[i];
        const bool digit = std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
        if (c == '=' && i + 2 >= payload.size()) {
            ++padding;
            continue;
        }
        if (!digit || padding > 0) return -1;
    }
    return std::int64_t(payload.size() / 4 * 3 - padding);
}

class Checker {
public:
    Checker(const std::string& path, const Json::Value& root, const GltfParts& parts)
        : m_path(path), m_root(root), m_parts(parts) {}

    void run() {
        const std::string version = m_root["asset"]["version"].asString();
        if (version.empty()) fail(m_path, "not a glTF file (no asset.version)");
        if (version[0] != '2') fail(m_path, "glTF version " + version + " (only 2.x is supported)");
        checkBuffers();
        checkBufferViews();
        checkAccessors();
        checkMeshes();
        checkNodesAndScenes();
    }

private:
    const Json::Value& array(const char* name) const {
        const Json::Value& a = m_root[name];
        if (!a.isNull() && !a.isArray())
            fail(m_path, std::string("'") + name + "' is not an array");
        return a;
    }
    /** The integer member @p key of @p object (a non-negative one when it must be there). */
    std::int64_t integer(const Json::Value& object, const char* key, const std::string& what,
                         std::int64_t fallback = -1) const {
        const Json::Value& v = object[key];
        if (v.isNull()) {
            if (fallback < 0) fail(m_path, what + " has no '" + key + "'");
            return fallback;
        }
        if (!v.isIntegral() || v.asInt64() < 0)
            fail(m_path, what + ": '" + key + "' must be a non-negative integer");
        return v.asInt64();
    }
    /** Fails unless @p v is the index of an element of the array @p list. */
    void index(const Json::Value& v, const char* list, const std::string& what) const {
        if (!v.isIntegral() || v.asInt64() < 0)
            fail(m_path, what + ": its index into '" + list + "' must be a non-negative integer");
        if (v.asUInt64() >= m_root[list].size())
            fail(m_path, what + " refers to " + list + " " + std::to_string(v.asUInt64()) +
                             ", which does not exist (" + std::to_string(m_root[list].size()) +
                             " in the file)");
    }

    void checkBuffers() {
        const Json::Value& buffers = array("buffers");
        for (Json::ArrayIndex i = 0; i < buffers.size(); ++i) {
            const std::string what = "buffer " + std::to_string(i);
            const std::int64_t declared = integer(buffers[i], "byteLength", what);
            m_bufferLengths.push_back(declared);
            const std::int64_t found = bytesOf(buffers[i], i, what);
            if (found < declared)
                fail(m_path, what + " holds " + std::to_string(found) + " bytes, " +
                                 std::to_string(declared) + " declared (truncated?)");
        }
    }
    std::int64_t bytesOf(const Json::Value& buffer, Json::ArrayIndex i, const std::string& what) {
        if (!buffer.isMember("uri")) {
            if (i == 0 && m_parts.hasBinaryChunk) return std::int64_t(m_parts.binaryChunk);
            fail(m_path, what + " has no 'uri' and is not the binary chunk of a .glb");
        }
        const std::string uri = buffer["uri"].asString();
        if (uri.rfind("data:", 0) == 0) {
            const auto comma = uri.find(',');
            if (comma == std::string::npos ||
                uri.substr(0, comma).find(";base64") == std::string::npos)
                fail(m_path, what + ": only base64 data URIs are supported");
            const std::int64_t size = base64Size(uri.substr(comma + 1));
            if (size < 0) fail(m_path, what + ": its data URI is not valid base64");
            return size;
        }
        const fs::path file = fs::path(m_path).parent_path() / uri;
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
            fail(m_path, what + ": cannot open its file '" + uri + "' (no such file)");
        return std::int64_t(fs::file_size(file, ec));
    }

    void checkBufferViews() {
        const Json::Value& views = array("bufferViews");
        for (Json::ArrayIndex i = 0; i < views.size(); ++i) {
            const std::string what = "buffer view " + std::to_string(i);
            index(views[i]["buffer"], "buffers", what);
            const std::int64_t offset = integer(views[i], "byteOffset", what, 0);
            const std::int64_t length = integer(views[i], "byteLength", what);
            const std::int64_t buffer = m_bufferLengths[views[i]["buffer"].asUInt()];
            if (offset + length > buffer)
                fail(m_path, what + " ends at byte " + std::to_string(offset + length) +
                                 " of a buffer of " + std::to_string(buffer));
            m_viewLengths.push_back(length);
            m_viewStrides.push_back(integer(views[i], "byteStride", what, 0));
        }
    }

    static std::int64_t componentBytes(std::int64_t type) {
        switch (type) {
            case 5120:  // BYTE
            case 5121:  // UNSIGNED_BYTE
                return 1;
            case 5122:  // SHORT
            case 5123:  // UNSIGNED_SHORT
                return 2;
            case 5125:  // UNSIGNED_INT
            case 5126:  // FLOAT
                return 4;
        }
        return 0;
    }
    static std::int64_t components(const std::string& type) {
        if (type == "SCALAR") return 1;
        if (type == "VEC2") return 2;
        if (type == "VEC3") return 3;
        if (type == "VEC4" || type == "MAT2") return 4;
        if (type == "MAT3") return 9;
        if (type == "MAT4") return 16;
        return 0;
    }
    /** Fails unless @p count elements of @p bytes, @p stride apart from @p offset, fit @p view. */
    void fits(const Json::Value& view, std::int64_t offset, std::int64_t count, std::int64_t bytes,
              bool strided, const std::string& what) const {
        index(view, "bufferViews", what);
        const std::size_t v = view.asUInt();
        const std::int64_t stride = strided && m_viewStrides[v] > 0 ? m_viewStrides[v] : bytes;
        const std::int64_t end = count == 0 ? offset : offset + stride * (count - 1) + bytes;
        if (end > m_viewLengths[v])
            fail(m_path, what + " needs " + std::to_string(end) + " bytes of buffer view " +
                             std::to_string(v) + ", which has " + std::to_string(m_viewLengths[v]));
    }

    void checkAccessors() {
        const Json::Value& accessors = array("accessors");
        for (Json::ArrayIndex i = 0; i < accessors.size(); ++i) {
            const Json::Value& a = accessors[i];
            const std::string what = "accessor " + std::to_string(i);
            const std::int64_t componentSize = componentBytes(integer(a, "componentType", what));
            const std::int64_t n = components(a["type"].asString());
            if (componentSize == 0 || n == 0)
                fail(m_path,
                     what + ": unknown componentType or type '" + a["type"].asString() + "'");
            const std::int64_t count = integer(a, "count", what);
            // glTF allows an accessor of zeros without a buffer view; VTK 9.1's loader reads
            // through the view it assumes (found by fuzzing).
            if (!a.isMember("bufferView"))
                fail(m_path, what + " has no bufferView (VTK's glTF reader needs one)");
            fits(a["bufferView"], integer(a, "byteOffset", what, 0), count, componentSize * n, true,
                 what);
            if (!a.isMember("sparse")) continue;
            const Json::Value& sparse = a["sparse"];
            const std::int64_t changed = integer(sparse, "count", what + " (sparse)");
            const Json::Value& indices = sparse["indices"];
            fits(indices["bufferView"], integer(indices, "byteOffset", what, 0), changed,
                 componentBytes(integer(indices, "componentType", what + " (sparse indices)")),
                 false, what + " (sparse indices)");
            const Json::Value& values = sparse["values"];
            fits(values["bufferView"], integer(values, "byteOffset", what, 0), changed,
                 componentSize * n, false, what + " (sparse values)");
        }
    }

    void checkMeshes() {
        const Json::Value& meshes = array("meshes");
        for (Json::ArrayIndex m = 0; m < meshes.size(); ++m) {
            const Json::Value& primitives = meshes[m]["primitives"];
            for (Json::ArrayIndex p = 0; p < primitives.size(); ++p) {
                const std::string what =
                    "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
                const Json::Value& attributes = primitives[p]["attributes"];
                // vtkGLTFDocumentLoader dereferences the positions it assumes (found by fuzzing).
                if (!attributes.isObject() || !attributes.isMember("POSITION"))
                    fail(m_path, what + " has no POSITION attribute");
                for (const std::string& name : attributes.getMemberNames()) {
                    index(attributes[name], "accessors", what + " attribute " + name);
                    expectKind(attributes[name], name, what + " attribute " + name);
                }
                if (primitives[p].isMember("indices")) {
                    index(primitives[p]["indices"], "accessors", what + " indices");
                    expectKind(primitives[p]["indices"], "indices", what + " indices");
                }
            }
        }
    }

    /**
     * Fails unless the accessor @p v has a type and component type that glTF allows for
     * @p use (an attribute's name, or "indices"). VTK's loader reads each as the kind it
     * expects: positions read as indices crashed it (found by fuzzing). Attributes of other
     * names (an application's "_TEMPERATURE") may be of any kind.
     */
    void expectKind(const Json::Value& v, const std::string& use, const std::string& what) const {
        struct Kind {
            std::vector<std::string> types;
            std::vector<std::int64_t> components;
        };
        constexpr std::int64_t kByte = 5121, kShort = 5123, kInt = 5125, kFloat = 5126;
        static const std::map<std::string, Kind> kKinds = {
            {"indices", {{"SCALAR"}, {kByte, kShort, kInt}}},
            {"POSITION", {{"VEC3"}, {kFloat}}},
            {"NORMAL", {{"VEC3"}, {kFloat}}},
            {"TANGENT", {{"VEC4"}, {kFloat}}},
            {"TEXCOORD", {{"VEC2"}, {kFloat, kByte, kShort}}},
            {"COLOR", {{"VEC3", "VEC4"}, {kFloat, kByte, kShort}}},
            {"JOINTS", {{"VEC4"}, {kByte, kShort}}},
            {"WEIGHTS", {{"VEC4"}, {kFloat, kByte, kShort}}}};
        const auto kind = kKinds.find(use.substr(0, use.find('_')));
        if (kind == kKinds.end()) return;
        const Json::Value& accessor = m_root["accessors"][v.asUInt()];
        const std::string type = accessor["type"].asString();
        const std::int64_t component = accessor["componentType"].asInt64();
        const auto& k = kind->second;
        if (std::find(k.types.begin(), k.types.end(), type) == k.types.end() ||
            std::find(k.components.begin(), k.components.end(), component) == k.components.end())
            fail(m_path, what + ": accessor " + std::to_string(v.asUInt()) + " is " + type +
                             " of componentType " + std::to_string(component) +
                             ", which glTF does not allow there");
    }

    void checkNodesAndScenes() {
        const Json::Value& nodes = array("nodes");
        std::vector<std::int64_t> parents(nodes.size(), -1);
        for (Json::ArrayIndex i = 0; i < nodes.size(); ++i) {
            const std::string what = "node " + std::to_string(i);
            if (nodes[i].isMember("mesh")) index(nodes[i]["mesh"], "meshes", what);
            for (const Json::Value& child : nodes[i]["children"]) {
                index(child, "nodes", what);
                std::int64_t& parent = parents[child.asUInt()];
                if (parent >= 0)
                    fail(m_path, "node " + std::to_string(child.asUInt()) + " is a child of node " +
                                     std::to_string(parent) + " and of node " + std::to_string(i) +
                                     " (glTF nodes form trees: one parent at most)");
                parent = i;
            }
        }
        checkNodeDepths(parents);
        const Json::Value& scenes = array("scenes");
        for (Json::ArrayIndex i = 0; i < scenes.size(); ++i)
            for (const Json::Value& node : scenes[i]["nodes"])
                index(node, "nodes", "scene " + std::to_string(i));
        if (m_root.isMember("scene")) index(m_root["scene"], "scenes", "the default scene");
        if (scenes.empty()) fail(m_path, "the glTF file has no scene (nothing to draw)");
    }

    /**
     * Fails on a cycle of nodes, or a hierarchy deeper than kMaxNodeDepth: VTK 9.1's loader
     * (BuildGlobalTransforms) recurses once per level from each scene's nodes, for ever round a
     * cycle (a stack overflow; a node its own child, found by fuzzing) and out of stack down a
     * chain of 100,000 nodes.
     */
    void checkNodeDepths(const std::vector<std::int64_t>& parents) const {
        constexpr std::int64_t kMaxNodeDepth = 1000;
        std::vector<std::int64_t> depths(parents.size(), 0);  // 0: not known yet
        std::vector<std::size_t> path;
        for (std::size_t start = 0; start < parents.size(); ++start) {
            path.clear();
            std::int64_t above = 0;  // depth of the first node up the chain already known
            for (std::int64_t n = std::int64_t(start); n >= 0; n = parents[std::size_t(n)]) {
                if (depths[std::size_t(n)] > 0) {
                    above = depths[std::size_t(n)];
                    break;
                }
                if (depths[std::size_t(n)] < 0)  // on this chain already
                    fail(m_path, "node " + std::to_string(n) +
                                     " is its own ancestor (a cycle of children)");
                depths[std::size_t(n)] = -1;
                path.push_back(std::size_t(n));
            }
            for (auto it = path.rbegin(); it != path.rend(); ++it) {
                depths[*it] = ++above;
                if (above > kMaxNodeDepth)
                    fail(m_path, "node " + std::to_string(*it) + " lies more than " +
                                     std::to_string(kMaxNodeDepth) +
                                     " levels down the node hierarchy (VTK's glTF reader "
                                     "recurses once per level)");
            }
        }
    }

    const std::string& m_path;
    const Json::Value& m_root;
    const GltfParts& m_parts;
    std::vector<std::int64_t> m_bufferLengths, m_viewLengths, m_viewStrides;
};

}  // namespace

void checkGltf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open the mesh file");
    std::ostringstream contents;
    contents << in.rdbuf();
    const std::string bytes = contents.str();
    const GltfParts parts =
        lowercaseExtension(path) == ".glb" ? splitGlb(path, bytes) : GltfParts{bytes};
    Json::Value root;
    std::string errors;
    Json::CharReaderBuilder builder;
    std::istringstream json(parts.json);
    // VTK's loader parses the JSON again with the same defaults, which throw (uncaught there)
    // past 1000 nested arrays or objects (stackLimit): an abort, found by fuzzing. Refused
    // here, a file this parse reads is one VTK's reads.
    bool parsed = false;
    try {
        parsed = Json::parseFromStream(builder, json, &root, &errors);
    } catch (const Json::Exception& e) {
        const std::string what = e.what();
        fail(path, what.find("stackLimit") != std::string::npos
                       ? "corrupt glTF file: its JSON nests arrays or objects more than " +
                             builder.settings_["stackLimit"].asString() + " deep"
                       : "corrupt glTF file, its JSON does not parse: " + oneLine(what));
    }
    if (!parsed) fail(path, "corrupt glTF file, its JSON does not parse: " + oneLine(errors));
    if (!root.isObject()) fail(path, "corrupt glTF file: the JSON is not an object");
    try {
        Checker(path, root, parts).run();
    } catch (const Json::Exception& e) {
        // jsoncpp throws where a value is not of the kind asked for (a member of a number, say):
        // the file has a wrong structure somewhere (found by fuzzing).
        fail(path, std::string("corrupt glTF file: ") + oneLine(e.what()));
    }
}

}  // namespace gratin::readers
