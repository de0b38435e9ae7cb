#pragma once

#include <QHash>
#include <QPointF>
#include <QUndoCommand>
#include <string>
#include <vector>

#include "gratin/engine/Camera.h"
#include "gratin/engine/Curve.h"
#include "gratin/engine/gl/Program.h"

namespace gratin::workbench {

class Document;

/**
 * The undo commands of Document. Structural edits (nodes, edges, groups) record the pipeline
 * text before and after, restored as a whole; frequent edits (a slider drag, typing, orbiting,
 * moving) record only the values and merge while they continue.
 */

/** @brief When a mergeable command was last extended: edits merge only while they follow each
 *         other within a second (one drag, one burst of typing). */
class MergeClock {
public:
    MergeClock();
    /** @brief True (and takes its time) when @p later comes soon enough to merge. */
    bool follows(const MergeClock& later);

private:
    qint64 m_last;
};

/** @brief A structural edit, already done when pushed: undo restores @p before, redo @p after. */
class SnapshotCommand : public QUndoCommand {
public:
    SnapshotCommand(Document& doc, const QString& label, std::string before, std::string after);
    void undo() override;
    void redo() override;

private:
    Document& m_doc;
    std::string m_before, m_after;
    bool m_done = true;
};

/** @brief A parameter's value; consecutive changes of one parameter merge (a slider drag). */
class ParameterCommand : public QUndoCommand {
public:
    ParameterCommand(Document& doc, QString node, QString parameter, std::vector<double> before,
                     std::vector<double> after);
    void undo() override;
    void redo() override;
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void set(const std::vector<double>& value);
    MergeClock m_merge;
    Document& m_doc;
    QString m_node, m_parameter;
    std::vector<double> m_before, m_after;
};

/** @brief The keyframes of one parameter component; a drag of a key merges. */
class CurveCommand : public QUndoCommand {
public:
    CurveCommand(Document& doc, QString node, QString parameter, int component, Curve before,
                 Curve after);
    void undo() override;
    void redo() override;
    int id() const override { return 2; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void set(const Curve& curve);
    MergeClock m_merge;
    Document& m_doc;
    QString m_node, m_parameter;
    int m_component;
    Curve m_before, m_after;
};

/** @brief A shader stage's code; typing merges into one command per stage. */
class SourceCommand : public QUndoCommand {
public:
    SourceCommand(Document& doc, QString node, gl::ShaderStage stage, std::string before,
                  std::string after);
    void undo() override;
    void redo() override;
    int id() const override { return 3; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void set(const std::string& code);
    MergeClock m_merge;
    Document& m_doc;
    QString m_node;
    gl::ShaderStage m_stage;
    std::string m_before, m_after;
};

/** @brief A mesh node's camera; one orbit/pan/zoom gesture merges. */
class CameraCommand : public QUndoCommand {
public:
    CameraCommand(Document& doc, QString node, Camera before, Camera after);
    void undo() override;
    void redo() override;
    int id() const override { return 4; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void set(const Camera& camera);
    MergeClock m_merge;
    Document& m_doc;
    QString m_node;
    Camera m_before, m_after;
};

/** @brief Positions of moved nodes in the graph editor. */
class MoveCommand : public QUndoCommand {
public:
    MoveCommand(Document& doc, QHash<QString, QPointF> before, QHash<QString, QPointF> after);
    void undo() override;
    void redo() override;

private:
    void set(const QHash<QString, QPointF>& positions);
    Document& m_doc;
    QHash<QString, QPointF> m_before, m_after;
};

}  // namespace gratin::workbench
