#pragma once

#include <QDialog>

#include "gratin/engine/core/NodeHandle.h"

class QLineEdit;
class QSpinBox;

namespace gratin::workbench {

/**
 * @brief Exports a group or a generic node as a node file (.gratin-node): a new node type with
 *        its own string id, version, name, library path and description, loaded by the node
 *        library from its directories (paper section 3, second level of programmability).
 */
class NodeExportDialog : public QDialog {
    Q_OBJECT

public:
    /** @param directory where the file goes by default (the first node directory) */
    NodeExportDialog(const QString& nodeName, const QString& directory, QWidget* parent = nullptr);
    NodeTypeInfo info() const;
    QString path() const;

private:
    QLineEdit* m_id;
    QSpinBox* m_version;
    QLineEdit* m_name;
    QLineEdit* m_libraryPath;
    QLineEdit* m_description;
    QLineEdit* m_file;
};

}  // namespace gratin::workbench
