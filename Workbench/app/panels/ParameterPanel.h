#pragma once

#include <QWidget>
#include <vector>

class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QCheckBox;
class QSlider;
class QToolButton;

namespace gratin {
class Parameter;
}

namespace gratin::workbench {

class Document;
class NodeSettingsEditor;

/**
 * @brief A widget for one parameter, by type: slider + number for float and int (over the
 *        parameter's range), checkbox, one field per component of vectors, colour picker, list
 *        of an enum; a keyframe toggle (sets or removes keys at the current frame).
 */
class ParameterEditor : public QWidget {
    Q_OBJECT

public:
    explicit ParameterEditor(const Parameter& parameter, QWidget* parent = nullptr);
    /** @brief Shows @p parameter's value (and whether it has a key at @p time), silently. */
    void showValue(const Parameter& parameter, double time);
    const QString& name() const { return m_name; }

signals:
    void edited(const QString& parameter, const std::vector<double>& value);
    void keyToggled(const QString& parameter, bool on);

private:
    std::vector<double> value() const;
    void emitEdited();

    QString m_name;
    int m_type;
    double m_min, m_max;
    QList<QWidget*> m_fields;  // per component; a slider leads for float/int
    QSlider* m_slider = nullptr;
    QToolButton* m_key;
    QToolButton* m_colour = nullptr;
    std::vector<double> m_colourValue;
    bool m_showing = false;
};

/** @brief The node interface panel: the selected node's parameters, and "Apply" when automatic
 *         updates are off. */
class ParameterPanel : public QWidget {
    Q_OBJECT

public:
    explicit ParameterPanel(Document& doc, QWidget* parent = nullptr);
    void setNode(const QString& path);
    const QString& node() const { return m_node; }
    ParameterEditor* editor(const QString& parameter) const;
    /** @brief The node's file and size settings (nullptr without node). */
    NodeSettingsEditor* settings() const { return m_settings; }
    /** @brief What the node holds (Node::summary(): a terrain's georeferencing), "" when it
     *         says nothing. */
    QString summary() const;

signals:
    void message(const QString& text);
    /** @brief The node was renamed from its name field; @p path is its new path. */
    void renamed(const QString& path);

private:
    void rebuild();
    void refreshValues();
    void refreshSummary();

    Document& m_doc;
    QString m_node;
    QLabel* m_title;
    QLineEdit* m_name;  ///< the node's name: edited here, renamed on Return or focus out
    QWidget* m_body;
    QFormLayout* m_form;
    QCheckBox* m_auto;
    QPushButton* m_apply;
    QList<ParameterEditor*> m_editors;
    NodeSettingsEditor* m_settings = nullptr;
    QLabel* m_summary = nullptr;
};

}  // namespace gratin::workbench
