#include "Document.h"

#include <QDir>
#include <QFileInfo>

#include "EditCommands.h"
#include "FileSettings.h"
#include "gratin/engine/Error.h"
#include "gratin/engine/GenericMeshNode.h"
#include "gratin/engine/GenericNode.h"
#include "gratin/engine/Grouping.h"
#include "gratin/engine/PipelineFile.h"

namespace gratin::workbench {

Document::Document(GpuContext& gpu, const NodeRegistry& registry, QObject* parent)
    : QObject(parent), m_gpu(gpu), m_registry(&registry) {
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
    m_graph = std::move(graph);
    m_graph->setApplyObserver(&m_timer);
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
    const std::string oldBase = m_graph->baseDirectory();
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
    m_undo.setClean();
    emit filePathChanged(m_filePath);
}

std::string Document::text() const {
    return serializePipeline(*m_graph);
}

Node* Document::node(const QString& path) {
    return findNodeByPath(*m_graph, path.toStdString());
}

Node& Document::requireNode(const QString& path) {
    Node* n = node(path);
    if (!n) throw Error("no node named '" + path.toStdString() + "'");
    return *n;
}

const gl::Texture2D* Document::texture(const QString& path, int port) {
    Node* n = node(path);
    if (!n || port < 0 || port >= n->outputCount()) return nullptr;
    return n->outputTexture(port);
}

template <class Edit>
auto Document::editStructure(const QString& label, Edit&& edit) {
    m_gpu.makeCurrent();
    const std::string before = text();
    try {
        auto result = edit();
        const std::string after = text();
        if (after == before) return result;  // nothing changed: no undo step, not modified
        m_undo.push(new SnapshotCommand(*this, label, before, after, m_graph->baseDirectory()));
        emit structureChanged();
        requestEvaluation();
        return result;
    } catch (...) {
        if (text() != before) restore(before, m_graph->baseDirectory());  // nothing left behind
        throw;
    }
}

void Document::restore(const std::string& text, const std::string& baseDirectory) {
    m_gpu.makeCurrent();
    auto graph = parsePipeline(text, *m_registry, m_filePath.toStdString());
    graph->setBaseDirectory(baseDirectory);
    // The text holds the frame of its time; undo does not move the current frame.
    const int frame = m_graph->frame();
    graph->setFrame(frame);
    replaceGraph(std::move(graph));
    emit frameChanged(frame);
}

QString Document::addNode(const std::string& typeId, int version, QPointF position) {
    m_gpu.makeCurrent();
    return addNode(m_registry->create(typeId, version), position);
}

QString Document::addNode(std::unique_ptr<Node> node, QPointF position) {
    node->setPosition({float(position.x()), float(position.y())});
    const QString type = QString::fromStdString(node->typeInfo().name);
    return editStructure(tr("Add %1").arg(type), [&] {
        const NodeId id = m_graph->addNode(std::move(node));
        return QString::fromStdString(m_graph->node(id).name());
    });
}

void Document::removeNodes(const QStringList& names) {
    if (names.isEmpty()) return;
    editStructure(names.size() == 1 ? tr("Delete %1").arg(names.front()) : tr("Delete nodes"), [&] {
        for (const QString& name : names) m_graph->removeNode(requireNode(name).id());
        return 0;
    });
}

void Document::connectPorts(const QString& from, int output, const QString& to, int input) {
    editStructure(tr("Connect %1 to %2").arg(from, to), [&] {
        const Endpoint target{requireNode(to).id(), input};
        // Dropping on a connected input replaces its edge, as in every node editor; a refused
        // connection puts the old edge back.
        const std::optional<Endpoint> old = m_graph->source(target.node, input);
        if (old) m_graph->disconnect(target);
        try {
            m_graph->connect({requireNode(from).id(), output}, target);
        } catch (const Error&) {
            if (old) m_graph->connect(*old, target);
            throw;
        }
        return 0;
    });
}

void Document::disconnectInputs(const QList<QPair<QString, int>>& inputs) {
    if (inputs.isEmpty()) return;
    editStructure(tr("Disconnect"), [&] {
        for (const auto& [to, input] : inputs) m_graph->disconnect({requireNode(to).id(), input});
        return 0;
    });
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

void Document::setCamera(const QString& nodeName, const Camera& camera, const QStringList& linked) {
    Cameras before, after;
    for (const QString& name : QStringList{nodeName} + linked) {
        auto* mesh = dynamic_cast<GenericMeshNode*>(&requireNode(name));
        if (!mesh) throw Error("node '" + name.toStdString() + "' has no camera");
        before.insert(name, mesh->camera());
        after.insert(name, camera);
    }
    m_undo.push(new CameraCommand(*this, nodeName, before, after));
}

void Document::setTimeline(const Timeline& timeline) {
    if (timeline == m_graph->timeline()) return;
    editStructure(tr("Change the timeline"), [&] {
        m_graph->setTimeline(timeline);
        return 0;
    });
    emit frameChanged(m_graph->frame());
}

void Document::editSettings(const QString& name, const QString& label,
                            const std::function<void(Node&)>& change) {
    editStructure(label, [&] {
        Node& n = requireNode(name);
        change(n);
        n.markDirty();
        return 0;
    });
    emit nodeChanged(name);
}

QString Document::groupNodes(const QStringList& names) {
    return editStructure(tr("Group"), [&] {
        std::vector<NodeId> ids;
        for (const QString& name : names) ids.push_back(requireNode(name).id());
        return QString::fromStdString(m_graph->node(gratin::groupNodes(*m_graph, ids)).name());
    });
}

QStringList Document::ungroupNode(const QString& name) {
    return editStructure(tr("Ungroup %1").arg(name), [&] {
        QStringList names;
        for (NodeId id : gratin::ungroupNode(*m_graph, requireNode(name).id()))
            names << QString::fromStdString(m_graph->node(id).name());
        return names;
    });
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
    return editStructure(tr("Paste"), [&] {
        const std::vector<Connection> edges = incoming->connections();
        std::map<NodeId, NodeId> moved;
        QStringList names;
        for (NodeId id : incoming->nodeIds()) {
            const std::string name = incoming->node(id).name();
            std::unique_ptr<Node> n = incoming->removeNode(id);
            n->setPosition(n->position() + glm::vec2(float(offset.x()), float(offset.y())));
            const NodeId added =
                m_graph->addNode(std::move(n), m_graph->findNode(name) ? "" : name);
            moved[id] = added;
            names << QString::fromStdString(m_graph->node(added).name());
        }
        for (const Connection& c : edges)
            m_graph->connect({moved.at(c.from.node), c.from.port},
                             {moved.at(c.to.node), c.to.port});
        return names;
    });
}

void Document::setFrame(int frame) {
    if (frame == m_graph->frame()) return;
    m_gpu.makeCurrent();
    m_graph->setFrame(frame);
    emit frameChanged(frame);
    requestEvaluation();
}

void Document::nodeEdited(const QString& name) {
    emit nodeChanged(name);
    requestEvaluation();
}

void Document::setAutoUpdate(bool on) {
    m_autoUpdate = on;
    if (on && m_needsApply) requestEvaluation();
}

void Document::requestEvaluation() {
    if (!m_autoUpdate) {
        m_needsApply = true;
        return;
    }
    if (m_evaluationQueued) return;
    m_evaluationQueued = true;
    QTimer::singleShot(0, this, [this] {
        m_evaluationQueued = false;
        evaluateNow();
    });
}

void Document::evaluateNow() {
    m_gpu.makeCurrent();
    QElapsedTimer cpu;
    cpu.start();
    m_graph->evaluate();
    m_lastEvaluationMs = double(cpu.nsecsElapsed()) * 1e-6;
    m_gpu.publishFrame();
    m_needsApply = false;
    const qint64 now = m_clock.elapsed();
    m_evaluationTimes.push_back(now);
    while (!m_evaluationTimes.empty() && now - m_evaluationTimes.front() > 1000)
        m_evaluationTimes.pop_front();
    collectTimings();
    if (m_timer.pending() > 0) m_timingPoll.start();
    emit evaluated();
}

double Document::framesPerSecond() const {
    if (m_evaluationTimes.empty() || m_clock.elapsed() - m_evaluationTimes.back() > 1000)
        return 0.0;
    return double(m_evaluationTimes.size());
}

void Document::collectTimings() {
    m_gpu.makeCurrent();
    if (m_timer.collect() > 0) emit timingsUpdated();
    if (m_timer.pending() == 0) m_timingPoll.stop();
}

}  // namespace gratin::workbench
