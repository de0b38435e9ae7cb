#pragma once

#include <QString>
#include <QStringList>

namespace gratin::workbench {

/**
 * @brief How well @p label (a node type's "Folder/Name", or any text about it) answers
 *        @p query: each word of the query must start a word of the label ("generic im" finds
 *        "Generic/Image", "gauss" finds "Filter/Gaussian blur"), or failing that appear inside
 *        it; case is ignored. Returns -1 when a word is found nowhere, else a score: the
 *        higher, the better the label answers.
 */
int nodeTypeMatch(const QString& query, const QString& label);

/** @brief The labels that answer @p query, best first (ties in their order in @p labels). */
QStringList bestNodeTypeMatches(const QString& query, const QStringList& labels);

}  // namespace gratin::workbench
