#pragma once

#include <QHash>
#include <QPointF>
#include <QUndoCommand>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gratin/engine/core/Camera.h"
#include "gratin/engine/core/Curve.h"
#include "gratin/engine/edit/GraphEdit.h"
#include "gratin/engine/gl/Program.h"

namespace gratin::workbench {

class Document;

/**
 * The undo commands of Document. Structural edits (nodes, edges, groups, settings) are the
 * engine's invertible GraphEdits; frequent edits (a slider drag, typing, orbiting, moving)
 * record only the values and merge while they continue.
 */

/** @brief A GraphEdit, already applied when pushed, on the graph of group @p groupPath ("" for
 *         the pipeline): undo reverts it, redo applies it again. */
class GraphEditCommand : public QUndoCommand {
public:
    GraphEditCommand(Document& doc, const QString& label, std::unique_ptr<GraphEdit> edit,
                     QString groupPath);
    void undo() override;
    void redo() override;

private:
    void run(void (GraphEdit::*step)(Graph&), const char* what);

    Document& m_doc;
    std::unique_ptr<GraphEdit> m_edit;
    QString m_groupPath;
    bool m_done = true;
};

/** @brief Whether a command continues the previous one: edits merge only while they follow each
 *         other within a second (one drag, one burst of typing). */
class MergeClock {
public:
    MergeClock();
    /** @brief True (and takes its time) when @p later comes soon enough to merge. */
    bool follows(const MergeClock& later);

private:
    qint64 m_last;
};

/**
 * @brief An edit of one value of one node: undo sets the value before, redo the value after.
 *        @p id (QUndoCommand::id) lets a following edit of the same target merge into it.
 */
template <class Value, int kId>
class ValueCommand : public QUndoCommand {
public:
    ValueCommand(Document& doc, const QString& label, QString node, Value before, Value after)
        : QUndoCommand(label),
          m_doc(doc),
          m_node(std::move(node)),
          m_before(std::move(before)),
          m_after(std::move(after)) {}
    void undo() override { set(m_before); }
    void redo() override { set(m_after); }
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = static_cast<const ValueCommand*>(other);
        if (!sameTarget(*o) || !m_merge.follows(o->m_merge)) return false;
        m_after = o->m_after;
        return true;
    }

protected:
    virtual void set(const Value& value) = 0;
    virtual bool sameTarget(const ValueCommand& other) const { return other.m_node == m_node; }

    Document& m_doc;
    QString m_node;

private:
    Value m_before, m_after;
    MergeClock m_merge;
};

/** @brief A parameter's value and the curves of its animated components (editing an animated
 *         parameter sets keys at the current time). */
struct ParameterState {
    std::vector<double> value;
    std::map<int, Curve> curves;
};

/** @brief A parameter's value (and keys). */
class ParameterCommand : public ValueCommand<ParameterState, 1> {
public:
    ParameterCommand(Document& doc, QString node, QString parameter, ParameterState before,
                     ParameterState after);

private:
    void set(const ParameterState& state) override;
    bool sameTarget(const ValueCommand& other) const override;
    QString m_parameter;
};

/** @brief The keyframes of one parameter component. */
class CurveCommand : public ValueCommand<Curve, 2> {
public:
    CurveCommand(Document& doc, QString node, QString parameter, int component, Curve before,
                 Curve after);

private:
    void set(const Curve& curve) override;
    bool sameTarget(const ValueCommand& other) const override;
    QString m_parameter;
    int m_component;
};

/** @brief A shader stage's code. */
class SourceCommand : public ValueCommand<std::string, 3> {
public:
    SourceCommand(Document& doc, QString node, gl::ShaderStage stage, std::string before,
                  std::string after);

private:
    void set(const std::string& code) override;
    bool sameTarget(const ValueCommand& other) const override;
    gl::ShaderStage m_stage;
};

/** @brief The camera of a mesh node, and of the nodes linked to it in a comparison: node name to
 *         camera. */
using Cameras = QHash<QString, Camera>;
class CameraCommand : public ValueCommand<Cameras, 4> {
public:
    /** @p label: a step of its own, never merged with the drags around it; empty: a drag. */
    CameraCommand(Document& doc, QString node, Cameras before, Cameras after, QString label = {});
    int id() const override { return m_ownStep ? -1 : ValueCommand::id(); }

private:
    bool m_ownStep;
    void set(const Cameras& cameras) override;
};

/** @brief Positions of moved nodes in the graph editor (one drag; never merged). */
class MoveCommand : public QUndoCommand {
public:
    MoveCommand(Document& doc, QHash<QString, QPointF> before, QHash<QString, QPointF> after);
    void undo() override { set(m_before); }
    void redo() override { set(m_after); }

private:
    void set(const QHash<QString, QPointF>& positions);
    Document& m_doc;
    QHash<QString, QPointF> m_before, m_after;
};

}  // namespace gratin::workbench
