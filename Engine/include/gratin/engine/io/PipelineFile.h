#pragma once

#include <memory>
#include <string>

#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/NodeRegistry.h"

namespace gratin {

/** @brief Version of the .gratin format this engine writes (and the newest it reads). */
inline constexpr int kPipelineFormatVersion = 1;

/**
 * @brief Builds a graph from .gratin XML text (format: Documentation/file-format.md).
 * @param fileName used in error messages and as the base of relative paths
 * @throws Error naming file and line (and the element, once the XML parses) for malformed XML,
 *         an unknown node type or version, a missing port, a value of the wrong type or a cycle. A
 * new graph is built each time, so a failure never leaves a half-loaded pipeline behind.
 */
std::unique_ptr<Graph> parsePipeline(const std::string& text, const NodeRegistry& registry,
                                     const std::string& fileName = "");

/** @brief Reads and parses a .gratin file (see parsePipeline). */
std::unique_ptr<Graph> loadPipeline(const std::string& path, const NodeRegistry& registry);

/** @brief The canonical text of a graph: parsing it and serializing again gives the same bytes. */
std::string serializePipeline(const Graph& graph);

/** @brief The <node> element of @p node alone (settings, parameters, code): what an edit of
 *         one node keeps to restore exactly that node. */
std::string serializeNode(const Node& node);
/**
 * @brief A node, outside any graph, from serializeNode() text; its name() is the one in the
 *        text. Relative paths of a group's inner graph start at @p baseDirectory.
 * @throws Error like parsePipeline().
 */
std::unique_ptr<Node> parseNode(const std::string& text, const NodeRegistry& registry,
                                const std::string& baseDirectory);

/** @brief Writes serializePipeline() to a temporary file, then renames it over @p path. */
void savePipeline(const Graph& graph, const std::string& path);

}  // namespace gratin
