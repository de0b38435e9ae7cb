#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Image.h"
#include "gratin/engine/core/MeshData.h"
#include "gratin/engine/core/NodeRegistry.h"
#include "gratin/engine/core/VolumeData.h"
#include "gratin/engine/gl/HeadlessContext.h"

namespace gratin {

namespace nodes {
class GenericObjectNode;
class VolumeNode;
class ImageInputNode;
}  // namespace nodes

/** @brief An evaluation in which nodes failed: what() lists each, "node 'x': why". */
class EvaluationError : public Error {
public:
    struct Failure {
        std::string node;
        std::string message;
    };
    explicit EvaluationError(std::vector<Failure> failures);
    const std::vector<Failure>& failures() const { return m_failures; }

private:
    std::vector<Failure> m_failures;
};

/** @brief How a Pipeline is made. */
struct PipelineOptions {
    gl::HeadlessContext::Options context;
    /** Also the node files and plugins of NodeLibrary::searchPath() (the filters, the terrain
     *  nodes...); the types built into the engine and Nodes/ are always there. */
    bool nodeLibrary = true;
    /** Share the thread with other APIs' contexts (VTK's windows, from Python where no one
     *  calls releaseContext()): each call puts the context current on the thread aside, makes
     *  the pipeline's current, and makes the caller's current again at the end (none if none
     *  was). Without it the pipeline's context stays current between calls. */
    bool restoreCallersContext = false;
};

/**
 * @brief A pipeline for programs (Documentation/scripting.md): it owns the headless GL context,
 *        the node types (built-in, node library) and the graph, and destroys them in the right
 *        order, so a script needs no lifetime rule. Nodes are named by their instance names;
 *        ports by "node.port".
 *
 *     gratin::Pipeline p;
 *     auto& mesh = p.add<gratin::nodes::GenericObjectNode>("mesh");
 *     mesh.setMeshFile("statue.ply");
 *     p.add<gratin::GenericImageNode>("lambert") ...;
 *     p.connect("mesh.color", "lambert.normal");
 *     gratin::Image image = p.render("lambert");
 *
 * The context is current on the creating thread between calls; a program that draws with
 * another API in between (VTK's windows) calls releaseContext() before, or makes the pipeline
 * with PipelineOptions::restoreCallersContext. Every call that touches the GPU makes the
 * context current itself.
 */
class Pipeline {
public:
    using Options = PipelineOptions;

    /** @brief An empty pipeline. @throws Error when no GL context can be made (says why). */
    Pipeline();
    explicit Pipeline(Options options);
    /** @brief The pipeline of a .gratin file. @throws Error naming file and line. */
    explicit Pipeline(const std::string& file, Options options = {});
    ~Pipeline();
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;

    Graph& graph() { return *m_graph; }
    const Graph& graph() const { return *m_graph; }
    const NodeRegistry& registry() const { return *m_registry; }
    /** @brief Installs a node type of the program's own (or the VTK scene node's) for add().
     *  @throws Error when that id and version are installed already. */
    void addType(std::shared_ptr<NodeHandle> handle) { m_registry->add(std::move(handle)); }
    /** @brief Node files and plugins that did not load (the rest did). */
    const std::vector<std::string>& libraryErrors() const { return m_libraryErrors; }

    /** @name Building
     *  @{ */
    /** @brief Adds a node of type @p typeId (its newest version) named @p name (empty: a unique
     *         name from the type's). @throws Error for an unknown type or a taken name. */
    Node& add(const std::string& typeId, const std::string& name = "");
    /** @brief Adds a node of class @p N (its kTypeId), typed: add<GenericImageNode>("blur"). */
    template <class N>
    N& add(const std::string& name = "") {
        return cast<N>(add(N::kTypeId, name));
    }
    /** @brief An image input node holding @p image (see nodes::ImageInputNode). */
    nodes::ImageInputNode& addImage(const std::string& name, Image image);
    /** @brief An object node drawing @p mesh with the default shaders (normals computed when
     *         missing; framed). @throws Error for a mesh that cannot be drawn. */
    nodes::GenericObjectNode& addMesh(const std::string& name, MeshData mesh);
    /** @brief A volume node drawing @p volume with the default shader (composite through its
     *         "transfer" input; framed). @throws Error for a volume that cannot be drawn. */
    nodes::VolumeNode& addVolume(const std::string& name, VolumeData volume);
    /** @brief Removes node @p name and its edges. */
    void remove(const std::string& name);

    /** @brief The node named @p path ("group/inner" inside groups). @throws Error if none. */
    Node& node(const std::string& path);
    template <class N>
    N& node(const std::string& path) {
        return cast<N>(node(path));
    }

    /**
     * @brief Connects output @p from to input @p to, each "node.port", or "node" alone for a
     *        node with one output (or one input). @throws Error naming what is missing, an input
     *        that already has a source, or the cycle it would make.
     */
    void connect(const std::string& from, const std::string& to);
    /** @brief Removes the edge into @p to ("node.port"). */
    void disconnect(const std::string& to);
    /**
     * @brief Sets a parameter ("node.param") from its text ("0.5", "1 0 0 1") or a setting
     *        ("node:mesh"; a relative file is relative to the current directory), as
     *        `gratin render --set` does. @throws Error naming node and parameter.
     */
    void set(const std::string& target, const std::string& value);
    /** @} */

    /** @name Evaluating
     *  @{ */
    /** @brief Output size of nodes without inputs (default 512x512). */
    void setSize(Size size) { m_graph->setDefaultOutputSize(size); }
    /** @brief Goes to frame @p frame: animated parameters take their values there. */
    void setFrame(int frame) { m_graph->setFrame(frame); }
    /**
     * @brief Batch memory, as `gratin render` has it: with @p on false, each render() keeps only
     *        the node it reads and releases every other output once read (Graph's transient
     *        outputs), so texture memory follows the graph's width; a node released runs again
     *        when it is rendered later. True (the default) keeps every output, for code that
     *        reads nodes' textures itself.
     */
    void setKeepIntermediates(bool on);
    /**
     * @brief Runs what changed since the last evaluation, and nothing else.
     * @throws EvaluationError listing every node that failed (the others ran).
     */
    EvaluationStats evaluate();
    /**
     * @brief Evaluates, then reads output @p port of node @p node back (RGBA 32-bit float, top
     *        row first). An empty @p port is the node's first output.
     * @throws EvaluationError, or Error naming the node or port.
     */
    Image render(const std::string& node, const std::string& port = "");
    /**
     * @brief render(), written to @p file (EXR, PNG or GeoTIFF by its extension) with the
     *        provenance `gratin render` writes (the pipeline, its inputs' hashes, the frame):
     *        `gratin render FILE` makes the figure again. Relative paths are the process's.
     * @throws EvaluationError, or Error naming the node, the port or the file.
     */
    void writeImage(const std::string& file, const std::string& node, const std::string& port = "");
    /** @} */

    /** @brief Writes the pipeline as a .gratin file (images and meshes given in code are not
     *         kept: their nodes are). */
    void save(const std::string& file) const;

    /** @brief Makes the pipeline's context current on this thread. */
    void makeContextCurrent() { m_context->makeCurrent(); }
    /** @brief Leaves this thread without the pipeline's context (before another API draws). */
    void releaseContext() { m_context->releaseCurrent(); }

private:
    template <class N>
    N& cast(Node& n) {
        if (auto* typed = dynamic_cast<N*>(&n)) return *typed;
        throw Error("node '" + n.name() + "' is a " + n.typeInfo().id +
                    " node, not the class asked for");
    }
    void loadTypes(const Options& options);
    /** The context current for one call; the caller's made current again after the outermost
     *  one when asked (PipelineOptions::restoreCallersContext). */
    class CallScope;

    // Declared in the order of construction; destroyed backwards: the graph's GL objects go
    // while the context lives and is current.
    std::unique_ptr<gl::HeadlessContext> m_context;
    std::unique_ptr<NodeRegistry> m_registry;
    std::vector<std::string> m_libraryErrors;
    std::unique_ptr<Graph> m_graph;
    std::map<std::string, std::string> m_inputHashes;  // writeImage()'s, across calls
    bool m_restoreCallersContext = false;
    int m_callDepth = 0;
};

}  // namespace gratin
