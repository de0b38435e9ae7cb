#include "graph/GraphScene.h"

#include "document/Document.h"
#include "graph/GraphItems.h"

namespace gratin::workbench {

GraphScene::GraphScene(Document& doc, QObject* parent) : QGraphicsScene(parent), m_doc(doc) {
    setBackgroundBrush(QColor(40, 42, 46));
    connect(&doc, &Document::structureChanged, this, &GraphScene::rebuild);
    connect(&doc, &Document::nodeChanged, this, [this](const QString& name) {
        // An inner node of a group changes its group's picture.
        const QString top = name.section('/', 0, 0);
        if (NodeItem* item = m_nodes.value(top)) {
            item->syncPosition();
            item->refresh();
        }
    });
    const auto repaintAll = [this] {
        for (NodeItem* item : m_nodes) item->refresh();
    };
    connect(&doc, &Document::frameReady, this, repaintAll);
    connect(&doc, &Document::timingsUpdated, this, repaintAll);
    connect(this, &QGraphicsScene::selectionChanged, this, [this] {
        if (m_rebuilding) return;  // items are being deleted
        for (EdgeItem* e : m_edges) e->updatePath();
        emit nodeSelectionChanged(selectedNodes());
    });
    rebuild();
}

GraphScene::~GraphScene() {
    // QGraphicsScene's destructor deletes the items, which may signal a selection change.
    m_rebuilding = true;
    m_nodes.clear();
    m_edges.clear();
}

void GraphScene::rebuild() {
    const QStringList selected = selectedNodes();
    emit aboutToRebuild();
    m_rebuilding = true;
    m_nodes.clear();
    m_edges.clear();
    clear();
    Graph& graph = m_doc.graph();
    for (NodeId id : graph.nodeIds()) {
        const QString name = QString::fromStdString(graph.node(id).name());
        auto* item = new NodeItem(m_doc, name);
        addItem(item);
        m_nodes.insert(name, item);
    }
    for (const Connection& c : graph.connections()) {
        NodeItem* from = m_nodes.value(QString::fromStdString(graph.node(c.from.node).name()));
        NodeItem* to = m_nodes.value(QString::fromStdString(graph.node(c.to.node).name()));
        auto* edge = new EdgeItem(from->output(c.from.port), to->input(c.to.port));
        addItem(edge);
        m_edges << edge;
    }
    for (const QString& name : selected)
        if (NodeItem* item = m_nodes.value(name)) item->setSelected(true);
    m_rebuilding = false;
    for (EdgeItem* e : m_edges) e->updatePath();
    // Panels follow the selection; a rebuild that keeps it changes nothing for them.
    if (selectedNodes() != selected) emit nodeSelectionChanged(selectedNodes());
}

QStringList GraphScene::selectedNodes() const {
    QStringList names;
    for (NodeId id : m_doc.graph().nodeIds()) {
        const QString name = QString::fromStdString(m_doc.graph().node(id).name());
        if (NodeItem* item = m_nodes.value(name); item && item->isSelected()) names << name;
    }
    return names;
}

void GraphScene::selectNodes(const QStringList& names) {
    m_rebuilding = true;  // one signal for the whole change
    clearSelection();
    for (const QString& name : names)
        if (NodeItem* item = m_nodes.value(name)) item->setSelected(true);
    m_rebuilding = false;
    for (EdgeItem* e : m_edges) e->updatePath();
    emit nodeSelectionChanged(selectedNodes());
}

QList<EdgeItem*> GraphScene::selectedEdges() const {
    QList<EdgeItem*> out;
    for (EdgeItem* e : m_edges)
        if (e->isSelected()) out << e;
    return out;
}

void GraphScene::updateEdges(NodeItem* node) {
    for (EdgeItem* e : m_edges)
        if (e->from()->parentItem() == node || e->to()->parentItem() == node) e->updatePath();
}

void GraphScene::commitMoves() {
    QHash<QString, QPointF> moved;
    for (auto it = m_nodes.begin(); it != m_nodes.end(); ++it) {
        const glm::vec2 p = m_doc.node(it.key())->position();
        if (QPointF(p.x, p.y) != it.value()->pos()) moved.insert(it.key(), it.value()->pos());
    }
    if (!moved.isEmpty()) m_doc.moveNodes(moved);
}

}  // namespace gratin::workbench
