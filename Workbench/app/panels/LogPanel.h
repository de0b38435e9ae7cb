#pragma once

#include <QPlainTextEdit>
#include <QSet>
#include <QString>

#include "gratin/engine/core/Log.h"

namespace gratin::workbench {

/** @brief The log dock: every engine message (node errors, shader warnings, loading reports)
 *         and the workbench's own, coloured by level (errors red, warnings amber), each warning
 *         once. Routes the engine log here while alive. */
class LogPanel : public QPlainTextEdit {
    Q_OBJECT

public:
    explicit LogPanel(QWidget* parent = nullptr);
    ~LogPanel() override;
    void append(LogLevel level, const QString& message);
    int errorCount() const { return m_errors; }

signals:
    void errorLogged(const QString& message);

private:
    LogSink m_previous;
    int m_errors = 0;
    QSet<QString> m_warned;
};

}  // namespace gratin::workbench
