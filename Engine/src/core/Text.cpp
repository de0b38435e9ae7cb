#include "gratin/engine/core/Text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gratin/engine/core/Error.h"

namespace gratin {
namespace {

std::string padded(int frame, int width) {
    std::string digits = std::to_string(std::abs(frame));
    if (int(digits.size()) < width) digits.insert(0, std::size_t(width) - digits.size(), '0');
    return (frame < 0 ? "-" : "") + digits;
}

}  // namespace

std::string formatFloat(float value) {
    char buffer[32];
    auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, r.ptr);
}

std::string formatDouble(double value) {
    char buffer[32];
    auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, r.ptr);
}

std::string formatBytes(std::size_t bytes) {
    static const char* const kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB"};
    double value = double(bytes);
    int unit = 0;
    while (value >= 1023.5 && unit < 4) {  // what would print as 1024 is the next unit
        value /= 1024.0;
        ++unit;
    }
    char buffer[32];
    // %.3g would turn 1000 to 1023 into exponents: from 100 up, whole numbers.
    std::snprintf(buffer, sizeof buffer, unit == 0 || value >= 100.0 ? "%.0f %s" : "%.3g %s", value,
                  kUnits[unit]);
    return buffer;
}

bool parseDouble(const char* text, double& value) {
    const char* end = text + std::strlen(text);
    auto r = std::from_chars(text, end, value);
    return r.ec == std::errc() && r.ptr == end && end != text && std::isfinite(value);
}

bool parseInt(const char* text, int& value) {
    const char* end = text + std::strlen(text);
    auto r = std::from_chars(text, end, value);
    return r.ec == std::errc() && r.ptr == end && end != text;
}

bool parseFloat(const char* text, float& value) {
    const char* end = text + std::strlen(text);
    auto r = std::from_chars(text, end, value);
    return r.ec == std::errc() && r.ptr == end && end != text && std::isfinite(value);
}

std::string framePath(const std::string& pattern, int frame) {
    const auto first = pattern.find('#');
    if (first != std::string::npos) {
        const auto last = pattern.find_first_not_of('#', first);
        const std::size_t width = (last == std::string::npos ? pattern.size() : last) - first;
        return pattern.substr(0, first) + padded(frame, int(width)) +
               (last == std::string::npos ? "" : pattern.substr(last));
    }
    const std::filesystem::path path(pattern);
    const std::string ext = path.extension().string();
    return pattern.substr(0, pattern.size() - ext.size()) + "-" + padded(frame, 4) + ext;
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t at; (at = text.find(separator, start)) != std::string::npos; start = at + 1)
        parts.push_back(text.substr(start, at - start));
    parts.push_back(text.substr(start));
    return parts;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
    std::string out;
    for (const std::string& item : items) {
        if (!out.empty()) out += separator;
        out += item;
    }
    return out;
}

std::string readFileText(const std::string& path, const std::string& what) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw Error("is a directory, not a " + what, ErrorContext{.file = path});
    if (!std::filesystem::exists(path, ec))
        throw Error("no such " + what, ErrorContext{.file = path});
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open the " + what, ErrorContext{.file = path});
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error("cannot read the " + what, ErrorContext{.file = path});
    return text.str();
}

std::string lowercaseExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace gratin
