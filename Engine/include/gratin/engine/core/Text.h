#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gratin {

/** @brief Shortest text that reads back as the same number. */
std::string formatFloat(float value);
std::string formatDouble(double value);
/** @brief A byte count for people, three significant digits: "512 B", "12.5 KiB", "3.42 MiB". */
std::string formatBytes(std::size_t bytes);
/** @brief Parses a whole text as an int / a finite float or double; false when it is not one. */
bool parseInt(const char* text, int& value);
bool parseFloat(const char* text, float& value);
bool parseDouble(const char* text, double& value);

/** @brief "a, b, c" (or with another separator). */
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");
/** @brief The pieces of @p text between each @p separator, empty ones included: join's inverse
 *         ("a,,b" → a, "", b; "" → one empty piece). */
std::vector<std::string> split(const std::string& text, char separator);

/**
 * @brief File name of @p frame in a sequence: a run of '#' in @p pattern becomes the frame number
 *        padded to that width ("out-####.png" -> "out-0042.png"); without '#', "-NNNN" is put
 *        before the extension ("out.png" -> "out-0042.png").
 */
std::string framePath(const std::string& pattern, int frame);

/**
 * @brief The whole contents of a file.
 * @param what what the file is, for the message ("pipeline file", "shader file")
 * @throws Error "cannot open the <what>" / "cannot read the <what>", naming the file
 */
std::string readFileText(const std::string& path, const std::string& what);

/** @brief Extension of a path with its dot, lower case: "Photo.PNG" -> ".png"; "" when none. */
std::string lowercaseExtension(const std::string& path);

}  // namespace gratin
