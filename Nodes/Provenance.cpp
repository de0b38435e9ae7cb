#include "gratin/nodes/Provenance.h"

#include <epoxy/gl.h>
#include <openssl/evp.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/FileSettings.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/ImageSaverNode.h"

namespace gratin::nodes {
namespace {

constexpr const char* kPrefix = "gratin.";

/** Lines of @p text, each ended by '\n' as joinLines() writes them (no empty last line). */
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out = split(text, '\n');
    if (out.back().empty()) out.pop_back();
    return out;
}

std::string joinLines(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += item + "\n";
    return out;
}

}  // namespace

std::string Provenance::gratinVersion() {
    return GRATIN_VERSION;
}

ImageText Provenance::toText() const {
    std::string inputLines;
    for (const Input& i : inputs) inputLines += i.where + "\t" + i.given + "\t" + i.sha256 + "\n";
    return {{"gratin.pipeline", pipeline},
            {"gratin.pipeline-file", pipelineFile},
            {"gratin.assignments", joinLines(assignments)},
            {"gratin.sweep", joinLines(sweep)},
            {"gratin.frame", std::to_string(frame)},
            {"gratin.node", node},
            {"gratin.port", port},
            {"gratin.size", size},
            {"gratin.version", version},
            {"gratin.renderer", renderer},
            {"gratin.inputs", inputLines},
            {"gratin.written-by", writtenBy}};
}

std::optional<Provenance> Provenance::fromText(const ImageText& text) {
    auto field = [&](const char* key) -> const std::string* {
        for (const auto& [k, v] : text)
            if (k == std::string(kPrefix) + key) return &v;
        return nullptr;
    };
    const std::string* pipeline = field("pipeline");
    if (!pipeline) return std::nullopt;
    Provenance p;
    p.pipeline = *pipeline;
    auto get = [&](const char* key) { return field(key) ? *field(key) : std::string(); };
    p.pipelineFile = get("pipeline-file");
    p.assignments = lines(get("assignments"));
    p.sweep = lines(get("sweep"));
    if (!parseInt(get("frame").c_str(), p.frame)) p.frame = 0;
    p.node = get("node");
    p.port = get("port");
    p.size = get("size");
    p.version = get("version");
    p.renderer = get("renderer");
    p.writtenBy = get("written-by");
    for (const std::string& line : lines(get("inputs"))) {
        const auto first = line.find('\t'), last = line.rfind('\t');
        if (first == std::string::npos || first == last) continue;
        p.inputs.push_back({line.substr(0, first), line.substr(first + 1, last - first - 1),
                            line.substr(last + 1)});
    }
    return p;
}

std::string sha256OfFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error("cannot read: " + std::string(std::strerror(errno)),
                    ErrorContext{.file = path});
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(),
                                                                    EVP_MD_CTX_free);
    if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1)
        throw Error("cannot start a SHA-256 digest", ErrorContext{.file = path});
    std::array<char, 1 << 16> buffer;
    while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0)
        EVP_DigestUpdate(context.get(), buffer.data(), std::size_t(in.gcount()));
    if (in.bad()) throw Error("read error", ErrorContext{.file = path});
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    EVP_DigestFinal_ex(context.get(), digest, &length);
    static const char* const kHex = "0123456789abcdef";
    std::string hex;
    for (unsigned int i = 0; i < length; ++i) {
        hex += kHex[digest[i] >> 4];
        hex += kHex[digest[i] & 15];
    }
    return hex;
}

std::vector<Provenance::Input> recordInputs(const Graph& graph,
                                            std::map<std::string, std::string>* hashes) {
    std::vector<Provenance::Input> inputs;
    forEachFileSetting(graph, [&](const std::string& path, Node& n, const Setting& s) {
        if (s.fileMode() != FileMode::Read) return;
        const std::string file = n.resolvePath(s.text());
        namespace fs = std::filesystem;
        std::error_code error;
        // Never a device or a fifo that an image's pipeline names: /dev/zero never ends.
        const bool regular = fs::is_regular_file(file, error);
        const std::string key =
            regular
                ? file + "\n" + std::to_string(fs::file_size(file, error)) + "\n" +
                      std::to_string(fs::last_write_time(file, error).time_since_epoch().count())
                : file;
        std::string hash = "missing";
        if (hashes && hashes->count(key)) {
            hash = hashes->at(key);
        } else {
            if (regular) try {
                    hash = sha256OfFile(file);
                } catch (const Error&) {
                }
            if (hashes) (*hashes)[key] = hash;
        }
        inputs.push_back({path + ":" + s.name(), s.text(), hash});
    });
    return inputs;
}

bool holdsProvenance(const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    return ext == ".png" || ext == ".exr";
}

std::string nodePath(const Node& node) {
    std::string path = node.name();
    for (const Graph* g = node.graph(); g && g->group(); g = g->group()->graph())
        path = g->group()->name() + "/" + path;
    return path;
}

Provenance provenanceOfOutput(const Node& node, int port,
                              std::map<std::string, std::string>* hashes) {
    const Graph* top = node.graph();
    if (!top) throw Error("node '" + node.name() + "' is in no pipeline");
    while (top->group() && top->group()->graph()) top = top->group()->graph();
    Provenance p;
    p.pipeline = serializePipeline(*top);
    p.pipelineFile = top->pipelineFile();
    p.frame = top->frame();
    p.node = nodePath(node);
    p.port = node.outputNames().at(std::size_t(port));
    p.size = top->defaultOutputSize().toString();
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    p.renderer = version && renderer ? std::string("OpenGL ") + version + ", " + renderer
                                     : "unknown (no current GL context)";
    p.inputs = recordInputs(*top, hashes);
    return p;
}

Provenance provenanceOfSaver(const Node& saver, std::map<std::string, std::string>* hashes) {
    const Graph* graph = saver.graph();
    const std::optional<Endpoint> source = graph ? graph->source(saver.id(), 0) : std::nullopt;
    if (!source) throw Error("input 'image' is not connected");
    // Through savers before this one: they pass their input on, and write when they run.
    std::optional<Endpoint> feeding = source;
    while (graph->node(feeding->node).typeInfo().id == ImageSaverNode::kTypeId) {
        const auto before = graph->source(feeding->node, 0);
        if (!before) break;
        feeding = before;
    }
    Provenance p = provenanceOfOutput(graph->node(feeding->node), feeding->port, hashes);
    p.writtenBy = nodePath(saver);
    return p;
}

std::vector<std::string> changedInputs(const std::vector<Provenance::Input>& recorded,
                                       const Graph& graph) {
    const std::vector<Provenance::Input> now = recordInputs(graph);
    std::vector<std::string> changes;
    for (const Provenance::Input& then : recorded) {
        const auto it = std::find_if(now.begin(), now.end(), [&](const Provenance::Input& i) {
            return i.where == then.where;
        });
        const std::string what = then.where + " '" + then.given + "'";
        if (it == now.end())
            changes.push_back(what + ": no longer in the pipeline");
        else if (it->sha256 == "missing")
            changes.push_back(what + ": missing now (the image was made from a file of sha256 " +
                              then.sha256 + ")");
        else if (it->given != then.given)
            changes.push_back(what + ": now '" + it->given + "'");
        else if (it->sha256 != then.sha256)
            changes.push_back(what + ": changed since the image was made (sha256 " + then.sha256 +
                              " then, " + it->sha256 + " now)");
    }
    return changes;
}

}  // namespace gratin::nodes
