#include "panels/SettingsDialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

#include "gratin/engine/core/Log.h"
#include "gratin/engine/library/NodeLibrary.h"

namespace gratin::workbench {

WorkbenchSettings WorkbenchSettings::load() {
    WorkbenchSettings s;
    for (const std::string& dir : NodeLibrary::settingsNodePath())
        s.nodeDirectories << QString::fromStdString(dir);
    QSettings q;
    s.glslVersion = q.value("glslVersion", s.glslVersion).toString();
    s.defaultOutputSize = q.value("defaultOutputSize", s.defaultOutputSize).toSize();
    return s;
}

void WorkbenchSettings::save() const {
    std::vector<std::string> dirs;
    for (const QString& d : nodeDirectories)
        if (!d.trimmed().isEmpty()) dirs.push_back(d.trimmed().toStdString());
    try {
        NodeLibrary::setSettingsNodePath(dirs);
    } catch (const std::exception& e) {
        logError(std::string("cannot save the node directories: ") + e.what());
    }
    QSettings q;
    q.setValue("glslVersion", glslVersion);
    q.setValue("defaultOutputSize", defaultOutputSize);
}

SettingsDialog::SettingsDialog(const WorkbenchSettings& settings, QWidget* parent)
    : QDialog(parent),
      m_directories(new QPlainTextEdit(settings.nodeDirectories.join('\n'))),
      m_glsl(new QLineEdit(settings.glslVersion)),
      m_width(new QSpinBox),
      m_height(new QSpinBox) {
    setWindowTitle(tr("Preferences"));
    for (QSpinBox* s : {m_width, m_height}) s->setRange(1, 16384);
    m_width->setValue(settings.defaultOutputSize.width());
    m_height->setValue(settings.defaultOutputSize.height());
    auto* form = new QFormLayout;
    form->addRow(tr("Node directories\n(one per line)"), m_directories);
    form->addRow(tr("GLSL version of new generic nodes"), m_glsl);
    auto* size = new QHBoxLayout;
    size->addWidget(m_width);
    size->addWidget(new QLabel("×"));
    size->addWidget(m_height);
    form->addRow(tr("Default output size of new pipelines"), size);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("Node directories take effect on Reload library.")));
    layout->addWidget(buttons);
}

WorkbenchSettings SettingsDialog::settings() const {
    WorkbenchSettings s;
    s.nodeDirectories = m_directories->toPlainText().split('\n', Qt::SkipEmptyParts);
    s.glslVersion = m_glsl->text().trimmed();
    s.defaultOutputSize = QSize(m_width->value(), m_height->value());
    return s;
}

}  // namespace gratin::workbench
