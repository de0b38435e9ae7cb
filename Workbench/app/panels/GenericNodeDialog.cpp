#include "panels/GenericNodeDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "graph/PortNames.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/NodeRegistry.h"
#include "gratin/engine/generic/GenericNode.h"
#include "panels/RenderSettingsFields.h"

namespace gratin::workbench {

std::unique_ptr<Node> makeGenericNode(const NodeRegistry& registry, const GenericNodeSpec& spec) {
    std::unique_ptr<Node> node = registry.create(spec.kind, 1);
    auto* generic = dynamic_cast<GenericNode*>(node.get());
    if (!generic) throw Error("'" + spec.kind + "' is not a generic node kind");
    try {
        generic->setPortNames(spec.inputs, spec.outputs);
    } catch (const Error& e) {
        throw Error(std::string("inputs / outputs: ") + e.what());
    }
    try {
        generic->setGlslVersion(spec.glslVersion);
    } catch (const Error& e) {
        throw Error(std::string("GLSL version: ") + e.what());
    }
    generic->setRenderSettings(spec.render);
    for (const auto& p : spec.parameters) {
        const auto type = parameterTypeFromString(p.type);
        if (!type) throw Error("parameter '" + p.name + "': unknown type '" + p.type + "'");
        try {
            Parameter parameter(p.name, *type);
            parameter.setRange(p.min, p.max);
            if (!p.defaultValue.empty()) parameter.setDefault(parameter.parse(p.defaultValue));
            generic->addUserParameter(std::move(parameter));
        } catch (const Error& e) {
            throw Error("parameter '" + p.name + "': " + e.what());
        }
    }
    for (gl::ShaderStage stage : generic->editableStages())
        generic->setSource(stage, generic->defaultSource(stage));
    return node;
}

GenericNodeDialog::GenericNodeDialog(const NodeRegistry& registry, const std::string& glslVersion,
                                     QWidget* parent)
    : QDialog(parent),
      m_registry(registry),
      m_kind(new QComboBox),
      m_inputs(new QLineEdit),
      m_outputs(new QLineEdit("result")),
      m_glsl(new QLineEdit(QString::fromStdString(glslVersion))),
      m_parameters(new QTableWidget(0, 5)) {
    setWindowTitle(tr("New generic node"));
    for (const NodeHandle* h : registry.handles())
        if (h->info().id.rfind("gratin.generic.", 0) == 0)
            m_kind->addItem(QString::fromStdString(h->info().name + " — " + h->info().description),
                            QString::fromStdString(h->info().id));
    m_inputs->setObjectName("inputs");
    m_outputs->setObjectName("outputs");
    m_inputs->setPlaceholderText(tr("comma-separated, e.g. image, mask"));
    m_parameters->setHorizontalHeaderLabels(
        {tr("name"), tr("type"), tr("default"), tr("min"), tr("max")});
    m_parameters->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    auto* addParameter = new QPushButton(tr("Add parameter"));
    auto* removeParameter = new QPushButton(tr("Remove parameter"));
    connect(addParameter, &QPushButton::clicked, this, [this] {
        const int row = m_parameters->rowCount();
        m_parameters->insertRow(row);
        auto* type = new QComboBox;
        for (const char* t : kUserParameterTypes) type->addItem(t);
        m_parameters->setItem(row, 0, new QTableWidgetItem(QString("param%1").arg(row + 1)));
        m_parameters->setCellWidget(row, 1, type);
        m_parameters->setItem(row, 2, new QTableWidgetItem("0"));
        m_parameters->setItem(row, 3, new QTableWidgetItem("0"));
        m_parameters->setItem(row, 4, new QTableWidgetItem("1"));
    });
    connect(removeParameter, &QPushButton::clicked, this,
            [this] { m_parameters->removeRow(m_parameters->currentRow()); });

    auto* form = new QFormLayout;
    form->addRow(tr("Kind"), m_kind);
    form->addRow(tr("Inputs"), m_inputs);
    form->addRow(tr("Outputs"), m_outputs);
    form->addRow(tr("GLSL version"), m_glsl);
    m_render = new RenderSettingsFields(form, RenderSettings{}, this);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Create"));
    connect(buttons, &QDialogButtonBox::accepted, this, &GenericNodeDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* parameterButtons = new QHBoxLayout;
    parameterButtons->addWidget(addParameter);
    parameterButtons->addWidget(removeParameter);
    parameterButtons->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("Parameters (uniforms of the generated header)")));
    layout->addWidget(m_parameters);
    layout->addLayout(parameterButtons);
    layout->addWidget(buttons);
}

GenericNodeSpec GenericNodeDialog::spec() const {
    GenericNodeSpec s;
    s.kind = m_kind->currentData().toString().toStdString();
    s.inputs = splitPortNames(m_inputs->text());
    s.outputs = splitPortNames(m_outputs->text());
    s.glslVersion = m_glsl->text().trimmed().toStdString();
    s.render = m_render->settings();
    for (int row = 0; row < m_parameters->rowCount(); ++row) {
        auto text = [&](int column) {
            return m_parameters->item(row, column) ? m_parameters->item(row, column)->text()
                                                   : QString();
        };
        s.parameters.push_back(
            {text(0).trimmed().toStdString(),
             static_cast<QComboBox*>(m_parameters->cellWidget(row, 1))->currentText().toStdString(),
             text(2).trimmed().toStdString(), text(3).toDouble(), text(4).toDouble()});
    }
    return s;
}

void GenericNodeDialog::accept() {
    try {
        m_node = makeGenericNode(m_registry, spec());
        QDialog::accept();
    } catch (const Error& e) {
        QMessageBox::warning(this, windowTitle(), QString::fromUtf8(e.what()));
    }
}

}  // namespace gratin::workbench
