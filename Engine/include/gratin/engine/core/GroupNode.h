#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Node.h"

namespace gratin {

/**
 * @brief A subgraph folded into one node (paper 4.1). It is a Node outside and owns a Graph
 *        inside (composition rather than the paper's double inheritance: the inner graph keeps
 *        its own ids, names and topological lists). Its ports are proxy nodes of the inner graph:
 *        a GroupInputNode per input, whose output is the texture feeding the group's input, and
 *        a GroupOutputNode per output, whose input becomes the group's output — so no texture is
 *        copied. Groups nest.
 *
 * Edits inside (a parameter of an inner node) mark the group dirty in its graph; when the group
 * runs, its inner graph evaluates only what the edit reaches.
 */
class GroupNode final : public Node {
public:
    static constexpr const char* kTypeId = "gratin.group";
    static constexpr int kVersion = 1;
    /** @brief The handle of group nodes (also used to create groups, see groupNodes()). */
    static const NodeHandle& handle();

    explicit GroupNode(const NodeHandle& handle);
    ~GroupNode() override;

    Graph& inner() { return *m_inner; }
    const Graph& inner() const { return *m_inner; }
    /** @brief Re-reads the port names from the proxies (after editing the inner graph). */
    void refreshPorts();

    /** @brief Proxy node of input / output @p port in the inner graph. */
    NodeId inputProxy(int port) const { return m_inputProxies[std::size_t(port)]; }
    NodeId outputProxy(int port) const { return m_outputProxies[std::size_t(port)]; }

    void apply() override;
    void clean() override;
    void onFrameChanged(const Timeline& timeline, int frame) override;
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override;
    const RasterMetadata* outputMetadata(int port) const override;

    /** @brief Replaces the inner graph (a pipeline file's <graph>) and takes its ports from the
     *         proxies in it; throws Error when two ports have the same name. */
    void setInner(std::unique_ptr<Graph> inner);

    /** @brief The texture feeding input @p port of the group (for its input proxies). */
    const gl::Texture2D* groupInputTexture(int port) const { return inputTexture(port); }
    /** @brief The size of what feeds input @p port of the group (empty when nothing does). */
    Size groupInputSize(int port) const;
    /** @brief The metadata of what feeds input @p port of the group. */
    const RasterMetadata* groupInputMetadata(int port) const { return inputMetadata(port); }

private:
    void adoptInner();

    std::unique_ptr<Graph> m_inner;
    bool m_markedWhileApplying = false;
    std::vector<NodeId> m_inputProxies;
    std::vector<NodeId> m_outputProxies;
    bool m_applying = false;
};

/** @brief Stands for input `port` of its group inside the group's graph. */
class GroupInputNode final : public Node {
public:
    static constexpr const char* kTypeId = "gratin.group.input";
    static const NodeHandle& handle();

    explicit GroupInputNode(const NodeHandle& handle);
    const std::string& port() const { return m_port; }
    void setPort(std::string name) { m_port = std::move(name); }
    /** @brief The group whose input this is (set by the group). */
    void setGroup(const GroupNode* group, int index);

    void apply() override {}
    const gl::Texture2D* outputTexture(int port) const override;
    Size outputSize() const override;
    const RasterMetadata* outputMetadata(int port) const override;

private:
    std::string m_port;
    const GroupNode* m_group = nullptr;
    int m_index = -1;
};

/** @brief Stands for output `port` of its group: what feeds it is the group's output. */
class GroupOutputNode final : public Node {
public:
    static constexpr const char* kTypeId = "gratin.group.output";
    static const NodeHandle& handle();

    explicit GroupOutputNode(const NodeHandle& handle);
    const std::string& port() const { return m_port; }
    void setPort(std::string name) { m_port = std::move(name); }
    /** @brief The texture connected to this proxy's input. */
    const gl::Texture2D* source() const { return inputTexture(0); }

    void apply() override {}

private:
    std::string m_port;
};

}  // namespace gratin
