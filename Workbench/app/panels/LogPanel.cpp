#include "panels/LogPanel.h"

#include <QDateTime>
#include <QFontDatabase>
#include <QMetaObject>

namespace gratin::workbench {

LogPanel::LogPanel(QWidget* parent) : QPlainTextEdit(parent) {
    setReadOnly(true);
    setObjectName("log");
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setMaximumBlockCount(5000);
    m_previous = setLogSink([this](LogLevel level, const std::string& message) {
        // Messages may come from any thread (driver debug callbacks): hop to the GUI thread.
        QMetaObject::invokeMethod(
            this, [this, level, text = QString::fromStdString(message)] { append(level, text); });
    });
}

LogPanel::~LogPanel() {
    setLogSink(m_previous);
}

void LogPanel::append(LogLevel level, const QString& message) {
    if (level == LogLevel::Debug) return;
    // A warning is said once (a shader's warning comes back at every evaluation); errors each
    // time, since each is a new failure.
    if (level == LogLevel::Warning) {
        if (m_warned.contains(message)) return;
        m_warned.insert(message);
    }
    const char* colour = level == LogLevel::Error     ? "#f07060"
                         : level == LogLevel::Warning ? "#e0c060"
                                                      : "#c8c8c8";
    appendHtml(QString("<span style='color:%1'>%2 %3: %4</span>")
                   .arg(colour, QTime::currentTime().toString("HH:mm:ss"),
                        QString::fromLatin1(toString(level)), message.toHtmlEscaped()));
    if (level == LogLevel::Error) {
        ++m_errors;
        emit errorLogged(message);
    }
}

}  // namespace gratin::workbench
