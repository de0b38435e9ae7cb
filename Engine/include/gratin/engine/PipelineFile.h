#pragma once

#include <memory>
#include <string>

#include "gratin/engine/Graph.h"
#include "gratin/engine/NodeRegistry.h"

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

/** @brief Writes serializePipeline() to a temporary file, then renames it over @p path. */
void savePipeline(const Graph& graph, const std::string& path);

}  // namespace gratin
