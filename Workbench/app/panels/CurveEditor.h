#pragma once

#include <QWidget>

#include "gratin/engine/core/Curve.h"

namespace gratin::workbench {

/**
 * @brief Draws one keyframe curve over the timeline and edits it: drag a key to move it in time
 *        and value, double-click to add a key on the curve, Delete removes the selected key.
 */
class CurveEditor : public QWidget {
    Q_OBJECT

public:
    explicit CurveEditor(QWidget* parent = nullptr);
    void setCurve(const Curve& curve);
    const Curve& curve() const { return m_curve; }
    /** @brief Time range shown, seconds. */
    void setTimeRange(double first, double last);
    void setCurrentTime(double time);
    /** @brief Index of the selected key, -1 for none. */
    int selectedKey() const { return m_selected; }
    void setSelectedInterpolation(Interpolation interpolation);

signals:
    void curveEdited(const Curve& curve);
    void keySelected(int index);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    QPointF toWidget(double time, double value) const;
    std::pair<double, double> fromWidget(QPointF p) const;
    void fitValues();
    int keyAt(QPointF p) const;

    Curve m_curve;
    double m_t0 = 0, m_t1 = 4;
    double m_v0 = 0, m_v1 = 1;
    double m_time = 0;
    int m_selected = -1;
    bool m_dragging = false;
};

}  // namespace gratin::workbench
