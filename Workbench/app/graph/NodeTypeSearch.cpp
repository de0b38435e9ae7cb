#include "graph/NodeTypeSearch.h"

#include <QRegularExpression>
#include <algorithm>
#include <vector>

namespace gratin::workbench {

int nodeTypeMatch(const QString& query, const QString& label) {
    static const QRegularExpression kSeparators("[^\\p{L}\\p{N}]+");
    const QStringList words = query.split(kSeparators, Qt::SkipEmptyParts);
    const QStringList labelWords = label.split(kSeparators, Qt::SkipEmptyParts);
    int score = 0;
    for (const QString& word : words) {
        const bool starts =
            std::any_of(labelWords.begin(), labelWords.end(),
                        [&](const QString& w) { return w.startsWith(word, Qt::CaseInsensitive); });
        if (starts)
            score += 2;
        else if (label.contains(word, Qt::CaseInsensitive))
            score += 1;
        else
            return -1;
    }
    return score;
}

QStringList bestNodeTypeMatches(const QString& query, const QStringList& labels) {
    std::vector<std::pair<int, int>> found;  // (score, index)
    for (int i = 0; i < labels.size(); ++i)
        if (const int score = nodeTypeMatch(query, labels[i]); score >= 0)
            found.emplace_back(score, i);
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    QStringList best;
    for (const auto& [score, index] : found) best << labels[index];
    return best;
}

}  // namespace gratin::workbench
