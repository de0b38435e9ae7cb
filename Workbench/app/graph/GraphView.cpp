#include "graph/GraphView.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QFileInfo>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
#include <QOpenGLWidget>
#include <QScrollBar>
#include <QStringListModel>
#include <QTimer>
#include <QUrl>
#include <algorithm>

#include "document/Document.h"
#include "graph/GraphItems.h"
#include "graph/GraphScene.h"
#include "graph/NodeTypeSearch.h"
#include "gratin/engine/core/Error.h"

namespace gratin::workbench {

GraphView::GraphView(Document& doc, GraphScene& scene, QWidget* parent)
    : QGraphicsView(&scene, parent), m_doc(doc), m_scene(scene) {
    setViewport(new QOpenGLWidget);
    setViewportUpdateMode(FullViewportUpdate);  // required by an OpenGL viewport
    setRenderHint(QPainter::Antialiasing);
    setDragMode(RubberBandDrag);
    setAcceptDrops(true);
    setTransformationAnchor(AnchorUnderMouse);
    setSceneRect(-5000, -5000, 10000, 10000);
    // The scene deletes the dragged port and the rubber line when an edit rebuilds it.
    connect(&scene, &GraphScene::aboutToRebuild, this, [this] {
        m_dragFrom = nullptr;
        m_dragLine = nullptr;
    });
    centerOn(300, 150);
}

PortItem* GraphView::portAt(QPoint viewPosition) const {
    for (QGraphicsItem* item : items(QRect(viewPosition - QPoint(4, 4), QSize(9, 9))))
        if (item->type() == PortItem::Type) return static_cast<PortItem*>(item);
    return nullptr;
}

QPointF GraphView::placementPoint() const {
    const QRect view = viewport()->rect();
    const QPoint cursor = viewport()->mapFromGlobal(QCursor::pos());
    QPointF at = mapToScene(view.contains(cursor) ? cursor : view.center());
    // A node hangs right and down from where it is put: keep all of it (as tall as a node
    // with a thumbnail and a few ports) in sight.
    const QRectF visible = mapToScene(view).boundingRect();
    const QSizeF node(NodeItem::kWidth + 4, 200);
    at.setX(std::clamp(at.x(), visible.left(),
                       std::max(visible.left(), visible.right() - node.width())));
    at.setY(std::clamp(at.y(), visible.top(),
                       std::max(visible.top(), visible.bottom() - node.height())));
    return at;
}

void GraphView::showRefusal(const QString& reason, QPointF at) {
    // A label over the view, not a scene item: the scene is rebuilt by edits.
    if (!m_refusal) {
        m_refusal = new QLabel(this);
        m_refusal->setObjectName("refusal");
        m_refusal->setStyleSheet("background: #402020; color: #ffb0a0; padding: 4px;");
        m_hideRefusal.setSingleShot(true);
        m_hideRefusal.setInterval(4000);
        connect(&m_hideRefusal, &QTimer::timeout, m_refusal, &QWidget::hide);
    }
    // Beside the port, wrapped to the view's width and moved inside it: never cut off.
    m_refusal->setWordWrap(false);
    m_refusal->setText(reason);
    m_refusal->adjustSize();
    const int room = std::max(120, width() - 8);
    if (m_refusal->width() > room) {
        m_refusal->setWordWrap(true);
        m_refusal->setFixedWidth(room);
        m_refusal->setFixedHeight(m_refusal->heightForWidth(room));
    } else {
        m_refusal->setMinimumSize(0, 0);
        m_refusal->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
        m_refusal->adjustSize();
    }
    const QPoint wanted = mapFromScene(at) + QPoint(12, -30);
    m_refusal->move(std::clamp(wanted.x(), 4, std::max(4, width() - m_refusal->width() - 4)),
                    std::clamp(wanted.y(), 4, std::max(4, height() - m_refusal->height() - 4)));
    m_refusal->show();
    m_refusal->raise();
    m_hideRefusal.start();
    emit message(reason);
}

bool GraphView::tryConnect(PortItem* a, PortItem* b) {
    const QPointF at = b->scenePos();
    if (a->isInput() == b->isInput()) {
        showRefusal(a->isInput() ? tr("connect an output to an input, not two inputs")
                                 : tr("connect an output to an input, not two outputs"),
                    at);
        return false;
    }
    // The edit rebuilds the scene, deleting the port items: keep what is needed of them.
    const PortItem* out = a->isInput() ? b : a;
    const PortItem* in = a->isInput() ? a : b;
    const QString from = out->nodeName(), to = in->nodeName();
    const QString fromPort = out->portName(), toPort = in->portName();
    const int output = out->index(), input = in->index();
    try {
        m_doc.connectPorts(from, output, to, input);
        emit message(tr("connected %1.%2 to %3.%4").arg(from, fromPort, to, toPort));
        return true;
    } catch (const Error& e) {
        showRefusal(tr("refused: %1").arg(QString::fromUtf8(e.what())), at);
        return false;
    }
}

void GraphView::paintEvent(QPaintEvent* event) {
    const EngineThread::Borrow engine(m_doc.gpu().engine());
    QGraphicsView::paintEvent(event);
}

void GraphView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::MiddleButton) {
        m_panning = true;
        m_panStart = event->pos();
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() == Qt::LeftButton) {
        if (PortItem* port = portAt(event->pos())) {
            m_dragFrom = port;
            m_dragLine =
                m_scene.addPath(QPainterPath(), QPen(QColor(255, 220, 120), 2.0, Qt::DashLine));
            return;
        }
    }
    QGraphicsView::mousePressEvent(event);
}

void GraphView::mouseMoveEvent(QMouseEvent* event) {
    if (m_panning) {
        const QPoint d = event->pos() - m_panStart;
        m_panStart = event->pos();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        return;
    }
    if (m_dragFrom && m_dragLine) {
        const QPointF a = m_dragFrom->scenePos(), b = mapToScene(event->pos());
        m_dragLine->setPath(m_dragFrom->isInput() ? EdgeItem::curve(b, a) : EdgeItem::curve(a, b));
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void GraphView::mouseReleaseEvent(QMouseEvent* event) {
    if (m_panning && event->button() == Qt::MiddleButton) {
        m_panning = false;
        unsetCursor();
        return;
    }
    if (m_dragLine && event->button() == Qt::LeftButton) {
        PortItem* from = std::exchange(m_dragFrom, nullptr);
        delete std::exchange(m_dragLine, nullptr);
        if (PortItem* to = portAt(event->pos()); to && to != from) tryConnect(from, to);
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
    if (event->button() == Qt::LeftButton) m_scene.commitMoves();
}

void GraphView::mouseDoubleClickEvent(QMouseEvent* event) {
    for (QGraphicsItem* item : items(event->pos())) {
        while (item && item->type() != NodeItem::Type) item = item->parentItem();
        if (item) {
            auto* node = static_cast<NodeItem*>(item);
            if (node->mapFromScene(mapToScene(event->pos())).y() < NodeItem::kHeader)
                startRename(node->name());
            else
                emit nodeActivated(node->name());
            return;
        }
    }
    QGraphicsView::mouseDoubleClickEvent(event);
}

void GraphView::wheelEvent(QWheelEvent* event) {
    const double factor = std::pow(1.0015, event->angleDelta().y());
    const double scale = transform().m11() * factor;
    if (scale > 0.1 && scale < 4.0) this->scale(factor, factor);
}

void GraphView::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Tab && !m_scene.focusItem()) {
        showQuickAdd();
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

bool GraphView::event(QEvent* event) {
    // Tab would move the focus to the next widget before keyPressEvent sees it.
    if (event->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Tab) {
        keyPressEvent(static_cast<QKeyEvent*>(event));
        return true;
    }
    return QGraphicsView::event(event);
}

void GraphView::frameAll() {
    const QRectF bounds = m_scene.itemsBoundingRect().adjusted(-30, -30, 30, 30);
    if (bounds.isEmpty()) return;
    fitInView(bounds, Qt::KeepAspectRatio);
    if (transform().m11() > 1.0) setTransform(QTransform());
    centerOn(bounds.center());
}

void GraphView::showQuickAdd() {
    delete findChild<QLineEdit*>("quickAdd");  // one box at a time (a finished one goes later)
    const QPointF at = placementPoint();
    QStringList types;
    QHash<QString, std::pair<std::string, int>> byLabel;
    for (const NodeHandle* h : m_doc.registry().handles()) {
        const NodeTypeInfo& info = h->info();
        const QString label =
            QString::fromStdString(info.path + info.name) +
            (m_doc.registry().versions(info.id).size() > 1 ? QString(" (v%1)").arg(info.version)
                                                           : QString());
        types << label;
        byLabel.insert(label, {info.id, info.version});
    }
    auto* box = new QLineEdit(this);
    box->setObjectName("quickAdd");
    box->setPlaceholderText(tr("add node: type to search"));
    box->installEventFilter(this);  // Escape closes it
    // The matches are ours (words, any order: "generic im" finds Generic/Image), so the
    // completer shows its model as it is.
    auto* matches = new QStringListModel(box);
    auto* completer = new QCompleter(matches, box);
    completer->setCompletionMode(QCompleter::UnfilteredPopupCompletion);
    box->setCompleter(completer);
    box->resize(260, box->sizeHint().height());
    // At the cursor, and all of it inside the view.
    const QPoint corner = mapFromScene(at);
    box->move(std::clamp(corner.x(), 0, std::max(0, viewport()->width() - box->width())),
              std::clamp(corner.y(), 0, std::max(0, viewport()->height() - box->height())));
    box->show();
    box->setFocus();
    connect(box, &QLineEdit::textEdited, this, [types, matches, completer](const QString& text) {
        matches->setStringList(bestNodeTypeMatches(text, types));
        if (matches->rowCount() > 0) completer->complete();
    });
    // Return and a suggestion clicked or chosen both add, once: the best match unless the
    // text names a type.
    auto add = [this, box, byLabel, types, at](const QString& text) {
        if (box->property("added").toBool()) return;
        box->setProperty("added", true);
        auto it = byLabel.find(text);
        if (it == byLabel.end()) {
            const QStringList best = bestNodeTypeMatches(text, types);
            if (!best.isEmpty()) it = byLabel.find(best.front());
        }
        if (it != byLabel.end()) {
            try {
                m_scene.selectNodes({m_doc.addNode(it->first, it->second, at)});
            } catch (const Error& e) {
                emit message(QString::fromUtf8(e.what()));
            }
        } else if (!text.trimmed().isEmpty()) {
            emit message(tr("no node type matches '%1'").arg(text));
        }
        box->deleteLater();
        setFocus();
    };
    connect(completer, qOverload<const QString&>(&QCompleter::activated), box, add);
    connect(box, &QLineEdit::returnPressed, box, [box, add] { add(box->text()); });
    // Leaving the box (Escape, a click elsewhere) adds nothing; choosing from the popup takes
    // the focus only for a moment.
    connect(box, &QLineEdit::editingFinished, box, [box, completer] {
        if (!completer->popup()->isVisible()) box->deleteLater();
    });
}

bool GraphView::eventFilter(QObject* watched, QEvent* event) {
    // Escape closes the rename and quick-add boxes without a change.
    if (event->type() == QEvent::KeyPress &&
        static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape &&
        (watched->objectName() == "renameNode" || watched->objectName() == "quickAdd")) {
        watched->deleteLater();
        setFocus();
        return true;
    }
    return QGraphicsView::eventFilter(watched, event);
}

void GraphView::startRename(const QString& name) {
    NodeItem* node = m_scene.nodeItem(name);
    if (!node) return;
    delete viewport()->findChild<QLineEdit*>("renameNode");
    auto* box = new QLineEdit(name, viewport());
    box->setObjectName("renameNode");
    box->setToolTip(
        tr("The node's name: unique, without '/' or ':' (Return renames, Escape "
           "does not)"));
    const QRectF title = node->mapRectToScene(QRectF(0, 0, NodeItem::kWidth, 22));
    box->setGeometry(mapFromScene(title).boundingRect());
    box->selectAll();
    box->show();
    box->setFocus();
    box->installEventFilter(this);  // Escape closes it
    connect(box, &QLineEdit::returnPressed, this, [this, box, name] {
        const QString wanted = box->text().trimmed();
        box->deleteLater();
        setFocus();
        if (wanted.isEmpty() || wanted == name) return;
        try {
            emit nodeRenamed(m_doc.renameNode(name, wanted));
        } catch (const Error& e) {
            showRefusal(tr("cannot rename %1: %2").arg(name, QString::fromUtf8(e.what())),
                        m_scene.nodeItem(name) ? m_scene.nodeItem(name)->scenePos() : QPointF());
        }
    });
    connect(box, &QLineEdit::editingFinished, box, &QObject::deleteLater);
}

namespace {

/** The local files a drag carries. */
QStringList localFiles(const QMimeData& data) {
    QStringList files;
    for (const QUrl& url : data.urls())
        if (url.isLocalFile()) files << url.toLocalFile();
    return files;
}

}  // namespace

void GraphView::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasFormat(kNodeTypeMime) || !localFiles(*event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void GraphView::dragMoveEvent(QDragMoveEvent* event) {
    if (event->mimeData()->hasFormat(kNodeTypeMime) || !localFiles(*event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

std::optional<DataFileReader> GraphView::chooseReader(const QString& path) {
    const QString name = QFileInfo(path).fileName();
    const std::vector<DataFileReader> readers = m_doc.readersOf(path);
    if (readers.empty()) {
        emit message(tr("no node reads %1 (not an image, mesh, volume or terrain file)").arg(name));
        return std::nullopt;
    }
    if (readers.size() == 1) return readers.front();
    QStringList labels;
    for (const DataFileReader& r : readers) labels << QString::fromStdString(r.label);
    bool ok = false;
    const QString chosen =
        QInputDialog::getItem(this, tr("Open %1").arg(name),
                              tr("Which kind of data is %1?").arg(name), labels, 0, false, &ok);
    if (!ok) return std::nullopt;
    return readers[std::size_t(labels.indexOf(chosen))];
}

QStringList GraphView::addDataFile(const QString& path, const DataFileReader& reader, QPointF at) {
    try {
        const QStringList added = m_doc.addDataFile(path, reader, at);
        m_scene.selectNodes(added);
        return added;
    } catch (const std::exception& e) {
        emit message(tr("cannot add %1: %2").arg(QFileInfo(path).fileName(), e.what()));
        return {};
    }
}

QStringList GraphView::addDataFiles(const QStringList& paths, QPointF at) {
    QStringList added;
    for (const QString& path : paths) {
        const std::optional<DataFileReader> reader = chooseReader(path);
        if (!reader) continue;
        const QStringList nodes = addDataFile(path, *reader, at);
        if (!nodes.isEmpty()) at += QPointF(0.0, 140.0);
        added << nodes;
    }
    if (!added.isEmpty()) m_scene.selectNodes(added);
    return added;
}

void GraphView::dropEvent(QDropEvent* event) {
    if (const QStringList files = localFiles(*event->mimeData()); !files.isEmpty()) {
        // Copied, never moved; the nodes are added once the drag is over, so that a question
        // (which kind of data?) does not run inside the drop.
        event->setDropAction(Qt::CopyAction);
        event->accept();
        const QPointF at = mapToScene(event->position().toPoint());
        QTimer::singleShot(0, this, [this, files, at] { addDataFiles(files, at); });
        return;
    }
    const QStringList parts = QString::fromUtf8(event->mimeData()->data(kNodeTypeMime)).split('\n');
    if (parts.size() != 2) return;
    try {
        const QString name = m_doc.addNode(parts[0].toStdString(), parts[1].toInt(),
                                           mapToScene(event->position().toPoint()));
        m_scene.selectNodes({name});
        event->acceptProposedAction();
    } catch (const Error& e) {
        emit message(QString::fromUtf8(e.what()));
    }
}

}  // namespace gratin::workbench
