#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gratin {

class Node;

/** @brief What a node type tells about itself (paper's NodeHandle, Figure 11). */
struct NodeTypeInfo {
    std::string id;           ///< string id written in pipelines, e.g. "gratin.generic.image"
    int version = 1;          ///< written in pipelines; several versions may be installed
    std::string name;         ///< shown in the node library, e.g. "Image"
    std::string path;         ///< where it sits in the node library, e.g. "Generic/"
    std::string description;  ///< one line
    std::string help;         ///< longer text for the help panel
    std::vector<std::string> inputs;   ///< default input port names
    std::vector<std::string> outputs;  ///< default output port names
    std::string library;               ///< file the type comes from ("" for built into the engine)
};

/**
 * @brief A node type: its description and a factory for instances. Handles are held by
 *        std::shared_ptr (makeHandle(), NodeRegistry): each node made from one shares its
 *        ownership, so a node may outlive the registry or the temporary handle it came from.
 *        A handle not held so (a static) must outlive its nodes.
 */
class NodeHandle : public std::enable_shared_from_this<NodeHandle> {
public:
    virtual ~NodeHandle() = default;
    virtual const NodeTypeInfo& info() const = 0;
    /** @brief A new node of this type. */
    std::unique_ptr<Node> createInstance() const;
    /**
     * @brief A new node of this type's class that reports @p reported as its type: how a node
     *        file makes instances of the generic or group class under its own id.
     */
    virtual std::unique_ptr<Node> createInstanceAs(const NodeHandle& reported) const = 0;
};

/** @brief The common handle: a fixed description and a factory function. */
class BasicNodeHandle final : public NodeHandle {
public:
    using Factory = std::function<std::unique_ptr<Node>(const NodeHandle&)>;
    BasicNodeHandle(NodeTypeInfo info, Factory factory)
        : m_info(std::move(info)), m_factory(std::move(factory)) {}
    const NodeTypeInfo& info() const override { return m_info; }
    std::unique_ptr<Node> createInstanceAs(const NodeHandle& reported) const override;

private:
    NodeTypeInfo m_info;
    Factory m_factory;
};

/** @brief A handle creating nodes of class @p N, whose constructor takes the handle. */
template <class N>
std::shared_ptr<NodeHandle> makeNodeHandle(NodeTypeInfo info) {
    return std::make_shared<BasicNodeHandle>(
        std::move(info), [](const NodeHandle& h) { return std::make_unique<N>(h); });
}

}  // namespace gratin
