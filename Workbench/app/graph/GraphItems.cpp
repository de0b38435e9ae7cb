#include "graph/GraphItems.h"

#include <QGraphicsScene>
#include <QPaintEngine>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include "document/Document.h"
#include "graph/GraphScene.h"
#include "gratin/engine/core/Node.h"

namespace gratin::workbench {

namespace {

constexpr double kPortRow = 18.0;
constexpr double kThumbnail = 100.0;
constexpr double kFooter = 16.0;
constexpr double kPortRadius = 5.5;

}  // namespace

PortItem::PortItem(QGraphicsItem* parent, bool isInput, int index, const QString& name)
    : QGraphicsEllipseItem(-kPortRadius, -kPortRadius, 2 * kPortRadius, 2 * kPortRadius, parent),
      m_isInput(isInput),
      m_index(index),
      m_name(name) {
    setBrush(isInput ? QColor(110, 170, 240) : QColor(240, 180, 90));
    setPen(QPen(QColor(30, 30, 30), 1.0));
    setToolTip((isInput ? QObject::tr("input ") : QObject::tr("output ")) + name);
    setCursor(Qt::CrossCursor);
}

QString PortItem::nodeName() const {
    return static_cast<const NodeItem*>(parentItem())->name();
}

NodeItem::NodeItem(Document& doc, const QString& name) : m_doc(doc), m_name(name) {
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    const Node& n = *doc.node(name);
    const int rows = std::max(n.inputCount(), n.outputCount());
    const double ports = kHeader + rows * kPortRow;
    m_height = ports + (n.outputCount() > 0 ? kThumbnail + 6.0 : 0.0) + kFooter;
    for (int i = 0; i < n.inputCount(); ++i) {
        auto* port = new PortItem(this, true, i, QString::fromStdString(n.inputNames()[i]));
        port->setPos(0.0, kHeader + (i + 0.5) * kPortRow);
        m_inputs << port;
    }
    for (int i = 0; i < n.outputCount(); ++i) {
        auto* port = new PortItem(this, false, i, QString::fromStdString(n.outputNames()[i]));
        port->setPos(kWidth, kHeader + (i + 0.5) * kPortRow);
        m_outputs << port;
    }
    syncPosition();
    refresh();
}

PortItem* NodeItem::input(int index) const {
    return index >= 0 && index < m_inputs.size() ? m_inputs[index] : nullptr;
}

PortItem* NodeItem::output(int index) const {
    return index >= 0 && index < m_outputs.size() ? m_outputs[index] : nullptr;
}

void NodeItem::syncPosition() {
    const Node* n = m_doc.node(m_name);
    if (!n || (scene() && scene()->mouseGrabberItem() == this)) return;
    setPos(n->position().x, n->position().y);
}

void NodeItem::refresh() {
    const Node* n = m_doc.node(m_name);
    if (!n) return;
    QString tip = QString::fromStdString(n->typeInfo().name + " — " + n->typeInfo().description);
    if (!n->error().empty()) tip += "\n\n" + QString::fromStdString(n->error());
    setToolTip(tip);
    update();
}

QRectF NodeItem::boundingRect() const {
    return QRectF(-2, -2, kWidth + 4, m_height + 4);
}

QRectF NodeItem::thumbnailRect() const {
    const double top = m_height - kFooter - kThumbnail - 3.0;
    return QRectF(8, top, kWidth - 16, kThumbnail);
}

void NodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    const Node* n = m_doc.node(m_name);
    if (!n) return;
    const bool failed = !n->error().empty();
    QColor border = isSelected() ? QColor(250, 250, 250) : QColor(20, 20, 20);
    if (failed) border = QColor(230, 60, 50);
    painter->setPen(QPen(border, isSelected() || failed ? 2.0 : 1.0));
    painter->setBrush(QColor(58, 60, 66));
    painter->drawRoundedRect(QRectF(0, 0, kWidth, m_height), 6, 6);
    // Amber: edited, waiting for "Apply" (automatic updates off).
    const bool waiting = m_doc.needsApply() && m_doc.graph().isDirty(n->id());
    QColor header = waiting ? QColor(150, 110, 40) : QColor(80, 90, 110);
    if (failed) header = QColor(140, 45, 40);
    painter->setPen(Qt::NoPen);
    painter->setBrush(header);
    painter->drawRoundedRect(QRectF(1, 1, kWidth - 2, kHeader - 4), 5, 5);

    painter->setPen(Qt::white);
    QFont font = painter->font();
    font.setBold(true);
    painter->setFont(font);
    painter->drawText(QRectF(8, 2, kWidth - 16, 16), Qt::AlignLeft | Qt::AlignVCenter,
                      painter->fontMetrics().elidedText(m_name, Qt::ElideRight, int(kWidth - 16)));
    font.setBold(false);
    font.setPointSizeF(font.pointSizeF() * 0.85);
    painter->setFont(font);
    painter->setPen(QColor(200, 205, 215));
    painter->drawText(QRectF(8, 16, kWidth - 16, 14), Qt::AlignLeft | Qt::AlignVCenter,
                      QString::fromStdString(n->typeInfo().name));

    painter->setPen(QColor(220, 220, 220));
    for (const PortItem* p : m_inputs)
        painter->drawText(QRectF(10, p->y() - 8, kWidth / 2 - 10, 16),
                          Qt::AlignLeft | Qt::AlignVCenter, p->portName());
    for (const PortItem* p : m_outputs)
        painter->drawText(QRectF(kWidth / 2, p->y() - 8, kWidth / 2 - 10, 16),
                          Qt::AlignRight | Qt::AlignVCenter, p->portName());

    if (!m_outputs.isEmpty()) paintThumbnail(painter, thumbnailRect());

    QString footer;
    if (failed)
        footer = QObject::tr("error (see tooltip)");
    else if (const auto t = m_doc.timer().timing(n->id()))
        footer = QObject::tr("GPU %1 ms").arg(t->gpuMilliseconds, 0, 'f', 2);
    painter->setPen(failed ? QColor(255, 140, 130) : QColor(170, 200, 170));
    painter->drawText(QRectF(8, m_height - kFooter, kWidth - 16, kFooter - 2),
                      Qt::AlignLeft | Qt::AlignVCenter, footer);
}

void NodeItem::paintThumbnail(QPainter* painter, const QRectF& rect) {
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(30, 30, 32));
    painter->drawRect(rect);
    const gl::Texture2D* texture = m_doc.thumbnail(m_name);
    const Node* node = m_doc.node(m_name);
    // The engine texture is drawn directly only where the painter draws with OpenGL (the
    // editor's viewport); elsewhere (printing, a raster grab) the frame stays empty.
    if (!texture || painter->paintEngine()->type() != QPaintEngine::OpenGL2) return;
    // Logical viewport coordinates (the painter's transform), then device pixels.
    const QRectF device = painter->transform().mapRect(rect);
    const double ratio = painter->device()->devicePixelRatioF();
    const int deviceHeight = int(painter->device()->height() * ratio);
    const QSize size(texture->width(), texture->height());
    const QRectF fitted = [&] {
        const double zoom = TextureDrawer::fitZoom(size, device.size().toSize());
        QSizeF s(size.width() * zoom, size.height() * zoom);
        return QRectF(device.center() - QPointF(s.width() / 2, s.height() / 2), s);
    }();
    const QRect viewport(int(fitted.x() * ratio), deviceHeight - int(fitted.bottom() * ratio),
                         int(fitted.width() * ratio), int(fitted.height() * ratio));
    painter->beginNativePainting();
    m_doc.gpu().drawTexture(*texture,
                            {viewport, QPointF(size.width() / 2.0, size.height() / 2.0),
                             double(viewport.width()) / size.width()},
                            thumbnailSettings(node ? node->outputMetadata(0) : nullptr));
    painter->endNativePainting();
}

QVariant NodeItem::itemChange(GraphicsItemChange change, const QVariant& value) {
    if (change == ItemPositionHasChanged)
        if (auto* s = dynamic_cast<GraphScene*>(scene())) s->updateEdges(this);
    return QGraphicsItem::itemChange(change, value);
}

EdgeItem::EdgeItem(PortItem* from, PortItem* to) : m_from(from), m_to(to) {
    setPen(QPen(QColor(200, 200, 200), 2.0));
    setFlags(ItemIsSelectable);
    setZValue(-1);
    setToolTip(QObject::tr("%1.%2 → %3.%4 (select and press Delete to disconnect)")
                   .arg(from->nodeName(), from->portName(), to->nodeName(), to->portName()));
    updatePath();
}

QPainterPath EdgeItem::curve(QPointF from, QPointF to) {
    QPainterPath path(from);
    const double dx = std::max(40.0, std::abs(to.x() - from.x()) * 0.5);
    path.cubicTo(from + QPointF(dx, 0), to - QPointF(dx, 0), to);
    return path;
}

void EdgeItem::updatePath() {
    setPath(curve(m_from->scenePos(), m_to->scenePos()));
    setPen(QPen(isSelected() ? QColor(255, 220, 120) : QColor(200, 200, 200), 2.0));
}

}  // namespace gratin::workbench
