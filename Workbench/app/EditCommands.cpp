#include "EditCommands.h"

#include <QDateTime>

#include "Document.h"
#include "gratin/engine/GenericMeshNode.h"
#include "gratin/engine/GenericNode.h"

namespace gratin::workbench {

namespace {

/** Changes of one value merge into one undo step while they follow each other closely (a drag,
 *  typing); a change after a pause is a step of its own. */
constexpr qint64 kMergeWindowMs = 1000;

}  // namespace

MergeClock::MergeClock() : m_last(QDateTime::currentMSecsSinceEpoch()) {}

bool MergeClock::follows(const MergeClock& later) {
    if (later.m_last - m_last > kMergeWindowMs) return false;
    m_last = later.m_last;
    return true;
}

SnapshotCommand::SnapshotCommand(Document& doc, const QString& label, std::string before,
                                 std::string after)
    : QUndoCommand(label), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)) {}

void SnapshotCommand::undo() {
    m_doc.restore(m_before);
}

void SnapshotCommand::redo() {
    if (std::exchange(m_done, false)) return;  // pushed after the edit was made
    m_doc.restore(m_after);
}

ParameterCommand::ParameterCommand(Document& doc, QString node, QString parameter,
                                   std::vector<double> before, std::vector<double> after)
    : QUndoCommand(QObject::tr("Change %1.%2").arg(node, parameter)),
      m_doc(doc),
      m_node(std::move(node)),
      m_parameter(std::move(parameter)),
      m_before(std::move(before)),
      m_after(std::move(after)) {}

void ParameterCommand::set(const std::vector<double>& value) {
    m_doc.requireNode(m_node).parameters().setValue(m_parameter.toStdString(), value);
    m_doc.nodeEdited(m_node);
}

void ParameterCommand::undo() {
    set(m_before);
}

void ParameterCommand::redo() {
    set(m_after);
}

bool ParameterCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const ParameterCommand*>(other);
    if (!m_merge.follows(o->m_merge) || o->m_node != m_node || o->m_parameter != m_parameter)
        return false;
    m_after = o->m_after;
    return true;
}

CurveCommand::CurveCommand(Document& doc, QString node, QString parameter, int component,
                           Curve before, Curve after)
    : QUndoCommand(QObject::tr("Edit keyframes of %1.%2").arg(node, parameter)),
      m_doc(doc),
      m_node(std::move(node)),
      m_parameter(std::move(parameter)),
      m_component(component),
      m_before(std::move(before)),
      m_after(std::move(after)) {}

void CurveCommand::set(const Curve& curve) {
    Node& n = m_doc.requireNode(m_node);
    n.parameters().setCurve(m_parameter.toStdString(), m_component, curve);
    n.parameters().applyTime(m_doc.graph().time());
    m_doc.nodeEdited(m_node);
}

void CurveCommand::undo() {
    set(m_before);
}

void CurveCommand::redo() {
    set(m_after);
}

bool CurveCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const CurveCommand*>(other);
    if (!m_merge.follows(o->m_merge) || o->m_node != m_node || o->m_parameter != m_parameter ||
        o->m_component != m_component)
        return false;
    m_after = o->m_after;
    return true;
}

SourceCommand::SourceCommand(Document& doc, QString node, gl::ShaderStage stage, std::string before,
                             std::string after)
    : QUndoCommand(QObject::tr("Edit %1 shader of %2").arg(gl::toString(stage), node)),
      m_doc(doc),
      m_node(std::move(node)),
      m_stage(stage),
      m_before(std::move(before)),
      m_after(std::move(after)) {}

void SourceCommand::set(const std::string& code) {
    auto* generic = dynamic_cast<GenericNode*>(&m_doc.requireNode(m_node));
    if (!generic) return;
    generic->setSource(m_stage, code);
    m_doc.nodeEdited(m_node);
}

void SourceCommand::undo() {
    set(m_before);
}

void SourceCommand::redo() {
    set(m_after);
}

bool SourceCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SourceCommand*>(other);
    if (!m_merge.follows(o->m_merge) || o->m_node != m_node || o->m_stage != m_stage) return false;
    m_after = o->m_after;
    return true;
}

CameraCommand::CameraCommand(Document& doc, QString node, Camera before, Camera after)
    : QUndoCommand(QObject::tr("Move the camera of %1").arg(node)),
      m_doc(doc),
      m_node(std::move(node)),
      m_before(before),
      m_after(after) {}

void CameraCommand::set(const Camera& camera) {
    auto* mesh = dynamic_cast<GenericMeshNode*>(&m_doc.requireNode(m_node));
    if (!mesh) return;
    mesh->setCamera(camera);
    m_doc.nodeEdited(m_node);
}

void CameraCommand::undo() {
    set(m_before);
}

void CameraCommand::redo() {
    set(m_after);
}

bool CameraCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const CameraCommand*>(other);
    if (!m_merge.follows(o->m_merge) || o->m_node != m_node) return false;
    m_after = o->m_after;
    return true;
}

MoveCommand::MoveCommand(Document& doc, QHash<QString, QPointF> before,
                         QHash<QString, QPointF> after)
    : QUndoCommand(QObject::tr("Move nodes")),
      m_doc(doc),
      m_before(std::move(before)),
      m_after(std::move(after)) {}

void MoveCommand::set(const QHash<QString, QPointF>& positions) {
    for (auto it = positions.begin(); it != positions.end(); ++it) {
        if (Node* n = m_doc.node(it.key())) {
            n->setPosition({float(it.value().x()), float(it.value().y())});
            emit m_doc.nodeChanged(it.key());
        }
    }
}

void MoveCommand::undo() {
    set(m_before);
}

void MoveCommand::redo() {
    set(m_after);
}

}  // namespace gratin::workbench
