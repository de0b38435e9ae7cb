#pragma once

#include <QGraphicsView>
#include <QTimer>
#include <optional>

#include "document/DataFileNodes.h"

class QGraphicsPathItem;
class QLabel;

namespace gratin::workbench {

class Document;
class GraphScene;
class PortItem;

/** @brief Mime type of a node type dragged from the node library: "id\nversion". */
inline constexpr const char* kNodeTypeMime = "application/x-gratin-node-type";

/**
 * @brief The pipeline panel: the graph scene on an OpenGL viewport (so thumbnails draw engine
 *        textures), connecting by dragging between ports, dropping node types from the library,
 *        a quick-add box (Tab), dropping data files (images, meshes, volumes, terrains), wheel
 *        zoom and middle-button pan.
 */
class GraphView : public QGraphicsView {
    Q_OBJECT

public:
    GraphView(Document& doc, GraphScene& scene, QWidget* parent = nullptr);

    /** @brief Scene point under the mouse, or the view's centre when it is outside. */
    QPointF placementPoint() const;
    /** @brief The last refusal shown over the view (nullptr before the first). */
    QLabel* refusal() const { return m_refusal; }
    /** @brief Connects, or shows why not (on the view, and through message()). */
    bool tryConnect(PortItem* a, PortItem* b);
    /** @brief Shows every node (at most at 1:1). */
    void frameAll();
    /** @brief Opens the quick-add box at the mouse position. */
    void showQuickAdd();
    /** @brief A name field over @p node's title (a double click there): Return renames the
     *         node (one undo step), Escape or leaving it does not. */
    void startRename(const QString& node);
    /**
     * @brief Adds the nodes that show each data file of @p paths at @p at (and below), each
     *        its own undo step, and selects them (Document::addDataFile). A file two kinds of
     *        node read (.vtk, .tif) asks which; one that no node reads is reported through
     *        message(). Returns the names added.
     */
    QStringList addDataFiles(const QStringList& paths, QPointF at);
    /** @brief The node type that reads @p path: the only one, or the one the user chooses
     *         (a dialog); nullopt when none reads it (reported) or the user cancels. */
    std::optional<DataFileReader> chooseReader(const QString& path);
    /** @brief Adds the nodes that show @p path, read by @p reader, at @p at and selects them;
     *         an error is reported through message(). */
    QStringList addDataFile(const QString& path, const DataFileReader& reader, QPointF at);

signals:
    void message(const QString& text);
    /** A node was double-clicked (not on its title): show it in the viewer. */
    void nodeActivated(const QString& name);
    /** A node was renamed from its title: @p path is its new path. */
    void nodeRenamed(const QString& path);

protected:
    /** Paints with the engine borrowed (the items read their nodes), not through compositing. */
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    bool event(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    PortItem* portAt(QPoint viewPosition) const;
    void showRefusal(const QString& reason, QPointF at);

    Document& m_doc;
    GraphScene& m_scene;
    PortItem* m_dragFrom = nullptr;
    QGraphicsPathItem* m_dragLine = nullptr;
    QLabel* m_refusal = nullptr;
    QTimer m_hideRefusal;
    QPoint m_panStart;
    bool m_panning = false;
};

}  // namespace gratin::workbench
