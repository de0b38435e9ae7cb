#include "panels/NodeExportDialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

namespace gratin::workbench {

NodeExportDialog::NodeExportDialog(const QString& nodeName, const QString& directory,
                                   QWidget* parent)
    : QDialog(parent),
      m_id(new QLineEdit("user." + nodeName.toLower().replace(' ', '-'))),
      m_version(new QSpinBox),
      m_name(new QLineEdit(nodeName)),
      m_libraryPath(new QLineEdit("User/")),
      m_description(new QLineEdit),
      m_file(new QLineEdit(
          QDir(directory).filePath(nodeName.toLower().replace(' ', '-') + ".gratin-node"))) {
    setWindowTitle(tr("Export %1 as a node type").arg(nodeName));
    m_version->setRange(1, 1000000);
    m_id->setToolTip(
        tr("Written in pipelines that use the type; keep it when you make a new version"));
    m_libraryPath->setToolTip(tr("Folder of the node library where the type appears"));
    auto* browse = new QToolButton;
    browse->setText("…");
    connect(browse, &QToolButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, windowTitle(), m_file->text(),
                                                          tr("Node files (*.gratin-node)"));
        if (!path.isEmpty()) m_file->setText(path);
    });
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browse);
    auto* form = new QFormLayout;
    form->addRow(tr("Type id"), m_id);
    form->addRow(tr("Version"), m_version);
    form->addRow(tr("Name"), m_name);
    form->addRow(tr("Library path"), m_libraryPath);
    form->addRow(tr("Description"), m_description);
    form->addRow(tr("File"), fileRow);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

NodeTypeInfo NodeExportDialog::info() const {
    NodeTypeInfo info;
    info.id = m_id->text().trimmed().toStdString();
    info.version = m_version->value();
    info.name = m_name->text().trimmed().toStdString();
    info.path = m_libraryPath->text().trimmed().toStdString();
    info.description = m_description->text().trimmed().toStdString();
    return info;
}

QString NodeExportDialog::path() const {
    return m_file->text().trimmed();
}

}  // namespace gratin::workbench
