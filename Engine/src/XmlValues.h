#pragma once

#include <pugixml.hpp>
#include <string>
#include <vector>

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

/** @brief Shortest text that reads back as the same float. */
std::string formatFloat(float value);
std::string formatDouble(double value);
/** @brief Parses a whole attribute as an int / a float; false when it is not one. */
bool parseInt(const char* text, int& value);
bool parseFloat(const char* text, float& value);
bool parseDouble(const char* text, double& value);

}  // namespace gratin
