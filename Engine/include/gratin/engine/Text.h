#pragma once

#include <string>
#include <vector>

namespace gratin {

/** @brief "a, b, c" (or with another separator). */
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");

/** @brief Extension of a path with its dot, lower case: "Photo.PNG" -> ".png"; "" when none. */
std::string lowercaseExtension(const std::string& path);

}  // namespace gratin
