#pragma once

#include <QWidget>
#include <vector>

#include "gratin/nodes/TransferFunction.h"

namespace gratin::workbench {

class Document;

/**
 * @brief Edits a transfer-function node's points over the histogram of the volume it colours:
 *        the opacity curve with one handle per point, filled with the point's colour, and the
 *        colour ramp beneath. Drag a handle to move its position and opacity; double-click on
 *        the curve's area to add a point, on a handle to choose its colour; right-click a
 *        handle to remove it. Each gesture is one undoable step (the points, and the preset
 *        becoming "custom" when it was a preset's).
 */
class TransferFunctionEditor : public QWidget {
    Q_OBJECT

public:
    TransferFunctionEditor(Document& doc, QString node, QWidget* parent = nullptr);

    const std::vector<nodes::TransferPoint>& points() const { return m_points; }
    /** @brief Voxel counts of the first volume node this ramp feeds, over its normalized range
     *         (VolumeNode::histogram()); empty when it feeds none that has read its volume. */
    const std::vector<std::size_t>& histogram() const { return m_histogram; }
    /** @brief Gives point @p index colour @p colour (what the colour dialog does). */
    void setPointColour(int index, const QColor& colour);

    /** @brief The widget position of point @p index (for tests and hit testing). */
    QPointF handlePosition(int index) const;

signals:
    void message(const QString& text);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    QSize sizeHint() const override { return {280, 150}; }
    QSize minimumSizeHint() const override { return {160, 110}; }

private:
    /** The area of the curve (opacity 0 at its bottom, 1 at its top) and of the colour strip. */
    QRectF curveArea() const;
    QRectF rampArea() const;
    int handleAt(QPointF p) const;
    /** Reads the node's points and the histogram of the volume it feeds. */
    void reload();
    /** Writes m_points into the node as one undo step. */
    void commit();

    Document& m_doc;
    QString m_node;
    std::vector<nodes::TransferPoint> m_points;
    std::vector<std::size_t> m_histogram;
    int m_dragged = -1;
};

}  // namespace gratin::workbench
