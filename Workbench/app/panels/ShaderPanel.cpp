#include "panels/ShaderPanel.h"

#include <QLabel>
#include <QListWidget>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include "document/Document.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/generic/GenericNode.h"
#include "panels/CodeEditor.h"
#include "panels/GlslHighlighter.h"

namespace gratin::workbench {

namespace {

constexpr int kStageRole = Qt::UserRole;
constexpr int kLineRole = Qt::UserRole + 1;

}  // namespace

ShaderPanel::ShaderPanel(Document& doc, QWidget* parent)
    : QWidget(parent),
      m_doc(doc),
      m_title(new QLabel),
      m_tabs(new QTabWidget),
      m_messages(new QListWidget) {
    m_messages->setObjectName("shaderMessages");
    // Room for four messages: the rest of the height is the code's.
    m_messages->setMaximumHeight(4 * m_messages->fontMetrics().lineSpacing() + 8);
    m_messages->setMinimumHeight(24);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_title);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(m_messages);
    m_recompile.setSingleShot(true);
    m_recompile.setInterval(kRecompileDelayMs);
    connect(&m_recompile, &QTimer::timeout, this, &ShaderPanel::commitEdits);
    connect(&doc, &Document::evaluated, this, &ShaderPanel::showMessages);
    connect(&doc, &Document::structureChanged, this, &ShaderPanel::rebuild);
    connect(&doc, &Document::nodeChanged, this, [this](const QString& name) {
        if (name == m_node) refreshSources();
    });
    connect(m_messages, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        const int stage = item->data(kStageRole).toInt();
        for (int i = 0; i < m_stages.size(); ++i)
            if (int(m_stages[i].stage) == stage) {
                m_tabs->setCurrentIndex(i);
                m_stages[i].code->goToLine(item->data(kLineRole).toInt());
            }
    });
    rebuild();
}

QList<QPair<gl::ShaderStage, QString>> ShaderPanel::pendingEdits() const {
    QList<QPair<gl::ShaderStage, QString>> out;
    if (!m_recompile.isActive()) return out;
    for (const Stage& s : m_stages) out.append({s.stage, s.code->toPlainText()});
    return out;
}

void ShaderPanel::setNode(const QString& path) {
    if (path == m_node) return;
    // Typing not yet compiled goes to its node, after whatever edit changed the selection (an
    // undo, maybe: no command may be pushed while one is undone).
    const auto pending = pendingEdits();
    m_recompile.stop();
    if (!pending.isEmpty())
        QTimer::singleShot(0, this, [this, node = m_node, pending] {
            for (const auto& [stage, code] : pending) {
                try {
                    m_doc.setSource(node, stage, code);
                } catch (const Error&) {  // the node went away
                }
            }
        });
    m_node = path;
    rebuild();
}

CodeEditor* ShaderPanel::editor(gl::ShaderStage stage) const {
    for (const Stage& s : m_stages)
        if (s.stage == stage) return s.code;
    return nullptr;
}

CodeEditor* ShaderPanel::header(gl::ShaderStage stage) const {
    for (const Stage& s : m_stages)
        if (s.stage == stage) return s.header;
    return nullptr;
}

void ShaderPanel::rebuild() {
    // Typing not yet compiled survives the rebuild (the recompile timer starts again).
    const auto pending = pendingEdits();
    while (m_tabs->count() > 0) {
        QWidget* page = m_tabs->widget(0);
        m_tabs->removeTab(0);
        page->deleteLater();
    }
    m_stages.clear();
    m_messages->clear();
    m_shownMessages.clear();
    auto* generic = dynamic_cast<GenericNode*>(m_doc.node(m_node));
    if (!generic) {
        m_title->setText(m_node.isEmpty() ? tr("Select a generic node to edit its GLSL")
                                          : tr("%1 has no GLSL to edit").arg(m_node));
        return;
    }
    m_title->setText(
        tr("<b>%1</b> — GLSL %2")
            .arg(m_node.toHtmlEscaped(), QString::fromStdString(generic->glslVersion())));
    for (gl::ShaderStage stage : generic->editableStages()) {
        auto* header = new CodeEditor;
        header->setReadOnly(true);
        header->setPlainText(QString::fromStdString(generic->header(stage)));
        header->setToolTip(tr("Generated from the node's settings (read-only)"));
        new GlslHighlighter(header->document());
        auto* code = new CodeEditor;
        code->setObjectName(QString("code-%1").arg(gl::toString(stage)));
        code->setPlainText(QString::fromStdString(generic->source(stage)));
        new GlslHighlighter(code->document());
        connect(code, &QPlainTextEdit::textChanged, &m_recompile, qOverload<>(&QTimer::start));
        // Small minimums: the panel shares its dock area with the viewer, which must not shrink.
        header->setMinimumHeight(24);
        code->setMinimumHeight(48);
        auto* splitter = new QSplitter(Qt::Vertical);
        splitter->addWidget(header);
        splitter->addWidget(code);
        splitter->setSizes({120, 400});
        m_tabs->addTab(splitter, QString::fromLatin1(gl::toString(stage)));
        m_stages.append({stage, header, code});
    }
    for (const auto& [stage, code] : pending)
        if (CodeEditor* e = editor(stage); e && e->toPlainText() != code) e->setPlainText(code);
    showMessages();
}

void ShaderPanel::commitEdits() {
    m_recompile.stop();
    if (!m_doc.node(m_node)) return;
    for (const Stage& s : m_stages) {
        try {
            m_doc.setSource(m_node, s.stage, s.code->toPlainText());
        } catch (const Error&) {
            return;  // the node went away
        }
    }
}

void ShaderPanel::refreshSources() {
    auto* generic = dynamic_cast<GenericNode*>(m_doc.node(m_node));
    if (!generic) return;
    for (const Stage& s : m_stages) {
        s.header->setPlainText(QString::fromStdString(generic->header(s.stage)));
        const QString code = QString::fromStdString(generic->source(s.stage));
        // Typing not yet compiled wins; otherwise undo or redo changed the code.
        if (s.code->toPlainText() == code || m_recompile.isActive()) continue;
        // Show it, keeping the cursor's line.
        const int line = s.code->textCursor().blockNumber() + 1;
        const bool blocked = s.code->blockSignals(true);
        s.code->setPlainText(code);
        s.code->blockSignals(blocked);
        s.code->goToLine(line);
    }
}

void ShaderPanel::showMessages() {
    auto* generic = dynamic_cast<GenericNode*>(m_doc.node(m_node));
    if (!generic) {
        m_messages->clear();
        return;
    }
    // Refilled only when they change: a list rebuilt at every frame of playback cannot be
    // clicked.
    QStringList shown;
    for (const gl::ShaderMessage& m : generic->shaderMessages())
        shown << QString("%1:%2:%3")
                     .arg(int(m.stage))
                     .arg(m.line)
                     .arg(QString::fromStdString(m.text));
    shown << (generic->hasProgram() ? "program" : "none");
    if (shown == m_shownMessages) return;
    m_shownMessages = shown;
    m_messages->clear();
    QMap<gl::ShaderStage, QMap<int, QString>> marks;
    int errors = 0;
    for (const gl::ShaderMessage& m : generic->shaderMessages()) {
        const QString text = QString::fromStdString(m.text);
        QString where = QString::fromLatin1(gl::toString(m.stage));
        if (m.line > 0) where += QString(" line %1").arg(m.line);
        auto* item = new QListWidgetItem(
            QString("%1 %2: %3").arg(m.isError ? tr("error") : tr("warning"), where, text),
            m_messages);
        item->setForeground(m.isError ? QColor(240, 110, 100) : QColor(230, 190, 90));
        item->setData(kStageRole, int(m.stage));
        item->setData(kLineRole, m.line);
        if (m.line > 0) {
            QString& mark = marks[m.stage][m.line];
            mark += (mark.isEmpty() ? "" : "\n") + text;
        }
        errors += m.isError;
    }
    if (errors == 0 && generic->hasProgram())
        new QListWidgetItem(tr("compiled"), m_messages);
    else if (errors > 0 && generic->hasProgram())
        new QListWidgetItem(tr("the last program that compiled stays in use"), m_messages);
    for (const Stage& s : m_stages) s.code->setLineMessages(marks.value(s.stage));
}

}  // namespace gratin::workbench
