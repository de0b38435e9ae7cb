#pragma once

#include <QDialog>
#include <QSize>
#include <QStringList>

class QLineEdit;
class QPlainTextEdit;
class QSpinBox;

namespace gratin::workbench {

/** @brief The workbench's preferences, kept in QSettings (node directories in Gratin's own
 *         settings file, which the CLI reads too). */
struct WorkbenchSettings {
    QStringList nodeDirectories;
    QString glslVersion = "450 core";   ///< of new generic nodes
    QSize defaultOutputSize{512, 512};  ///< of new pipelines
    static WorkbenchSettings load();
    void save() const;
};

/** @brief Edits WorkbenchSettings: node directories, GLSL version, default output size. */
class SettingsDialog : public QDialog {
    Q_OBJECT

public:
    explicit SettingsDialog(const WorkbenchSettings& settings, QWidget* parent = nullptr);
    WorkbenchSettings settings() const;

private:
    QPlainTextEdit* m_directories;
    QLineEdit* m_glsl;
    QSpinBox* m_width;
    QSpinBox* m_height;
};

}  // namespace gratin::workbench
