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
 *        resolved (a link at the end too), so neither escapes; a path that cannot be resolved
 *        is refused. See Documentation/reliability.md.
 */
void allowWritesInside(const std::string& folder);

/** @brief Whether a pipeline's own folder is one it may write into (yes by default). No for a
 *         pipeline an image carries: its folder is whatever the image says. */
void trustPipelineFolders(bool trusted);

/** @brief The folders allowWritesInside() added (absolute, links resolved), in order. */
std::vector<std::string> allowedWriteFolders();

/**
 * @throws Error naming @p path, the folders it may write to, and how to allow more, when the
 *         node may not write @p path (an absolute path, as the node resolved it). The refusal
 *         is also recorded for takeRefusedWrites().
 */
void checkWriteAllowed(const Node& node, const std::string& path);

/** @brief A write checkWriteAllowed() refused. */
struct RefusedWrite {
    std::string node;    ///< the node's name
    std::string path;    ///< where it would have written, links resolved
    std::string folder;  ///< that path's folder: what the user may allow
};
/** @brief The writes refused since the last call, oldest first: what the workbench asks the
 *         user about once an evaluation is over. */
std::vector<RefusedWrite> takeRefusedWrites();

}  // namespace gratin
