#pragma once

#include <QWidget>
#include <functional>

class QCheckBox;
class QFormLayout;
class QLineEdit;
class QSpinBox;

namespace gratin {
class GenericNode;
}

namespace gratin::workbench {

class Document;

/**
 * @brief The settings of a node that are not parameters: the file of an image loader, an image
 *        saver or an object node (with a file browser), the output size override, and for
 *        generic nodes their ports, GLSL version and OpenGL settings (paper Figure 5). Each
 *        change is one undoable edit; a refused one (a port name that is no GLSL identifier)
 *        says why and shows the node's setting again.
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
    void addGenericSettings(QFormLayout* form, GenericNode& generic);
    /** Applies @p change to the generic node as an undoable edit labelled @p what. */
    void editGeneric(const QString& what, const std::function<void(GenericNode&)>& change);

    Document& m_doc;
    QString m_node;
    QLineEdit* m_file = nullptr;
    QCheckBox* m_fixedSize;
    QSpinBox* m_width;
    QSpinBox* m_height;
};

}  // namespace gratin::workbench
