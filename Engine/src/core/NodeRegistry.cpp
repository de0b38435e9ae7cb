#include "gratin/engine/core/NodeRegistry.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Node.h"
#include "gratin/engine/core/Text.h"

namespace gratin {

const NodeHandle& NodeRegistry::add(std::shared_ptr<NodeHandle> handle) {
    const NodeTypeInfo& info = handle->info();
    if (info.id.empty()) throw Error("a node type needs a string id");
    auto& versions = m_types[info.id];
    if (versions.count(info.version))
        throw Error("node type '" + info.id + "' version " + std::to_string(info.version) +
                    " is already installed");
    const NodeHandle& added = *handle;
    versions.emplace(info.version, std::move(handle));
    return added;
}

const NodeHandle* NodeRegistry::find(const std::string& id, int version) const {
    auto type = m_types.find(id);
    if (type == m_types.end()) return nullptr;
    auto it = type->second.find(version);
    return it == type->second.end() ? nullptr : it->second.get();
}

const NodeHandle* NodeRegistry::findLatest(const std::string& id) const {
    auto type = m_types.find(id);
    if (type == m_types.end() || type->second.empty()) return nullptr;
    return type->second.rbegin()->second.get();
}

std::vector<int> NodeRegistry::versions(const std::string& id) const {
    std::vector<int> out;
    if (auto type = m_types.find(id); type != m_types.end())
        for (const auto& [version, handle] : type->second) out.push_back(version);
    return out;
}

std::unique_ptr<Node> NodeRegistry::create(const std::string& id, int version) const {
    if (const NodeHandle* handle = find(id, version)) return handle->createInstance();
    const std::vector<int> installed = versions(id);
    if (installed.empty()) throw Error("unknown node type '" + id + "'");
    std::vector<std::string> list;
    for (int v : installed) list.push_back(std::to_string(v));
    throw Error("version " + std::to_string(version) + " of node type '" + id +
                "' is not installed (installed: " + join(list) + ")");
}

std::vector<const NodeHandle*> NodeRegistry::handles() const {
    std::vector<const NodeHandle*> out;
    for (const auto& [id, versions] : m_types)
        for (const auto& [version, handle] : versions) out.push_back(handle.get());
    return out;
}

std::vector<std::shared_ptr<NodeHandle>> NodeRegistry::takeAll() {
    std::vector<std::shared_ptr<NodeHandle>> out;
    for (auto& [id, versions] : m_types)
        for (auto& [version, handle] : versions) out.push_back(std::move(handle));
    m_types.clear();
    return out;
}

}  // namespace gratin
