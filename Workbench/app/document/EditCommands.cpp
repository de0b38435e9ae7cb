#include "document/EditCommands.h"

#include <QDateTime>

#include "document/Document.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/engine/generic/GenericNode.h"

namespace gratin::workbench {

namespace {

constexpr qint64 kMergeWindowMs = 1000;

}  // namespace

GraphEditCommand::GraphEditCommand(Document& doc, const QString& label,
                                   std::unique_ptr<GraphEdit> edit, QString groupPath)
    : QUndoCommand(label), m_doc(doc), m_edit(std::move(edit)), m_groupPath(std::move(groupPath)) {}

void GraphEditCommand::undo() {
    run(&GraphEdit::revert, "undo");
}

void GraphEditCommand::redo() {
    if (std::exchange(m_done, false)) return;  // pushed after the edit was made
    run(&GraphEdit::apply, "redo");
}

void GraphEditCommand::run(void (GraphEdit::*step)(Graph&), const char* what) {
    m_doc.gpu().makeCurrent();  // nodes may free or make GL objects
    try {
        (m_edit.get()->*step)(m_doc.graphAt(m_groupPath));
    } catch (const std::exception& e) {
        // Qt's undo stack cannot hear of a failure: say it, and keep the application alive.
        logError(std::string("cannot ") + what + " '" + text().toStdString() + "': " + e.what());
    }
    m_doc.structureEdited();
}

MergeClock::MergeClock() : m_last(QDateTime::currentMSecsSinceEpoch()) {}

bool MergeClock::follows(const MergeClock& later) {
    if (later.m_last - m_last > kMergeWindowMs) return false;
    m_last = later.m_last;
    return true;
}

ParameterCommand::ParameterCommand(Document& doc, QString node, QString parameter,
                                   ParameterState before, ParameterState after)
    : ValueCommand(doc, QObject::tr("Change %1.%2").arg(node, parameter), node, std::move(before),
                   std::move(after)),
      m_parameter(std::move(parameter)) {}

void ParameterCommand::set(const ParameterState& state) {
    ParameterSet& parameters = m_doc.requireNode(m_node).parameters();
    for (const auto& [component, curve] : state.curves)
        parameters.setCurve(m_parameter.toStdString(), component, curve);
    parameters.setValue(m_parameter.toStdString(), state.value);
    m_doc.nodeEdited(m_node);
}

bool ParameterCommand::sameTarget(const ValueCommand& other) const {
    return ValueCommand::sameTarget(other) &&
           static_cast<const ParameterCommand&>(other).m_parameter == m_parameter;
}

CurveCommand::CurveCommand(Document& doc, QString node, QString parameter, int component,
                           Curve before, Curve after)
    : ValueCommand(doc, QObject::tr("Edit keyframes of %1.%2").arg(node, parameter), node,
                   std::move(before), std::move(after)),
      m_parameter(std::move(parameter)),
      m_component(component) {}

void CurveCommand::set(const Curve& curve) {
    Node& n = m_doc.requireNode(m_node);
    n.parameters().setCurve(m_parameter.toStdString(), m_component, curve);
    n.parameters().applyTime(m_doc.graph().time());
    m_doc.nodeEdited(m_node);
}

bool CurveCommand::sameTarget(const ValueCommand& other) const {
    const auto& o = static_cast<const CurveCommand&>(other);
    return ValueCommand::sameTarget(other) && o.m_parameter == m_parameter &&
           o.m_component == m_component;
}

SourceCommand::SourceCommand(Document& doc, QString node, gl::ShaderStage stage, std::string before,
                             std::string after)
    : ValueCommand(doc, QObject::tr("Edit %1 shader of %2").arg(gl::toString(stage), node), node,
                   std::move(before), std::move(after)),
      m_stage(stage) {}

void SourceCommand::set(const std::string& code) {
    auto* generic = dynamic_cast<GenericNode*>(&m_doc.requireNode(m_node));
    if (!generic) return;
    generic->setSource(m_stage, code);
    m_doc.codeEdited(m_node);
}

bool SourceCommand::sameTarget(const ValueCommand& other) const {
    return ValueCommand::sameTarget(other) &&
           static_cast<const SourceCommand&>(other).m_stage == m_stage;
}

CameraCommand::CameraCommand(Document& doc, QString node, Cameras before, Cameras after,
                             QString label)
    : ValueCommand(
          doc, label.isEmpty() ? QObject::tr("Move the camera of %1").arg(node) : label.arg(node),
          node, std::move(before), std::move(after)),
      m_ownStep(!label.isEmpty()) {}

void CameraCommand::set(const Cameras& cameras) {
    for (auto it = cameras.begin(); it != cameras.end(); ++it) {
        auto* mesh = dynamic_cast<GenericCameraNode*>(&m_doc.requireNode(it.key()));
        if (!mesh) continue;
        mesh->setCamera(it.value());
        m_doc.nodeEdited(it.key());
    }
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

}  // namespace gratin::workbench
