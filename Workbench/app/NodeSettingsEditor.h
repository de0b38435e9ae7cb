#pragma once

#include <QWidget>

class QCheckBox;
class QLineEdit;
class QSpinBox;

namespace gratin::workbench {

class Document;

/**
 * @brief The settings of a node that are not parameters: the file of an image loader, an image
 *        saver or an object node (with a file browser), and the output size override.
 */
class NodeSettingsEditor : public QWidget {
    Q_OBJECT

public:
    NodeSettingsEditor(Document& doc, const QString& node, QWidget* parent = nullptr);
    /** @brief The file field, nullptr for nodes without a file. */
    QLineEdit* fileField() const { return m_file; }
    /** @brief Sets the node's file (undoable); errors go to message(). */
    void setFile(const QString& path);

signals:
    void message(const QString& text);

private:
    void applySize();

    Document& m_doc;
    QString m_node;
    QLineEdit* m_file = nullptr;
    QCheckBox* m_fixedSize;
    QSpinBox* m_width;
    QSpinBox* m_height;
};

}  // namespace gratin::workbench
