#pragma once

// A node's <settings> element in pipeline and node files. Internal to the engine: nodes never
// see XML. Two mechanisms meet here, nothing else knows either:
// - declared settings (Node::settings()), one attribute each, for every node kind;
// - the generic kinds' own content (GLSL version, OpenGL settings, camera, ports, shaders),
//   which are structure and code rather than values, and the inner <graph> of a group.
#include <pugixml.hpp>

#include "PipelineXml.h"

namespace gratin {

/** @brief Reads <settings> into @p node; every error names the file, the line and the node.
 *  @param readGraph reads the <node> and <connection> children of an element into a graph */
void readNodeSettings(const XmlReader& reader, const pugi::xml_node& settings, Node& node,
                      const std::string& baseDirectory,
                      const std::function<void(const pugi::xml_node&, Graph&)>& readGraph);

/** @brief Writes the settings of @p node into the (empty) element @p settings. */
void writeNodeSettings(const Node& node, pugi::xml_node& settings);

}  // namespace gratin
