#pragma once

#include <QGraphicsScene>
#include <QHash>

namespace gratin::workbench {

class Document;
class NodeItem;
class EdgeItem;

/** @brief The graph editor's scene: one item per top-level node and per edge, rebuilt from the
 *         document when its structure changes. */
class GraphScene : public QGraphicsScene {
    Q_OBJECT

public:
    explicit GraphScene(Document& doc, QObject* parent = nullptr);
    ~GraphScene() override;

    NodeItem* nodeItem(const QString& name) const { return m_nodes.value(name); }
    /** @brief Names of the selected nodes, in the order they were added to the graph. */
    QStringList selectedNodes() const;
    void selectNodes(const QStringList& names);
    QList<EdgeItem*> selectedEdges() const;
    void updateEdges(NodeItem* node);
    /** @brief Tells the document where the selected nodes went after a drag. */
    void commitMoves();

signals:
    /** The node selection changed (names of the selected nodes). */
    void nodeSelectionChanged(const QStringList& names);
    /** Every item is about to be deleted (an edit rebuilds the scene): drop pointers to them. */
    void aboutToRebuild();

private:
    void rebuild();

    Document& m_doc;
    QHash<QString, NodeItem*> m_nodes;
    QList<EdgeItem*> m_edges;
    bool m_rebuilding = false;
};

}  // namespace gratin::workbench
