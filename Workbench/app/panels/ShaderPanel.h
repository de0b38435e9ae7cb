#pragma once

#include <QTimer>
#include <QWidget>

#include "gratin/engine/gl/Program.h"

class QLabel;
class QListWidget;
class QTabWidget;

namespace gratin::workbench {

class CodeEditor;
class Document;

/**
 * @brief The in-application GLSL editor of a generic node: one tab per editable stage, the
 *        generated header above the code (read-only), recompiling shortly after typing stops,
 *        compile errors marked on the lines of the user's code and listed below (click to go).
 */
class ShaderPanel : public QWidget {
    Q_OBJECT

public:
    explicit ShaderPanel(Document& doc, QWidget* parent = nullptr);
    void setNode(const QString& path);
    /** @brief Editor of @p stage, nullptr when the node has no such stage. */
    CodeEditor* editor(gl::ShaderStage stage) const;
    CodeEditor* header(gl::ShaderStage stage) const;
    /** @brief Milliseconds between the last key and the recompile. */
    static constexpr int kRecompileDelayMs = 400;

private:
    void rebuild();
    void commitEdits();
    void showMessages();
    void refreshSources();
    /** The code of each stage while typing waits for its recompile, else nothing. */
    QList<QPair<gl::ShaderStage, QString>> pendingEdits() const;

    struct Stage {
        gl::ShaderStage stage;
        CodeEditor* header;
        CodeEditor* code;
    };
    Document& m_doc;
    QString m_node;
    QLabel* m_title;
    QTabWidget* m_tabs;
    QListWidget* m_messages;
    QList<Stage> m_stages;
    QTimer m_recompile;
    QStringList m_shownMessages;
};

}  // namespace gratin::workbench
