#pragma once

#include <QString>
#include <QStringList>
#include <string>
#include <vector>

namespace gratin::workbench {

/** @brief "a, b" → {"a", "b"}: port names as typed in a field (empty parts dropped). */
inline std::vector<std::string> splitPortNames(const QString& text) {
    std::vector<std::string> out;
    for (const QString& part : text.split(',', Qt::SkipEmptyParts))
        if (!part.trimmed().isEmpty()) out.push_back(part.trimmed().toStdString());
    return out;
}

/** @brief {"a", "b"} → "a, b". */
inline QString joinPortNames(const std::vector<std::string>& names) {
    QStringList out;
    for (const std::string& n : names) out << QString::fromStdString(n);
    return out.join(", ");
}

}  // namespace gratin::workbench
