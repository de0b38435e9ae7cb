#include "NodeSettingsEditor.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSpinBox>
#include <QToolButton>

#include "Document.h"
#include "gratin/engine/Error.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/nodes/ImageLoaderNode.h"
#include "gratin/nodes/ImageSaverNode.h"

namespace gratin::workbench {

namespace {

/** The file setting of the node types that have one: its text and how to set it. */
struct FileSetting {
    std::string file;
    std::function<void(Node&, const std::string&)> set;
    const char* filter;
};

std::optional<FileSetting> fileSettingOf(Node& n) {
    if (auto* loader = dynamic_cast<nodes::ImageLoaderNode*>(&n))
        return FileSetting{loader->file(),
                           [](Node& m, const std::string& f) {
                               static_cast<nodes::ImageLoaderNode&>(m).setFile(f);
                           },
                           "Images (*.exr *.png *.jpg *.jpeg *.tif *.tiff);;All files (*)"};
    if (auto* saver = dynamic_cast<nodes::ImageSaverNode*>(&n))
        return FileSetting{saver->file(),
                           [](Node& m, const std::string& f) {
                               static_cast<nodes::ImageSaverNode&>(m).setFile(f);
                           },
                           "Images (*.exr *.png);;All files (*)"};
    if (auto* object = dynamic_cast<nodes::GenericObjectNode*>(&n))
        return FileSetting{object->meshFile(),
                           [](Node& m, const std::string& f) {
                               static_cast<nodes::GenericObjectNode&>(m).setMeshFile(f);
                           },
                           "Meshes (*.obj *.ply *.stl *.vtp *.vtk);;All files (*)"};
    return std::nullopt;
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
    if (const auto setting = fileSettingOf(*n)) {
        m_file = new QLineEdit(QString::fromStdString(setting->file));
        m_file->setObjectName("file");
        m_file->setToolTip(tr("Relative paths start at the pipeline file's folder"));
        auto* browse = new QToolButton;
        browse->setText("…");
        auto* row = new QHBoxLayout;
        row->addWidget(m_file, 1);
        row->addWidget(browse);
        form->addRow(tr("File"), row);
        connect(m_file, &QLineEdit::editingFinished, this, [this] { setFile(m_file->text()); });
        const QString filter = setting->filter;
        connect(browse, &QToolButton::clicked, this, [this, filter] {
            const QString path =
                QFileDialog::getOpenFileName(this, tr("File of %1").arg(m_node), QString(), filter);
            if (!path.isEmpty()) setFile(path);
        });
    }
    for (QSpinBox* s : {m_width, m_height}) s->setRange(1, 16384);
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
}

void NodeSettingsEditor::setFile(const QString& path) {
    Node* n = m_doc.node(m_node);
    if (!n) return;
    const auto setting = fileSettingOf(*n);
    if (!setting || setting->file == path.toStdString()) return;
    try {
        const auto set = setting->set;
        m_doc.editSettings(m_node, tr("Change the file of %1").arg(m_node),
                           [&](Node& node) { set(node, path.toStdString()); });
    } catch (const Error& e) {
        emit message(QString::fromUtf8(e.what()));
    }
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
        m_doc.editSettings(m_node, tr("Change the output size of %1").arg(m_node),
                           [&](Node& node) { node.setSizeOverride(size); });
    } catch (const Error& e) {
        emit message(QString::fromUtf8(e.what()));
    }
}

}  // namespace gratin::workbench
