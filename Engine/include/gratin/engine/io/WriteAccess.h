#pragma once

#include <string>
#include <vector>

#include "gratin/engine/core/Node.h"

namespace gratin {

/**
 * @brief Where the nodes of a pipeline may write files (a saver node): a pipeline may come
 *        from anyone, so one loaded from a file writes only inside that file's folder and the
 *        folders the user allowed. A graph built in code (no file, no base directory) is the
 *        program's own and writes anywhere. Paths are compared once '..' and symbolic links are
 *        resolved, so neither escapes. See Documentation/reliability.md.
 */
void allowWritesInside(const std::string& folder);

/** @brief The folders allowWritesInside() added (absolute, links resolved), in order. */
std::vector<std::string> allowedWriteFolders();

/**
 * @throws Error naming @p path, the folders it may write to, and how to allow more, when the
 *         node may not write @p path (an absolute path, as the node resolved it).
 */
void checkWriteAllowed(const Node& node, const std::string& path);

}  // namespace gratin
