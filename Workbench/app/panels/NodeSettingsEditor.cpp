#include "panels/NodeSettingsEditor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>

#include "document/Document.h"
#include "graph/PortNames.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/generic/GenericNode.h"
#include "panels/GenericNodeDialog.h"
#include "panels/RenderSettingsFields.h"

namespace gratin::workbench {

namespace {

/** "Mesh files (*.obj *.ply);;All files (*)" from a file setting's declaration. */
QString fileFilter(const Setting& setting) {
    QStringList patterns;
    for (const std::string& extension : setting.extensions())
        patterns << "*." + QString::fromStdString(extension);
    QString kind = QString::fromUtf8(toString(setting.fileKind()));
    kind[0] = kind[0].toUpper();
    const QString all = QObject::tr("All files (*)");
    if (patterns.isEmpty()) return all;
    return QObject::tr("%1 files (%2)").arg(kind, patterns.join(' ')) + ";;" + all;
}

}  // namespace

NodeSettingsEditor::NodeSettingsEditor(Document& doc, const QString& node, QWidget* parent)
    : QWidget(parent),
      m_doc(doc),
      m_node(node),
      m_fixedSize(new QCheckBox(tr("Fixed output size"))),
      m_width(new QSpinBox),
      m_height(new QSpinBox) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    Node* n = doc.node(node);
    if (!n) return;
    for (const Setting& setting : n->settings()) addSettingRow(form, setting);
    for (QSpinBox* s : {m_width, m_height}) s->setRange(1, kMaxTextureSize);
    const auto size = n->sizeOverride();
    m_fixedSize->setChecked(size.has_value());
    m_width->setValue(size ? size->width : 512);
    m_height->setValue(size ? size->height : 512);
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(m_fixedSize);
    sizeRow->addWidget(m_width);
    sizeRow->addWidget(m_height);
    form->addRow(tr("Size"), sizeRow);
    m_width->setEnabled(size.has_value());
    m_height->setEnabled(size.has_value());
    connect(m_fixedSize, &QCheckBox::toggled, this, &NodeSettingsEditor::applySize);
    connect(m_width, &QSpinBox::editingFinished, this, &NodeSettingsEditor::applySize);
    connect(m_height, &QSpinBox::editingFinished, this, &NodeSettingsEditor::applySize);
    if (auto* generic = dynamic_cast<GenericNode*>(n)) addGenericSettings(form, *generic);
}

void NodeSettingsEditor::addSettingRow(QFormLayout* form, const Setting& setting) {
    const QString name = QString::fromStdString(setting.name());
    const QString label = QString::fromStdString(setting.label());
    const QString value = QString::fromStdString(setting.text());
    QWidget* field = nullptr;
    switch (setting.type()) {
        case SettingType::File:
        case SettingType::Text: {
            auto* line = new QLineEdit(value);
            connect(line, &QLineEdit::editingFinished, this,
                    [this, name, line] { set(name, line->text()); });
            field = line;
            if (setting.type() == SettingType::Text) break;
            if (!m_file) m_file = line;
            line->setToolTip(tr("Relative paths start at the pipeline file's folder"));
            auto* browse = new QToolButton;
            browse->setText("…");
            const QString filter = fileFilter(setting);
            const bool save = setting.fileMode() == FileMode::Write;
            connect(browse, &QToolButton::clicked, this, [this, name, label, filter, save] {
                const QString title = tr("%1 of %2").arg(label, m_node);
                const QString path =
                    save ? QFileDialog::getSaveFileName(this, title, QString(), filter)
                         : QFileDialog::getOpenFileName(this, title, QString(), filter);
                if (!path.isEmpty()) set(name, path);
            });
            auto* row = new QHBoxLayout;
            row->addWidget(line, 1);
            row->addWidget(browse);
            line->setObjectName("setting-" + name);
            form->addRow(label, row);
            return;
        }
        case SettingType::Integer: {
            auto* spin = new QSpinBox;
            spin->setRange(setting.minimum(), setting.maximum());
            spin->setValue(value.toInt());
            connect(spin, &QSpinBox::editingFinished, this,
                    [this, name, spin] { set(name, QString::number(spin->value())); });
            field = spin;
            break;
        }
        case SettingType::Enum: {
            auto* combo = new QComboBox;
            for (const std::string& item : setting.items())
                combo->addItem(QString::fromStdString(item));
            combo->setCurrentText(value);
            connect(combo, &QComboBox::activated, this,
                    [this, name, combo] { set(name, combo->currentText()); });
            field = combo;
            break;
        }
        case SettingType::Flag: {
            auto* check = new QCheckBox;
            check->setChecked(value == "true");
            connect(check, &QCheckBox::toggled, this,
                    [this, name](bool on) { set(name, on ? "true" : "false"); });
            field = check;
            break;
        }
        case SettingType::Size: {
            auto* line = new QLineEdit(value);
            line->setPlaceholderText("WxH");
            connect(line, &QLineEdit::editingFinished, this,
                    [this, name, line] { set(name, line->text()); });
            field = line;
            break;
        }
    }
    field->setObjectName("setting-" + name);
    field->setToolTip(QString::fromStdString(setting.help()));
    form->addRow(label, field);
}

void NodeSettingsEditor::set(const QString& setting, const QString& value) {
    try {
        m_doc.setSetting(m_node, setting, value);
    } catch (const Error& e) {
        emit message(QString::fromUtf8(e.what()));
        showSetting(setting);  // refused: the field shows what the node has
    }
}

void NodeSettingsEditor::showSetting(const QString& setting) {
    Node* n = m_doc.node(m_node);
    const Setting* s = n ? n->settings().find(setting.toStdString()) : nullptr;
    auto* field = findChild<QWidget*>("setting-" + setting);
    if (!s || !field) return;
    const QString value = QString::fromStdString(s->text());
    const QSignalBlocker quiet(field);
    if (auto* line = qobject_cast<QLineEdit*>(field))
        line->setText(value);
    else if (auto* spin = qobject_cast<QSpinBox*>(field))
        spin->setValue(value.toInt());
    else if (auto* combo = qobject_cast<QComboBox*>(field))
        combo->setCurrentText(value);
    else if (auto* check = qobject_cast<QCheckBox*>(field))
        check->setChecked(value == "true");
}

void NodeSettingsEditor::setFile(const QString& path) {
    Node* n = m_doc.node(m_node);
    if (!n) return;
    for (const Setting& s : n->settings())
        if (s.type() == SettingType::File) return set(QString::fromStdString(s.name()), path);
}

void NodeSettingsEditor::editGeneric(const QString& what,
                                     const std::function<void(GenericNode&)>& change) {
    try {
        m_doc.editNode(m_node, tr("Change the %1 of %2").arg(what, m_node),
                       [&](Node& n) { change(dynamic_cast<GenericNode&>(n)); });
    } catch (const Error& e) {
        emit message(QString::fromUtf8(e.what()));
    }
}

void NodeSettingsEditor::addGenericSettings(QFormLayout* form, GenericNode& generic) {
    auto* inputs = new QLineEdit(joinPortNames(generic.inputNames()));
    auto* outputs = new QLineEdit(joinPortNames(generic.outputNames()));
    auto* glsl = new QLineEdit(QString::fromStdString(generic.glslVersion()));
    inputs->setObjectName("inputs");
    outputs->setObjectName("outputs");
    inputs->setToolTip(tr("Comma-separated; each becomes a sampler of the header"));
    outputs->setToolTip(tr("Comma-separated; each becomes an output of the header"));
    form->addRow(tr("Inputs"), inputs);
    form->addRow(tr("Outputs"), outputs);
    form->addRow(tr("GLSL"), glsl);
    const auto editPorts = [this, inputs, outputs] {
        Node* n = m_doc.node(m_node);
        if (!n) return;
        const auto in = splitPortNames(inputs->text()), out = splitPortNames(outputs->text());
        if (in == n->inputNames() && out == n->outputNames()) return;
        editGeneric(tr("ports"), [&](GenericNode& g) { g.setPortNames(in, out); });
        if (Node* now = m_doc.node(m_node)) {  // refused: show what the node has
            inputs->setText(joinPortNames(now->inputNames()));
            outputs->setText(joinPortNames(now->outputNames()));
        }
    };
    connect(inputs, &QLineEdit::editingFinished, this, editPorts);
    connect(outputs, &QLineEdit::editingFinished, this, editPorts);
    connect(glsl, &QLineEdit::editingFinished, this, [this, glsl] {
        auto* g = dynamic_cast<GenericNode*>(m_doc.node(m_node));
        if (!g || g->glslVersion() == glsl->text().trimmed().toStdString()) return;
        const std::string version = glsl->text().trimmed().toStdString();
        editGeneric(tr("GLSL version"), [&](GenericNode& n) { n.setGlslVersion(version); });
        if (auto* now = dynamic_cast<GenericNode*>(m_doc.node(m_node)))
            glsl->setText(QString::fromStdString(now->glslVersion()));
    });

    auto* render = new RenderSettingsFields(form, generic.renderSettings(), this);
    connect(render, &RenderSettingsFields::edited, this, [this, render] {
        auto* g = dynamic_cast<GenericNode*>(m_doc.node(m_node));
        const RenderSettings s = render->settings();
        if (!g || s == g->renderSettings()) return;
        editGeneric(tr("OpenGL settings"), [&](GenericNode& n) { n.setRenderSettings(s); });
    });

    // User parameters: each is a uniform of the header.
    auto* name = new QLineEdit;
    name->setObjectName("newParameterName");
    name->setPlaceholderText(tr("name"));
    auto* type = new QComboBox;
    type->setObjectName("newParameterType");
    for (const char* t : kUserParameterTypes) type->addItem(t);
    auto* add = new QToolButton;
    add->setText(tr("Add"));
    add->setObjectName("addParameter");
    auto* addRow = new QHBoxLayout;
    addRow->addWidget(name, 1);
    addRow->addWidget(type);
    addRow->addWidget(add);
    form->addRow(tr("New parameter"), addRow);
    connect(add, &QToolButton::clicked, this, [this, name, type] {
        const std::string parameterName = name->text().trimmed().toStdString();
        const auto parameterType = parameterTypeFromString(type->currentText().toStdString());
        editGeneric(tr("parameters"), [&](GenericNode& g) {
            g.addUserParameter(Parameter(parameterName, *parameterType));
        });
    });
    if (generic.parameters().empty()) return;
    auto* existing = new QComboBox;
    for (const Parameter& p : generic.parameters())
        existing->addItem(QString::fromStdString(p.name()));
    auto* remove = new QToolButton;
    remove->setText(tr("Remove"));
    auto* removeRow = new QHBoxLayout;
    removeRow->addWidget(existing, 1);
    removeRow->addWidget(remove);
    form->addRow(tr("Parameter"), removeRow);
    connect(remove, &QToolButton::clicked, this, [this, existing] {
        const std::string parameterName = existing->currentText().toStdString();
        editGeneric(tr("parameters"),
                    [&](GenericNode& g) { g.removeUserParameter(parameterName); });
    });
}

void NodeSettingsEditor::applySize() {
    m_width->setEnabled(m_fixedSize->isChecked());
    m_height->setEnabled(m_fixedSize->isChecked());
    Node* n = m_doc.node(m_node);
    if (!n) return;
    std::optional<Size> size;
    if (m_fixedSize->isChecked()) size = Size{m_width->value(), m_height->value()};
    if (size == n->sizeOverride()) return;
    try {
        m_doc.setSizeOverride(m_node, size);
    } catch (const Error& e) {
        emit message(QString::fromUtf8(e.what()));
    }
}

}  // namespace gratin::workbench
