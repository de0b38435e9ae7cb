#pragma once

#include <QMap>
#include <QPlainTextEdit>

namespace gratin::workbench {

/**
 * @brief A plain-text code editor with line numbers, and compile errors marked on their lines
 *        (red background, the message as tooltip and in the margin).
 */
class CodeEditor : public QPlainTextEdit {
    Q_OBJECT

public:
    explicit CodeEditor(QWidget* parent = nullptr);

    /** @brief Marks lines (1-based) with their messages; an empty map clears the marks. */
    void setLineMessages(const QMap<int, QString>& messages);
    const QMap<int, QString>& lineMessages() const { return m_messages; }
    /** @brief Puts the cursor at the start of @p line (1-based). */
    void goToLine(int line);

    int lineNumberAreaWidth() const;
    void paintLineNumbers(QPaintEvent* event);

protected:
    void resizeEvent(QResizeEvent* event) override;
    bool event(QEvent* event) override;

private:
    void updateMarks();

    QWidget* m_lineNumbers;
    QMap<int, QString> m_messages;
};

}  // namespace gratin::workbench
