#pragma once

#include <QWidget>
#include <functional>

class QCheckBox;
class QFormLayout;
class QLineEdit;
class QSpinBox;

namespace gratin {
class GenericNode;
class Setting;
}  // namespace gratin

namespace gratin::workbench {

class Document;

/**
 * @brief The settings of a node that are not parameters, generated from its declared settings
 *        (a file with a file picker filtered by the readers' extensions, an integer, a choice,
 *        a flag, a text, a size), then the output size override, and for generic nodes their
 *        ports, GLSL version and OpenGL settings (paper Figure 5). A plugin's node gets the same
 *        editor with no code here. Each change is one undoable edit; a refused one (a value out
 *        of range, a port name that is no GLSL identifier) says why.
 */
class NodeSettingsEditor : public QWidget {
    Q_OBJECT

public:
    NodeSettingsEditor(Document& doc, const QString& node, QWidget* parent = nullptr);
    /** @brief The field of the node's first file setting, nullptr for nodes without one. */
    QLineEdit* fileField() const { return m_file; }
    /** @brief Sets the node's first file setting (undoable); errors go to message(). */
    void setFile(const QString& path);

signals:
    void message(const QString& text);

private:
    void addSettingRow(QFormLayout* form, const Setting& setting);
    /** Sets declared setting @p setting (undoable); errors go to message(). */
    void set(const QString& setting, const QString& value);
    /** Shows the node's current value of @p setting in its field. */
    void showSetting(const QString& setting);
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
