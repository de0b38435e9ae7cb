#include "document/TemplateFiles.h"

#include <QDir>
#include <QFileInfo>

namespace gratin::workbench {

bool isTemplateFile(const QString& path) {
    const QFileInfo file(path);
    if (!file.exists()) return false;
    if (!file.isWritable() || !QFileInfo(file.absolutePath()).isWritable()) return true;
    // The examples of the tree this workbench was built from.
    const QString examples = QFileInfo(QStringLiteral(GRATIN_BUNDLED_EXAMPLES)).canonicalFilePath();
    const QString canonical = file.canonicalFilePath();
    return !examples.isEmpty() && canonical.startsWith(examples + QDir::separator());
}

}  // namespace gratin::workbench
