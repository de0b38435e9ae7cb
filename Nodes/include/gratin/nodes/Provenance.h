#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/io/ImageFile.h"

namespace gratin {
class Graph;
class Node;
}  // namespace gratin

namespace gratin::nodes {

/**
 * @brief What an image needs to be made again, carried in every PNG (iTXt) and EXR (string
 *        attributes) that `gratin render` writes, under the keys "gratin.*": the scientist's
 *        figure can be regenerated from the figure itself (`gratin render FIGURE.png`,
 *        `gratin extract FIGURE.png`).
 */
struct Provenance {
    /** @brief An input file as the pipeline names it, and the SHA-256 of its bytes then. */
    struct Input {
        std::string where;   ///< "node:setting", the node's path inside groups ("group/node")
        std::string given;   ///< the setting's text, as the pipeline gives it
        std::string sha256;  ///< hex; "missing" when it could not be read
        bool operator==(const Input&) const = default;
    };

    std::string pipeline;      ///< serializePipeline() of what was rendered (--set applied)
    std::string pipelineFile;  ///< its file, absolute: the base of relative paths ("" if none)
    std::vector<std::string> assignments;  ///< the --set values, and a variant's --vary values
    std::vector<std::string> sweep;        ///< a contact sheet's --vary options ("" otherwise)
    int frame = 0;
    std::string node;  ///< the node written
    std::string port;  ///< its output in a PNG ("" in an EXR: every output is a layer)
    std::string size;  ///< the default output size, "WxH"
    std::string version = gratinVersion();
    std::string renderer;  ///< the GL context's description
    std::vector<Input> inputs;
    /** @brief The saver node that wrote the image ("" when gratin render did): re-rendering
     *         leaves it out, so that the image is made again, not written again. */
    std::string writtenBy;

    ImageText toText() const;
    /** @brief The provenance an image's text holds; nullopt without "gratin.pipeline". */
    static std::optional<Provenance> fromText(const ImageText& text);

    /** @brief Gratin's version, from CMake's project version. */
    static std::string gratinVersion();
};

/**
 * @brief What an image of output @p port of @p node records: the pipeline it is part of (the
 *        top graph, even from inside a group), its file, frame and size, the node by path
 *        ("group/node" inside groups) and the output, the inputs' hashes (kept in @p hashes
 *        by file, size and time) and the renderer of the GL context, which must be current. A
 * script's images (Pipeline::writeImage) record this.
 */
Provenance provenanceOfOutput(const Node& node, int port,
                              std::map<std::string, std::string>* hashes = nullptr);

/**
 * @brief What a saver node's image records: provenanceOfOutput() of the output feeding
 *        @p saver (through any savers before it, which pass their input on), and the saver
 *        itself as writtenBy.
 * @throws Error when the saver's input is not connected.
 */
Provenance provenanceOfSaver(const Node& saver, std::map<std::string, std::string>* hashes);

/** @brief Whether an image file of @p path's kind carries provenance: PNG and EXR do. */
bool holdsProvenance(const std::string& path);

/** @brief The path of @p node from the top graph: "group/inner/node". */
std::string nodePath(const Node& node);

/** @brief Every file setting of @p graph's nodes (FileMode::Read, groups too), as given, with
 *         the SHA-256 of the file it names now (resolved from each node's base folder; only a
 *         regular file is read: a device or a fifo is recorded as "missing"). @p hashes, when
 *         given, keeps the hashes across calls (a sweep's variants, a saver's frames), by
 *         resolved path, size and modification time, so that a changed file is read again. */
std::vector<Provenance::Input> recordInputs(const Graph& graph,
                                            std::map<std::string, std::string>* hashes = nullptr);

/**
 * @brief One line for each input of @p recorded that is not the same in @p graph now: its file
 *        missing, or changed (another hash), or named otherwise; none when all are the same.
 *        Each line names the node, the setting and the file.
 */
std::vector<std::string> changedInputs(const std::vector<Provenance::Input>& recorded,
                                       const Graph& graph);

/** @brief SHA-256 of the file's bytes, in lower-case hex. @throws Error naming the file when it
 *         cannot be read. */
std::string sha256OfFile(const std::string& path);

}  // namespace gratin::nodes
