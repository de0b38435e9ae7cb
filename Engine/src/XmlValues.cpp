#include "XmlValues.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace gratin {

LineIndex::LineIndex(const std::string& text) {
    m_lineStarts.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') m_lineStarts.push_back(std::ptrdiff_t(i + 1));
}

int LineIndex::lineAt(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    auto it = std::upper_bound(m_lineStarts.begin(), m_lineStarts.end(), offset);
    return int(it - m_lineStarts.begin());
}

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

}  // namespace gratin
