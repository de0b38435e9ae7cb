#pragma once

#include <QGraphicsItem>
#include <QGraphicsPathItem>
#include <QString>

namespace gratin::workbench {

class Document;

/** @brief An input or output port of a node item: where edges start and end. */
class PortItem : public QGraphicsEllipseItem {
public:
    enum { Type = UserType + 1 };
    PortItem(QGraphicsItem* parent, bool isInput, int index, const QString& name);
    int type() const override { return Type; }
    bool isInput() const { return m_isInput; }
    int index() const { return m_index; }
    const QString& portName() const { return m_name; }
    /** @brief Name of the node it belongs to. */
    QString nodeName() const;

private:
    bool m_isInput;
    int m_index;
    QString m_name;
};

/**
 * @brief A node in the graph editor: its name and type, ports, a live thumbnail of its first
 *        output drawn straight from the engine texture, and its state — an error (red), waiting
 *        for "apply" (amber) — and its last GPU time.
 */
class NodeItem : public QGraphicsItem {
public:
    enum { Type = UserType + 2 };
    static constexpr double kWidth = 170.0;
    static constexpr double kHeader = 34.0;  ///< the title bar: name and type

    NodeItem(Document& doc, const QString& name);
    int type() const override { return Type; }
    const QString& name() const { return m_name; }
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    PortItem* input(int index) const;
    PortItem* output(int index) const;
    /** @brief Re-reads the tooltip and repaints (state, thumbnail, timing). */
    void refresh();
    /** @brief Takes the node's position (after a move command); not while being dragged. */
    void syncPosition();

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    void paintThumbnail(QPainter* painter, const QRectF& rect);
    QRectF thumbnailRect() const;

    Document& m_doc;
    QString m_name;
    QList<PortItem*> m_inputs, m_outputs;
    double m_height = 0.0;
};

/** @brief An edge, from an output port to an input port. */
class EdgeItem : public QGraphicsPathItem {
public:
    enum { Type = UserType + 3 };
    EdgeItem(PortItem* from, PortItem* to);
    int type() const override { return Type; }
    PortItem* from() const { return m_from; }
    PortItem* to() const { return m_to; }
    void updatePath();
    /** @brief The curve drawn between two scene points (also for the edge being dragged). */
    static QPainterPath curve(QPointF from, QPointF to);

private:
    PortItem* m_from;
    PortItem* m_to;
};

}  // namespace gratin::workbench
