#include "document/Document.h"

#include <QDir>
#include <QFileInfo>
#include <QOpenGLContext>
#include <QSettings>
#include <cmath>

#include "document/EditCommands.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/edit/GraphEdit.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/engine/generic/GenericMeshNode.h"
#include "gratin/engine/generic/GenericNode.h"
#include "gratin/engine/io/FileSettings.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/GenericObjectNode.h"

namespace gratin::workbench {

Document::Document(GpuContext& gpu, const NodeRegistry& registry, QObject* parent)
    : QObject(parent),
      m_gpu(gpu),
      m_registry(&registry),
      m_watch(m_timer, QSettings().value("evaluationLimitSeconds", 5.0).toDouble()) {
    m_clock.start();
    m_timingPoll.setInterval(50);
    connect(&m_timingPoll, &QTimer::timeout, this, &Document::collectTimings);
    connect(&m_undo, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
    m_gpu.makeCurrent();
    replaceGraph(std::make_unique<Graph>());
    m_graph->setBaseDirectory(QDir::currentPath().toStdString());
}

Document::~Document() {
    // Nodes free GL objects: in the context that made them.
    m_gpu.makeCurrent();
    m_gpu.engine().cancel(this);
    m_frames.clear();
    m_undo.clear();
    m_graph->setApplyObserver(nullptr);
    m_graph.reset();
}

void Document::setRegistry(const NodeRegistry& registry) {
    const std::string current = text();
    m_gpu.makeCurrent();
    std::unique_ptr<Graph> rebuilt = parsePipeline(current, registry, m_filePath.toStdString());
    rebuilt->setBaseDirectory(m_graph->baseDirectory());
    m_registry = &registry;
    replaceGraph(std::move(rebuilt));
    // The history's texts may name types of the old library; unsaved work stays unsaved.
    const bool modified = isModified();
    m_undo.clear();
    if (modified) m_undo.resetClean();
}

void Document::replaceGraph(std::unique_ptr<Graph> graph) {
    m_gpu.makeCurrent();
    if (m_graph) m_graph->setApplyObserver(nullptr);
    m_timer.reset();
    m_frames.clear();
    m_partial = false;
    m_graph = std::move(graph);
    m_graph->setApplyObserver(&m_observers);
    m_graph->setTransientOutputs(!m_keepIntermediates);
    emit structureChanged();
    requestEvaluation();
}

void Document::newPipeline() {
    auto graph = std::make_unique<Graph>();
    graph->setBaseDirectory(QDir::currentPath().toStdString());
    replaceGraph(std::move(graph));
    m_filePath.clear();
    m_undo.clear();
    emit filePathChanged(m_filePath);
}

void Document::open(const QString& path) {
    m_gpu.makeCurrent();
    std::unique_ptr<Graph> graph = loadPipeline(path.toStdString(), *m_registry);
    replaceGraph(std::move(graph));
    m_filePath = QFileInfo(path).absoluteFilePath();
    m_undo.clear();
    emit filePathChanged(m_filePath);
}

void Document::openText(const std::string& text, const QString& path) {
    m_gpu.makeCurrent();
    std::unique_ptr<Graph> graph = parsePipeline(text, *m_registry, path.toStdString());
    if (!path.isEmpty()) graph->setBaseDirectory(QFileInfo(path).absolutePath().toStdString());
    replaceGraph(std::move(graph));
    m_filePath = path;
    m_undo.clear();
    m_undo.resetClean();  // recovered work is not on disk
    emit filePathChanged(m_filePath);
    emit modifiedChanged(true);
}

void Document::save(const QString& path) {
    // Relative files are relative to the pipeline's folder: saved elsewhere, they are rewritten
    // to name the same files from there.
    const std::string oldBase = graph().baseDirectory();
    const std::string newBase = QFileInfo(path).absolutePath().toStdString();
    m_gpu.makeCurrent();
    rebaseFileSettings(*m_graph, oldBase, newBase);
    m_graph->setBaseDirectory(newBase);
    try {
        savePipeline(*m_graph, path.toStdString());
    } catch (...) {
        rebaseFileSettings(*m_graph, newBase, oldBase);
        m_graph->setBaseDirectory(oldBase);
        throw;
    }
    m_filePath = QFileInfo(path).absoluteFilePath();
    m_graph->setPipelineFile(m_filePath.toStdString());
    m_undo.setClean();
    emit filePathChanged(m_filePath);
}

std::string Document::text() const {
    m_gpu.engine().hold();
    return serializePipeline(*m_graph);
}

Graph& Document::graph() {
    m_gpu.engine().hold();
    return *m_graph;
}

Node* Document::node(const QString& path) {
    m_gpu.engine().hold();
    return findNodeByPath(*m_graph, path.toStdString());
}

Node& Document::requireNode(const QString& path) {
    Node* n = node(path);
    if (!n) throw Error("no node named '" + path.toStdString() + "'");
    return *n;
}

const gl::Texture2D* Document::copyOf(const QString& path, int port, int box) {
    m_gpu.engine().hold();
    const std::string p = path.toStdString();
    const Node* n = findNodeByPath(*m_graph, p);
    if (!n || port < 0 || port >= n->outputCount()) return nullptr;
    const bool live = n->outputTexture(port) != nullptr;
    const bool known = m_frames.holds(p, port, box);
    if (known || m_partial || !live) {
        const gl::Texture2D* copy = m_frames.texture(*m_graph, p, port, box, false);
        // Asked for the first time: copied when the running evaluation ends (a stopped one
        // holds no whole frame); viewed with no outputs (dropped, or not run yet), a node runs
        // at the next evaluation, kept, which waits for Apply when updates are not automatic.
        if (!copy && !known) {
            if (live)
                requestEngine(false);
            else if (box == 0)
                requestEvaluation();
        }
        return copy;
    }
    // Copied now, in the engine's context, then back to the caller's: a widget asks inside its
    // paint, and its framebuffer and state are its context's own.
    QOpenGLContext* caller = QOpenGLContext::currentContext();
    QSurface* surface = caller ? caller->surface() : nullptr;
    m_gpu.makeCurrent();
    const gl::Texture2D* copy = nullptr;
    try {
        copy = m_frames.texture(*m_graph, p, port, box, true);
        m_gpu.publishFrame();   // the caller's context samples the copy after it is made
    } catch (const Error& e) {  // past the texture budget: no copy, and the reason logged
        logError("cannot show node '" + p + "': " + e.what());
    }
    if (caller && caller != QOpenGLContext::currentContext()) caller->makeCurrent(surface);
    return copy;
}

namespace {

/** "group/inner" -> "group"; "" for a node of the pipeline's own graph. */
QString groupPathOf(const QString& nodePath) {
    const auto slash = nodePath.lastIndexOf('/');
    return slash < 0 ? QString() : nodePath.left(slash);
}

}  // namespace

Graph& Document::graphAt(const QString& groupPath) {
    if (groupPath.isEmpty()) return graph();
    auto* group = dynamic_cast<GroupNode*>(&requireNode(groupPath));
    if (!group) throw Error("node '" + groupPath.toStdString() + "' is not a group");
    return group->inner();
}

template <class Edit>
Edit& Document::applyEdit(const QString& label, std::unique_ptr<Edit> edit,
                          const QString& groupPath) {
    m_gpu.makeCurrent();
    edit->apply(graphAt(groupPath));  // a refused edit throws and changes nothing
    Edit& applied = *edit;
    m_undo.push(new GraphEditCommand(*this, label, std::move(edit), groupPath));
    structureEdited();
    return applied;
}

void Document::structureEdited() {
    emit structureChanged();
    requestEvaluation();
}

QString Document::addNode(const std::string& typeId, int version, QPointF position) {
    m_gpu.makeCurrent();
    return addNode(m_registry->create(typeId, version), position);
}

QString Document::addNode(std::unique_ptr<Node> node, QPointF position) {
    node->setPosition({float(position.x()), float(position.y())});
    const QString type = QString::fromStdString(node->typeInfo().name);
    const NodeId id =
        applyEdit(tr("Add %1").arg(type), std::make_unique<AddNodesEdit>(std::move(node)))
            .ids()
            .front();
    return QString::fromStdString(m_graph->node(id).name());
}

void Document::removeNodes(const QStringList& names) {
    if (names.isEmpty()) return;
    const QString group = groupPathOf(names.front());
    std::vector<NodeId> ids;
    for (const QString& name : names) {
        if (groupPathOf(name) != group) throw Error("the nodes to delete are not in one graph");
        ids.push_back(requireNode(name).id());
    }
    applyEdit(names.size() == 1 ? tr("Delete %1").arg(names.front()) : tr("Delete nodes"),
              std::make_unique<RemoveNodesEdit>(std::move(ids)), group);
}

void Document::connectPorts(const QString& from, int output, const QString& to, int input) {
    if (groupPathOf(from) != groupPathOf(to))
        throw Error("'" + from.toStdString() + "' and '" + to.toStdString() +
                    "' are not in one graph");
    applyEdit(tr("Connect %1 to %2").arg(from, to),
              std::make_unique<ConnectEdit>(Endpoint{requireNode(from).id(), output},
                                            Endpoint{requireNode(to).id(), input}),
              groupPathOf(to));
}

void Document::disconnectInputs(const QList<QPair<QString, int>>& inputs) {
    if (inputs.isEmpty()) return;
    const QString group = groupPathOf(inputs.front().first);
    std::vector<Endpoint> endpoints;
    for (const auto& [to, input] : inputs) {
        if (groupPathOf(to) != group) throw Error("the edges to remove are not in one graph");
        endpoints.push_back({requireNode(to).id(), input});
    }
    applyEdit(tr("Disconnect"), std::make_unique<DisconnectEdit>(std::move(endpoints)), group);
}

void Document::moveNodes(const QHash<QString, QPointF>& positions) {
    QHash<QString, QPointF> before;
    for (auto it = positions.begin(); it != positions.end(); ++it) {
        const glm::vec2 p = requireNode(it.key()).position();
        before.insert(it.key(), QPointF(p.x, p.y));
    }
    m_undo.push(new MoveCommand(*this, before, positions));
}

void Document::setParameter(const QString& nodeName, const QString& parameter,
                            std::vector<double> value) {
    const Parameter& p = requireNode(nodeName).parameters().at(parameter.toStdString());
    ParameterState before{std::vector<double>(p.value().begin(), p.value().begin() + p.size()), {}};
    ParameterState after{std::move(value), {}};
    // Editing an animated parameter sets keys at the current time, so the edit survives the
    // next frame change.
    for (int component : p.animatedComponents()) {
        if (component >= int(after.value.size())) break;
        Curve curve = *p.curve(component);
        before.curves[component] = curve;
        Keyframe key = {};
        key.time = m_graph->time();
        key.value = after.value[std::size_t(component)];
        curve.setKey(key);
        after.curves[component] = curve;
    }
    m_undo.push(new ParameterCommand(*this, nodeName, parameter, before, after));
}

void Document::setCurve(const QString& nodeName, const QString& parameter, int component,
                        const Curve& curve) {
    const Parameter& p = requireNode(nodeName).parameters().at(parameter.toStdString());
    if (component < 0 || component >= p.size())
        throw Error("parameter '" + p.name() + "' has no component " + std::to_string(component));
    const Curve before = p.curve(component) ? *p.curve(component) : Curve{};
    m_undo.push(new CurveCommand(*this, nodeName, parameter, component, before, curve));
}

void Document::setSource(const QString& nodeName, gl::ShaderStage stage, const QString& code) {
    auto* generic = dynamic_cast<GenericNode*>(&requireNode(nodeName));
    if (!generic) throw Error("node '" + nodeName.toStdString() + "' has no shader code");
    if (generic->source(stage) == code.toStdString()) return;
    m_undo.push(
        new SourceCommand(*this, nodeName, stage, generic->source(stage), code.toStdString()));
}

void Document::setCamera(const QString& nodeName, const Camera& camera, const QStringList& linked,
                         const QString& label) {
    Cameras before, after;
    for (const QString& name : QStringList{nodeName} + linked) {
        auto* mesh = dynamic_cast<GenericCameraNode*>(&requireNode(name));
        if (!mesh) throw Error("node '" + name.toStdString() + "' has no camera");
        before.insert(name, mesh->camera());
        after.insert(name, camera);
    }
    m_undo.push(new CameraCommand(*this, nodeName, before, after, label));
}

void Document::setTimeline(const Timeline& timeline) {
    if (timeline == graph().timeline()) return;
    applyEdit(tr("Change the timeline"), std::make_unique<SetTimelineEdit>(timeline));
    emit frameChanged(m_graph->frame());
}

void Document::setSetting(const QString& name, const QString& setting, const QString& value) {
    Node& n = requireNode(name);
    const Setting& s = n.settings().at(setting.toStdString());
    if (s.normalize(value.toStdString()) == s.text()) return;  // no step for no change
    applyEdit(tr("Change the %1 of %2").arg(QString::fromStdString(s.label()).toLower(), name),
              std::make_unique<SetSettingEdit>(n.id(), setting.toStdString(), value.toStdString()),
              groupPathOf(name));
    emit nodeChanged(name);
}

QString Document::renameNode(const QString& path, const QString& name) {
    Node& n = requireNode(path);
    const QString group = groupPathOf(path);
    if (name.toStdString() == n.name()) return path;
    applyEdit(tr("Rename %1 to %2").arg(path, name),
              std::make_unique<RenameEdit>(n.id(), name.toStdString()), group);
    return group.isEmpty() ? name : group + "/" + name;
}

void Document::setSizeOverride(const QString& name, std::optional<Size> size) {
    Node& n = requireNode(name);
    if (size == n.sizeOverride()) return;
    applyEdit(tr("Change the output size of %1").arg(name),
              std::make_unique<SetSizeEdit>(n.id(), size), groupPathOf(name));
    emit nodeChanged(name);
}

void Document::editNode(const QString& name, const QString& label,
                        const std::function<void(Node&)>& change) {
    applyEdit(label, std::make_unique<ChangeNodeEdit>(requireNode(name).id(), change, *m_registry),
              groupPathOf(name));
    emit nodeChanged(name);
}

QString Document::groupNodes(const QStringList& names) {
    std::vector<NodeId> ids;
    for (const QString& name : names) ids.push_back(requireNode(name).id());
    const NodeId group =
        applyEdit(tr("Group"), std::make_unique<GroupEdit>(std::move(ids))).group();
    return QString::fromStdString(m_graph->node(group).name());
}

QStringList Document::ungroupNode(const QString& name) {
    const auto& edit =
        applyEdit(tr("Ungroup %1").arg(name),
                  std::make_unique<UngroupEdit>(requireNode(name).id(), *m_registry));
    QStringList names;
    for (NodeId id : edit.restored()) names << QString::fromStdString(m_graph->node(id).name());
    return names;
}

std::string Document::copy(const QStringList& names) const {
    m_gpu.makeCurrent();
    std::unique_ptr<Graph> scratch = parsePipeline(text(), *m_registry, "copy");
    // Absolute file paths: the nodes may be pasted into a pipeline in another folder.
    makeFileSettingsAbsolute(*scratch, m_graph->baseDirectory());
    for (NodeId id : scratch->nodeIds())
        if (!names.contains(QString::fromStdString(scratch->node(id).name())))
            scratch->removeNode(id);
    return serializePipeline(*scratch);
}

QStringList Document::paste(const std::string& pasted, QPointF offset) {
    m_gpu.makeCurrent();
    std::unique_ptr<Graph> incoming;
    try {
        incoming = parsePipeline(pasted, *m_registry, "clipboard");
    } catch (const Error& e) {
        throw Error(std::string("the clipboard holds no Gratin nodes: ") + e.what());
    }
    for (NodeId id : incoming->nodeIds()) {
        Node& n = incoming->node(id);
        n.setPosition(n.position() + glm::vec2(float(offset.x()), float(offset.y())));
    }
    const auto& edit = applyEdit(tr("Paste"), std::make_unique<AddNodesEdit>(*incoming));
    QStringList names;
    for (NodeId id : edit.ids()) names << QString::fromStdString(m_graph->node(id).name());
    return names;
}

std::vector<DataFileReader> Document::readersOf(const QString& path) {
    m_gpu.makeCurrent();
    return workbench::readersOf(*m_registry, path.toStdString());
}

QStringList Document::addDataFile(const QString& path, const DataFileReader& reader,
                                  QPointF position) {
    const QFileInfo info(path);
    const std::string file = info.absoluteFilePath().toStdString();
    m_gpu.makeCurrent();
    m_undo.beginMacro(tr("Add %1").arg(info.fileName()));
    QStringList names;
    try {
        if (reader.typeId == nodes::GenericObjectNode::kTypeId) {
            names = paste(meshViewerNodes(file), position);
        } else {
            std::unique_ptr<Node> node = m_registry->create(reader.typeId, reader.version);
            node->setSetting(reader.setting, file);
            names << addNode(std::move(node), position);
        }
    } catch (...) {
        m_undo.endMacro();
        m_undo.undo();
        throw;
    }
    m_undo.endMacro();
    return names;
}

QStringList Document::addVariants(const QString& name, const QString& parameter,
                                  const QStringList& values) {
    Node* original = graph().findNode(name.toStdString());
    if (!original) throw Error("no node named '" + name.toStdString() + "'");
    if (!original->parameters().find(parameter.toStdString()))
        throw Error("node '" + name.toStdString() + "' has no parameter '" +
                    parameter.toStdString() + "'");
    std::vector<std::vector<double>> parsed;
    for (const QString& value : values) {
        std::vector<double> components;
        for (const QString& word : value.split(' ', Qt::SkipEmptyParts)) {
            bool ok = false;
            components.push_back(word.toDouble(&ok));
            if (!ok) throw Error("'" + value.toStdString() + "' is not a number");
        }
        if (components.empty()) throw Error("an empty value");
        parsed.push_back(std::move(components));
    }
    // Where the original's inputs come from, to feed every copy the same way.
    std::vector<std::pair<int, Endpoint>> sources;
    for (int port = 0; port < original->inputCount(); ++port)
        if (auto from = m_graph->source(original->id(), port)) sources.emplace_back(port, *from);
    const std::string text = copy({name});
    m_undo.beginMacro(tr("Compare variants of %1.%2").arg(name, parameter));
    QStringList copies;
    try {
        for (std::size_t i = 0; i < parsed.size(); ++i) {
            const QString variant = paste(text, QPointF(0.0, 140.0 * double(i + 1))).front();
            for (const auto& [port, from] : sources)
                connectPorts(QString::fromStdString(m_graph->node(from.node).name()), from.port,
                             variant, port);
            setParameter(variant, parameter, parsed[i]);
            copies << variant;
        }
    } catch (...) {
        m_undo.endMacro();
        m_undo.undo();  // all or nothing
        throw;
    }
    m_undo.endMacro();
    return copies;
}

void Document::setFrame(int frame) {
    if (frame == graph().frame()) return;
    m_gpu.makeCurrent();
    m_graph->setFrame(frame);
    emit frameChanged(frame);
    requestEvaluation();
}

void Document::nodeEdited(const QString& name) {
    emit nodeChanged(name);
    requestEvaluation();
}

void Document::codeEdited(const QString& name) {
    m_watch.expectNewCode();
    emit codeChanged(name);  // before nodeEdited's evaluation, which is queued
    nodeEdited(name);
}

void Document::setKeepIntermediates(bool keep) {
    if (keep == m_keepIntermediates) return;
    m_gpu.makeCurrent();
    m_keepIntermediates = keep;
    m_frames.setCopyingAfterEachNode(!keep);
    // Kept again: the dropped outputs are made at the next evaluation; dropped: the next
    // evaluation (a pass over the whole graph) frees what no later node reads.
    m_graph->setTransientOutputs(!keep, viewedNodes());
    requestEvaluation();
}

std::vector<NodeId> Document::viewedNodes() const {
    std::vector<NodeId> ids;
    for (const std::string& path : m_frames.viewedPaths())
        if (Node* n = findNodeByPath(*m_graph, path)) ids.push_back(outermostNode(*n).id());
    return ids;
}

void Document::setAutoUpdate(bool on) {
    if (on != m_autoUpdate) {
        m_autoUpdate = on;
        emit autoUpdateChanged(on);
    }
    if (on && m_needsApply) requestEvaluation();
}

void Document::runAgain(const QString& path) {
    if (Node* n = node(path)) n->markDirty();
    requestEvaluation();
}

void Document::requestEvaluation() {
    if (!m_autoUpdate) {
        m_needsApply = true;
        return;
    }
    apply();
}

void Document::apply() {
    requestEngine(true);
}

void Document::requestEngine(bool evaluate) {
    m_gpu.engine().hold();
    m_evaluateWanted = m_evaluateWanted || evaluate;
    m_evaluationQueued = true;
    ++m_requests;
    m_gpu.engine().request(
        this, [this](const std::function<bool()>& pause) { return runOnEngineThread(pause); });
}

bool Document::runOnEngineThread(const std::function<bool()>& pause) {
    const unsigned request = m_requests;  // not changed while this thread has the engine
    const bool evaluates = m_evaluateWanted;
    // Whatever fails (an output past the texture budget), the job ends and the UI hears of it:
    // a request is never left pending.
    try {
        if (evaluates) {
            // Dropping intermediates: what the views show stays (runs again if it was dropped).
            if (!m_keepIntermediates) m_graph->setTransientOutputs(true, viewedNodes());
            QElapsedTimer cpu;
            cpu.start();
            const bool complete = m_graph->evaluate(pause).complete;
            m_runningMs += double(cpu.nsecsElapsed()) * 1e-6;
            if (!complete) {
                m_partial = true;
                ++m_stopped;
                return false;
            }
            m_lastEvaluationMs = m_runningMs;
            noteEmptyDraws();  // waits for the draws' answers: here, not on the UI thread
        }
        m_gpu.waitForReaders();
        m_frames.present(*m_graph);
        m_gpu.publishFrame();
    } catch (const std::exception& e) {
        logError(std::string("evaluation stopped: ") + e.what());
    }
    if (evaluates) {
        m_runningMs = 0.0;
        m_partial = false;
        m_evaluateWanted = false;
    }
    QMetaObject::invokeMethod(
        this, [this, request, evaluates] { evaluationEnded(request, evaluates); },
        Qt::QueuedConnection);
    return true;
}

void Document::evaluationEnded(unsigned request, bool graphRan) {
    m_gpu.engine().hold();
    const bool latest = request == m_requests;
    if (latest) m_evaluationQueued = false;
    if (!graphRan) {  // only copies of what is shown
        emit frameReady();
        return;
    }
    // An older request's end must not end the watch over newer code, not run yet.
    for (const RunningNode& slow : latest ? m_watch.evaluationEnded() : std::vector<RunningNode>{})
        logWarning("node '" + slow.node + "' took " +
                   formatDouble(std::round(slow.seconds * 10) / 10) + " s to evaluate, past the " +
                   formatDouble(m_watch.limitSeconds()) + " s limit (a loop that runs too long?)");
    m_needsApply = false;
    const qint64 now = m_clock.elapsed();
    m_evaluationTimes.push_back(now);
    while (!m_evaluationTimes.empty() && now - m_evaluationTimes.front() > 1000)
        m_evaluationTimes.pop_front();
    collectTimings();
    if (m_timer.pending() > 0) m_timingPoll.start();
    emit evaluated();
    emit frameReady();
}

double Document::framesPerSecond() const {
    if (m_evaluationTimes.empty() || m_clock.elapsed() - m_evaluationTimes.back() > 1000)
        return 0.0;
    return double(m_evaluationTimes.size());
}

void Document::noteEmptyDraws() {
    QStringList empty;
    for (NodeId id : m_graph->nodeIds()) {
        const auto* mesh = dynamic_cast<const GenericMeshNode*>(&m_graph->node(id));
        if (!mesh || !mesh->drewNothing()) continue;
        const QString name = QString::fromStdString(mesh->name());
        if (!m_drewNothing.contains(name))
            logWarning("node '" + mesh->name() +
                       "': nothing drawn: is the camera outside the mesh's bounds, or looking "
                       "away from it? (F in the viewer frames the mesh)");
        empty << name;
    }
    m_drewNothing = empty;
}

void Document::collectTimings() {
    // A poll never stops an evaluation: it waits for the next turn if the engine is busy.
    if (!m_gpu.engine().held() && !m_gpu.engine().tryHold()) return;
    m_gpu.makeCurrent();
    if (m_timer.collect() > 0) emit timingsUpdated();
    if (m_timer.pending() == 0) m_timingPoll.stop();
}

}  // namespace gratin::workbench
