#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gratin/engine/core/NodeHandle.h"

namespace gratin {

/**
 * @brief The installed node types, by string id and version. Several versions of one id live
 *        side by side, so pipelines saved with an older version keep loading.
 */
class NodeRegistry {
public:
    /** @brief Installs a type; throws Error when that id and version are already installed. */
    const NodeHandle& add(std::shared_ptr<NodeHandle> handle);

    /** @brief The handle of @p id at @p version, nullptr when not installed. */
    const NodeHandle* find(const std::string& id, int version) const;
    /** @brief The newest installed version of @p id, nullptr when none. */
    const NodeHandle* findLatest(const std::string& id) const;
    /** @brief Installed versions of @p id, ascending (empty when unknown). */
    std::vector<int> versions(const std::string& id) const;

    /**
     * @brief Creates an instance of @p id at @p version.
     * @throws Error "unknown node type" or "version N of type X is not installed (installed:
     *         1, 2)".
     */
    std::unique_ptr<Node> create(const std::string& id, int version) const;

    /** @brief Every installed handle, ordered by id then version. */
    std::vector<const NodeHandle*> handles() const;

    /** @brief Removes and returns every handle (to move types from one registry to another). */
    std::vector<std::shared_ptr<NodeHandle>> takeAll();

private:
    std::map<std::string, std::map<int, std::shared_ptr<NodeHandle>>> m_types;
};

}  // namespace gratin
