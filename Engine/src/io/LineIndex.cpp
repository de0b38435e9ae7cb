#include "LineIndex.h"

#include <algorithm>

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

}  // namespace gratin
