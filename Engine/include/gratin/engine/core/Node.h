#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/core/NodeHandle.h"
#include "gratin/engine/core/Parameter.h"
#include "gratin/engine/core/RasterMetadata.h"
#include "gratin/engine/core/Setting.h"
#include "gratin/engine/core/Size.h"

namespace gratin {

namespace gl {
class Texture2D;
}
class Graph;
struct Timeline;

/** @brief Typed id of a node in a graph; never reused for another node of that graph. */
enum class NodeId : std::uint32_t {};
inline constexpr NodeId kNoNode{0xffffffffu};

/**
 * @brief A node of the graph (paper Figure 11): init() allocates GPU resources, apply() renders
 *        into the outputs, clean() releases. Inputs and outputs are named ports; the textures on
 *        the edges belong to the producing node.
 *
 * The graph calls init() once the node is placed in a graph with a current GL context (when its
 * structure is rebuilt), then apply() whenever the node or something upstream changed.
 */
class Node {
public:
    explicit Node(const NodeHandle& handle);
    virtual ~Node();
    Node(const Node&) = delete;
    Node& operator=(const Node&) = delete;

    const NodeHandle& handle() const { return *m_handle; }
    const NodeTypeInfo& typeInfo() const { return m_handle->info(); }
    NodeId id() const { return m_id; }
    const std::string& name() const { return m_name; }

    const std::vector<std::string>& inputNames() const { return m_inputs; }
    const std::vector<std::string>& outputNames() const { return m_outputs; }
    int inputCount() const { return int(m_inputs.size()); }
    int outputCount() const { return int(m_outputs.size()); }
    /** @brief Index of the named port, -1 when there is none. */
    int inputIndex(const std::string& name) const;
    int outputIndex(const std::string& name) const;

    ParameterSet& parameters() { return m_parameters; }
    const ParameterSet& parameters() const { return m_parameters; }
    /** @brief Generic nodes accept parameters declared by the user (in files, in the UI). */
    virtual bool acceptsUserParameters() const { return false; }
    /** @brief Declares a user parameter; throws Error for nodes that take none. */
    virtual void addUserParameter(Parameter parameter);
    /** @brief Removes a user parameter; throws Error for nodes that take none. */
    virtual void removeUserParameter(const std::string& name);

    glm::vec2 position() const { return m_position; }
    void setPosition(glm::vec2 p) { m_position = p; }

    /** @brief Fixed output size, overriding "size of the first input, else the default". */
    const std::optional<Size>& sizeOverride() const { return m_sizeOverride; }
    void setSizeOverride(std::optional<Size> size);

    /**
     * @brief True when apply() reads the graph's time or frame itself, so every frame change
     *        must re-run the node (generic nodes whose code uses the `time` or `frame` uniform).
     *        Animated parameters need no such answer: a new value marks the node dirty.
     */
    virtual bool readsTime() const { return false; }
    /** @brief Told of every frame change, before readsTime() is asked (groups pass it on). */
    virtual void onFrameChanged(const Timeline& timeline, int frame);

    virtual void init() {}
    virtual void clean() {}
    virtual void apply() = 0;
    /**
     * @brief Frees the output textures and keeps the rest (programs, meshes, inner buffers): a
     *        batch render calls it once no node left to run reads them (Graph's transient
     *        outputs), and the next apply() allocates them again. Kinds that hold no outputs of
     *        their own (groups, loaders keeping their upload) keep the default, which does
     *        nothing and returns false.
     */
    virtual bool releaseOutputs() { return false; }

    /** @brief Texture of output @p port; nullptr before the first apply or for CPU-only nodes. */
    virtual const gl::Texture2D* outputTexture(int port) const;
    /** @brief Size of the outputs as last rendered (empty before the first apply). */
    virtual Size outputSize() const { return {}; }
    /**
     * @brief Georeferencing and value range of output @p port, nullptr for plain images. By
     *        default the first connected input's, unchanged: what passes data on (a saver, a
     *        group's ports) keeps it all. Generic nodes override: full-screen kinds keep the
     *        place only (their values are new, see derivedRaster()), mesh and splat kinds are
     *        no maps.
     */
    virtual const RasterMetadata* outputMetadata(int port) const;
    /** @brief What the node holds, in a few lines (a file's size and georeferencing), for
     *         `gratin info` and the workbench; "" when there is nothing to say. Needs no GPU. */
    virtual std::string summary() const { return {}; }

    /** @brief The node's declared settings (files, resolutions, orders ...; see Setting). */
    const SettingSet& settings() const { return m_settings; }
    /**
     * @brief Sets setting @p name from its text form (files, CLI, workbench, undo) and marks
     *        the node dirty when the value changed.
     * @throws Error naming the setting when there is none of that name or the value does not
     *         fit its declaration or is refused by the node.
     */
    void setSetting(const std::string& name, const std::string& text);

    /** @brief Asks the graph to re-run this node (and what is downstream) at next evaluation. */
    void markDirty();

    /** @brief The last error of this node (compile error, missing file, ...), "" when fine. */
    const std::string& error() const { return m_error; }
    void setError(std::string message) { m_error = std::move(message); }
    void clearError() { m_error.clear(); }

    Graph* graph() const { return m_graph; }
    /** @brief @p path as given when absolute, else relative to the graph's base directory
     *         (the pipeline file's folder); normalised. */
    std::string resolvePath(const std::string& path) const;

protected:
    /** @brief Declares a setting bound to this node's state (in the constructor). */
    void declareSetting(Setting setting) { m_settings.declare(std::move(setting)); }

    /**
     * @brief During apply(): true when what feeds the inputs may have changed since the last
     *        apply (a source re-ran, an edge or the default size changed); false when only this
     *        node's own parameters, code or inner state changed.
     */
    bool inputsChanged() const { return m_inputsChanged; }
    /** @brief Texture feeding input @p port, nullptr when unconnected or not rendered yet. */
    const gl::Texture2D* inputTexture(int port) const;
    /** @brief Metadata of what feeds input @p port, nullptr when none or unconnected. */
    const RasterMetadata* inputMetadata(int port) const;
    /** @brief Output size by policy: override, else first connected input's, else default (a
     *         kind whose inputs are not pictures to follow may say otherwise). */
    virtual Size resolveOutputSize() const;
    /** @brief The first input with something connected to it, -1 when none. */
    int firstConnectedInput() const;
    /** @brief Changes the ports (generic nodes); the graph drops edges of ports that vanished. */
    void setPorts(std::vector<std::string> inputs, std::vector<std::string> outputs);

private:
    friend class Graph;
    const NodeHandle* m_handle;
    std::shared_ptr<const NodeHandle> m_handleOwner;  ///< null for a handle not held by shared_ptr
    Graph* m_graph = nullptr;
    NodeId m_id = kNoNode;
    std::string m_name;
    std::vector<std::string> m_inputs;
    std::vector<std::string> m_outputs;
    ParameterSet m_parameters;
    SettingSet m_settings;
    glm::vec2 m_position{0.f};
    std::optional<Size> m_sizeOverride;
    std::string m_error;
    bool m_inputsChanged = false;
};

}  // namespace gratin
