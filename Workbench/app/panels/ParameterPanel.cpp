#include "panels/ParameterPanel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "document/Document.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Parameter.h"
#include "gratin/nodes/TransferFunctionNode.h"
#include "panels/NodeSettingsEditor.h"
#include "panels/TransferFunctionEditor.h"

namespace gratin::workbench {

namespace {

constexpr int kSliderSteps = 1000;

bool hasKeyAt(const Parameter& p, double time) {
    for (int c : p.animatedComponents())
        for (const Keyframe& k : p.curve(c)->keys())
            if (std::abs(k.time - time) < 1e-9) return true;
    return false;
}

}  // namespace

ParameterEditor::ParameterEditor(const Parameter& p, QWidget* parent)
    : QWidget(parent),
      m_name(QString::fromStdString(p.name())),
      m_type(int(p.type())),
      m_min(p.minimum()),
      m_max(p.maximum()),
      m_key(new QToolButton) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    const ParameterType type = p.type();
    const auto addNumber = [&](bool integral) -> QWidget* {
        if (integral) {
            auto* spin = new QSpinBox;
            spin->setRange(-1000000000, 1000000000);
            connect(spin, &QSpinBox::valueChanged, this, &ParameterEditor::emitEdited);
            return spin;
        }
        auto* spin = new QDoubleSpinBox;
        spin->setRange(-1e30, 1e30);
        spin->setDecimals(4);
        spin->setSingleStep((m_max - m_min) > 0 ? (m_max - m_min) / 100.0 : 0.01);
        spin->setKeyboardTracking(false);
        connect(spin, &QDoubleSpinBox::valueChanged, this, &ParameterEditor::emitEdited);
        return spin;
    };
    switch (type) {
        case ParameterType::Float:
        case ParameterType::Int: {
            m_slider = new QSlider(Qt::Horizontal);
            m_slider->setRange(0, kSliderSteps);
            m_slider->setToolTip(tr("range %1 to %2").arg(m_min).arg(m_max));
            layout->addWidget(m_slider, 2);
            QWidget* number = addNumber(type == ParameterType::Int);
            m_fields << number;
            layout->addWidget(number, 1);
            connect(m_slider, &QSlider::valueChanged, this, [this](int step) {
                if (m_showing) return;
                const double v = m_min + (m_max - m_min) * step / kSliderSteps;
                m_showing = true;
                if (auto* d = qobject_cast<QDoubleSpinBox*>(m_fields[0])) d->setValue(v);
                if (auto* i = qobject_cast<QSpinBox*>(m_fields[0]))
                    i->setValue(int(std::lround(v)));
                m_showing = false;
                emitEdited();
            });
            break;
        }
        case ParameterType::Bool: {
            auto* box = new QCheckBox;
            connect(box, &QCheckBox::toggled, this, &ParameterEditor::emitEdited);
            m_fields << box;
            layout->addWidget(box);
            layout->addStretch();
            break;
        }
        case ParameterType::Enum: {
            auto* box = new QComboBox;
            for (const std::string& item : p.enumItems())
                box->addItem(QString::fromStdString(item));
            connect(box, &QComboBox::currentIndexChanged, this, &ParameterEditor::emitEdited);
            m_fields << box;
            layout->addWidget(box, 1);
            break;
        }
        case ParameterType::Color: {
            m_colour = new QToolButton;
            m_colour->setMinimumWidth(60);
            m_colour->setToolTip(tr("Pick a colour (RGBA)"));
            connect(m_colour, &QToolButton::clicked, this, [this] {
                const auto& c = m_colourValue;
                const QColor picked = QColorDialog::getColor(
                    QColor::fromRgbF(float(c[0]), float(c[1]), float(c[2]), float(c[3])), this,
                    tr("Colour of %1").arg(m_name), QColorDialog::ShowAlphaChannel);
                if (!picked.isValid()) return;
                m_colourValue = {picked.redF(), picked.greenF(), picked.blueF(), picked.alphaF()};
                emitEdited();
            });
            layout->addWidget(m_colour, 1);
            break;
        }
        default:  // vectors and matrices: one field per component
            for (int i = 0; i < p.size(); ++i) {
                QWidget* field = addNumber(isIntegral(type));
                m_fields << field;
                layout->addWidget(field);
            }
    }
    m_key->setCheckable(true);
    m_key->setText(QString::fromUtf8("◆"));
    m_key->setToolTip(tr("Keyframe at the current frame"));
    m_key->setObjectName("key");
    layout->addWidget(m_key);
    connect(m_key, &QToolButton::toggled, this, [this](bool on) {
        if (!m_showing) emit keyToggled(m_name, on);
    });
    showValue(p, 0.0);
}

std::vector<double> ParameterEditor::value() const {
    if (m_colour) return m_colourValue;
    std::vector<double> out;
    for (QWidget* w : m_fields) {
        if (auto* d = qobject_cast<QDoubleSpinBox*>(w))
            out.push_back(d->value());
        else if (auto* i = qobject_cast<QSpinBox*>(w))
            out.push_back(i->value());
        else if (auto* b = qobject_cast<QCheckBox*>(w))
            out.push_back(b->isChecked() ? 1 : 0);
        else if (auto* c = qobject_cast<QComboBox*>(w))
            out.push_back(c->currentIndex());
    }
    return out;
}

void ParameterEditor::emitEdited() {
    if (m_showing) return;
    if (m_slider) {
        m_showing = true;
        const double v = value()[0];
        m_slider->setValue(
            m_max > m_min ? int(std::lround((v - m_min) / (m_max - m_min) * kSliderSteps)) : 0);
        m_showing = false;
    }
    emit edited(m_name, value());
}

void ParameterEditor::showValue(const Parameter& p, double time) {
    m_showing = true;
    const int n = p.size();
    if (m_colour) {
        m_colourValue.assign(p.value().begin(), p.value().begin() + n);
        const QColor c = QColor::fromRgbF(float(p.component(0)), float(p.component(1)),
                                          float(p.component(2)), float(p.component(3)));
        m_colour->setStyleSheet(QString("background-color: %1").arg(c.name()));
        m_colour->setText(c.name());
    }
    for (int i = 0; i < m_fields.size() && i < n; ++i) {
        QWidget* w = m_fields[i];
        const double v = p.component(i);
        if (auto* d = qobject_cast<QDoubleSpinBox*>(w))
            d->setValue(v);
        else if (auto* s = qobject_cast<QSpinBox*>(w))
            s->setValue(int(v));
        else if (auto* b = qobject_cast<QCheckBox*>(w))
            b->setChecked(v != 0);
        else if (auto* c = qobject_cast<QComboBox*>(w))
            c->setCurrentIndex(int(v));
    }
    if (m_slider)
        m_slider->setValue(m_max > m_min ? int(std::lround((p.component(0) - m_min) /
                                                           (m_max - m_min) * kSliderSteps))
                                         : 0);
    m_key->setChecked(hasKeyAt(p, time));
    m_key->setStyleSheet(p.isAnimated() ? "color: #f0b040" : "");
    m_showing = false;
}

ParameterPanel::ParameterPanel(Document& doc, QWidget* parent)
    : QWidget(parent),
      m_doc(doc),
      m_title(new QLabel),
      m_name(new QLineEdit),
      m_body(new QWidget),
      m_form(new QFormLayout(m_body)),
      m_auto(new QCheckBox(tr("Update automatically"))),
      m_apply(new QPushButton(tr("Apply"))) {
    m_auto->setChecked(doc.autoUpdate());
    m_apply->setObjectName("apply");
    m_apply->setEnabled(false);
    auto* scroll = new QScrollArea;
    scroll->setWidget(m_body);
    scroll->setWidgetResizable(true);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(m_auto);
    bottom->addStretch();
    bottom->addWidget(m_apply);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    m_name->setObjectName("nodeName");
    m_name->setPlaceholderText(tr("name"));
    m_name->setToolTip(tr("The node's name: unique, without '/' or ':' (Return renames)"));
    m_name->hide();
    layout->addWidget(m_title);
    layout->addWidget(m_name);
    layout->addWidget(scroll, 1);
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        const QString wanted = m_name->text().trimmed();
        const QString current = m_node.section('/', -1);
        if (m_node.isEmpty() || wanted == current) return;
        try {
            const QString path = m_doc.renameNode(m_node, wanted);
            m_node = path;
            emit renamed(path);
        } catch (const std::exception& e) {
            emit message(tr("cannot rename %1: %2").arg(m_node, QString::fromUtf8(e.what())));
            m_name->setText(current);  // the field shows the node's name again
        }
    });
    layout->addLayout(bottom);
    connect(m_auto, &QCheckBox::toggled, this, [this](bool on) {
        m_doc.setAutoUpdate(on);
        m_apply->setEnabled(!on && m_doc.needsApply());
    });
    connect(m_apply, &QPushButton::clicked, this, [this] { m_doc.apply(); });
    connect(&doc, &Document::autoUpdateChanged, this, [this](bool on) {
        const QSignalBlocker quiet(m_auto);
        m_auto->setChecked(on);
        m_apply->setEnabled(!on && m_doc.needsApply());
    });
    connect(&doc, &Document::nodeChanged, this, [this](const QString& name) {
        if (name == m_node) refreshValues();
        m_apply->setEnabled(!m_doc.autoUpdate() && m_doc.needsApply());
    });
    connect(&doc, &Document::structureChanged, this, [this] {
        rebuild();
        m_apply->setEnabled(!m_doc.autoUpdate() && m_doc.needsApply());
    });
    connect(&doc, &Document::evaluated, this, [this] {
        m_apply->setEnabled(false);
        refreshSummary();  // a first run reads what the header alone could not tell
    });
    connect(&doc, &Document::frameChanged, this, &ParameterPanel::refreshValues);
    rebuild();
}

void ParameterPanel::setNode(const QString& path) {
    m_node = path;
    rebuild();
}

ParameterEditor* ParameterPanel::editor(const QString& parameter) const {
    for (ParameterEditor* e : m_editors)
        if (e->name() == parameter) return e;
    return nullptr;
}

void ParameterPanel::rebuild() {
    // Later, not now: rebuild() may run inside a slot of one of these widgets (an edit of the
    // node's settings rebuilds the pipeline).
    while (m_form->rowCount() > 0) {
        const QFormLayout::TakeRowResult row = m_form->takeRow(0);
        for (QLayoutItem* item : {row.labelItem, row.fieldItem}) {
            if (!item) continue;
            if (QWidget* widget = item->widget()) {
                widget->hide();
                widget->deleteLater();
            }
            delete item;
        }
    }
    m_editors.clear();
    m_settings = nullptr;
    Node* n = m_doc.node(m_node);
    m_name->setVisible(n != nullptr);
    if (!n) {
        m_title->setText(tr("Select a node to edit its parameters"));
        return;
    }
    m_name->setText(m_node.section('/', -1));
    m_title->setText(QString("<b>%1</b> — %2")
                         .arg(m_node.toHtmlEscaped(), QString::fromStdString(n->typeInfo().name)));
    if (n->parameters().empty()) m_form->addRow(new QLabel(tr("This node has no parameters.")));
    for (const Parameter& p : n->parameters()) {
        auto* editor = new ParameterEditor(p);
        editor->setObjectName("parameter-" + QString::fromStdString(p.name()));
        m_form->addRow(QString::fromStdString(p.label()), editor);
        m_editors << editor;
        connect(editor, &ParameterEditor::edited, this,
                [this](const QString& name, const std::vector<double>& value) {
                    try {
                        m_doc.setParameter(m_node, name, value);
                    } catch (const Error& e) {
                        emit message(QString::fromUtf8(e.what()));
                    }
                });
        connect(editor, &ParameterEditor::keyToggled, this, [this](const QString& name, bool on) {
            Node* node = m_doc.node(m_node);
            if (!node) return;
            const Parameter& param = node->parameters().at(name.toStdString());
            const double time = m_doc.graph().time();
            m_doc.undoStack().beginMacro(on ? tr("Set key") : tr("Remove key"));
            try {
                for (int c = 0; c < param.size(); ++c) {
                    Curve curve = param.curve(c) ? *param.curve(c) : Curve{};
                    if (on) {
                        Keyframe key;
                        key.time = time;
                        key.value = param.component(c);
                        curve.setKey(key);
                    } else {
                        curve.removeKey(time);
                    }
                    m_doc.setCurve(m_node, name, c, curve);
                }
            } catch (const Error& e) {
                emit message(QString::fromUtf8(e.what()));
            }
            m_doc.undoStack().endMacro();
        });
    }
    // A transfer function is edited on its curve, over the histogram of its volume.
    if (dynamic_cast<nodes::TransferFunctionNode*>(n)) {
        auto* ramp = new TransferFunctionEditor(m_doc, m_node);
        connect(ramp, &TransferFunctionEditor::message, this, &ParameterPanel::message);
        m_form->addRow(ramp);
    }
    // The node's settings after its parameters, which are what one tweaks most.
    auto* group = new QGroupBox(tr("Settings"));
    auto* groupLayout = new QVBoxLayout(group);
    m_settings = new NodeSettingsEditor(m_doc, m_node);
    connect(m_settings, &NodeSettingsEditor::message, this, &ParameterPanel::message);
    groupLayout->addWidget(m_settings);
    m_form->addRow(group);
    // What the node holds, read-only and selectable (a CRS to copy into a GIS).
    m_summary = new QLabel;
    m_summary->setObjectName("nodeSummary");
    m_summary->setWordWrap(true);
    m_summary->setTextFormat(Qt::PlainText);  // file names and GDAL's messages, not markup
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_form->addRow(m_summary);
    refreshValues();
}

void ParameterPanel::refreshSummary() {
    const Node* n = m_doc.node(m_node);
    if (!n || !m_summary) return;
    m_summary->setText(QString::fromStdString(n->summary()));
    m_summary->setVisible(!m_summary->text().isEmpty());
}

QString ParameterPanel::summary() const {
    return m_summary ? m_summary->text() : QString();
}

void ParameterPanel::refreshValues() {
    Node* n = m_doc.node(m_node);
    if (!n) return;
    refreshSummary();
    for (ParameterEditor* e : m_editors)
        if (const Parameter* p = n->parameters().find(e->name().toStdString()))
            e->showValue(*p, m_doc.graph().time());
}

}  // namespace gratin::workbench
