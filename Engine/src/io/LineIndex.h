#pragma once

// Line numbers of XML elements, for errors that say where (internal to io/).
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "gratin/engine/core/Text.h"

namespace gratin {

/** @brief Turns byte offsets of a parsed text into 1-based line numbers. */
class LineIndex {
public:
    explicit LineIndex(const std::string& text);
    int lineAt(std::ptrdiff_t offset) const;
    int lineOf(const pugi::xml_node& node) const { return lineAt(node.offset_debug()); }

private:
    std::vector<std::ptrdiff_t> m_lineStarts;
};

}  // namespace gratin
