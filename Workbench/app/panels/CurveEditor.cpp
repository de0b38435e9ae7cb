#include "panels/CurveEditor.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>

namespace gratin::workbench {

namespace {
constexpr double kMargin = 12.0;
}

CurveEditor::CurveEditor(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(120);
    setFocusPolicy(Qt::StrongFocus);
}

void CurveEditor::setCurve(const Curve& curve) {
    m_curve = curve;
    if (m_selected >= int(m_curve.keys().size())) m_selected = -1;
    if (!m_dragging) fitValues();
    update();
}

void CurveEditor::setTimeRange(double first, double last) {
    m_t0 = first;
    m_t1 = last > first ? last : first + 1.0;
    update();
}

void CurveEditor::setCurrentTime(double time) {
    m_time = time;
    update();
}

void CurveEditor::fitValues() {
    double lo = 0, hi = 1;
    if (!m_curve.empty()) {
        lo = hi = m_curve.keys().front().value;
        for (int i = 0; i <= 100; ++i) {
            const double v = m_curve.evaluate(m_t0 + (m_t1 - m_t0) * i / 100.0);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    const double pad = std::max(1e-3, (hi - lo) * 0.15);
    m_v0 = lo - pad;
    m_v1 = hi + pad;
}

QPointF CurveEditor::toWidget(double t, double v) const {
    const double w = width() - 2 * kMargin, h = height() - 2 * kMargin;
    return {kMargin + (t - m_t0) / (m_t1 - m_t0) * w,
            kMargin + (1.0 - (v - m_v0) / (m_v1 - m_v0)) * h};
}

std::pair<double, double> CurveEditor::fromWidget(QPointF p) const {
    const double w = width() - 2 * kMargin, h = height() - 2 * kMargin;
    return {m_t0 + (p.x() - kMargin) / w * (m_t1 - m_t0),
            m_v0 + (1.0 - (p.y() - kMargin) / h) * (m_v1 - m_v0)};
}

int CurveEditor::keyAt(QPointF p) const {
    const auto& keys = m_curve.keys();
    for (int i = 0; i < int(keys.size()); ++i)
        if (QLineF(toWidget(keys[std::size_t(i)].time, keys[std::size_t(i)].value), p).length() < 7)
            return i;
    return -1;
}

void CurveEditor::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), QColor(36, 38, 42));
    painter.setPen(QColor(70, 72, 78));
    const QPointF zero = toWidget(m_t0, 0.0);
    painter.drawLine(QPointF(kMargin, zero.y()), QPointF(width() - kMargin, zero.y()));
    painter.setPen(QColor(160, 160, 170));
    painter.drawText(4, 12, QString::number(m_v1, 'g', 4));
    painter.drawText(4, height() - 3, QString::number(m_v0, 'g', 4));
    if (m_curve.empty()) {
        painter.drawText(rect(), Qt::AlignCenter, tr("No keyframes: double-click to add one"));
    } else {
        QPainterPath path;
        const int samples = std::max(2, width() / 2);
        for (int i = 0; i <= samples; ++i) {
            const double t = m_t0 + (m_t1 - m_t0) * i / samples;
            const QPointF p = toWidget(t, m_curve.evaluate(t));
            if (i == 0)
                path.moveTo(p);
            else
                path.lineTo(p);
        }
        painter.setPen(QPen(QColor(120, 200, 250), 1.5));
        painter.drawPath(path);
        const auto& keys = m_curve.keys();
        for (int i = 0; i < int(keys.size()); ++i) {
            const QPointF p = toWidget(keys[std::size_t(i)].time, keys[std::size_t(i)].value);
            painter.setPen(Qt::black);
            painter.setBrush(i == m_selected ? QColor(255, 210, 90) : QColor(230, 230, 230));
            painter.drawRect(QRectF(p - QPointF(4, 4), QSizeF(8, 8)));
        }
    }
    painter.setPen(QPen(QColor(240, 90, 80), 1.0));
    const double x = toWidget(m_time, 0).x();
    painter.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void CurveEditor::mousePressEvent(QMouseEvent* event) {
    m_selected = keyAt(event->position());
    m_dragging = m_selected >= 0;
    emit keySelected(m_selected);
    update();
}

void CurveEditor::mouseMoveEvent(QMouseEvent* event) {
    if (!m_dragging || m_selected < 0) return;
    auto [t, v] = fromWidget(event->position());
    Keyframe key = m_curve.keys()[std::size_t(m_selected)];
    const double oldTime = key.time;
    key.time = t;
    key.value = v;
    Curve moved = m_curve;
    moved.removeKey(oldTime);
    moved.setKey(key);
    // The key keeps its identity while it passes others in time.
    const auto& keys = moved.keys();
    for (int i = 0; i < int(keys.size()); ++i)
        if (keys[std::size_t(i)].time == t) m_selected = i;
    m_curve = moved;
    update();
    emit curveEdited(m_curve);
}

void CurveEditor::mouseReleaseEvent(QMouseEvent*) {
    m_dragging = false;
    fitValues();
    update();
}

void CurveEditor::mouseDoubleClickEvent(QMouseEvent* event) {
    auto [t, v] = fromWidget(event->position());
    Keyframe key;
    key.time = t;
    key.value = m_curve.empty() ? v : m_curve.evaluate(t);
    m_curve.setKey(key);
    fitValues();
    update();
    emit curveEdited(m_curve);
}

void CurveEditor::keyPressEvent(QKeyEvent* event) {
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && m_selected >= 0) {
        m_curve.removeKey(m_curve.keys()[std::size_t(m_selected)].time);
        m_selected = -1;
        update();
        emit curveEdited(m_curve);
        return;
    }
    QWidget::keyPressEvent(event);
}

void CurveEditor::setSelectedInterpolation(Interpolation interpolation) {
    if (m_selected < 0) return;
    Keyframe key = m_curve.keys()[std::size_t(m_selected)];
    key.interpolation = interpolation;
    m_curve.setKey(key);
    update();
    emit curveEdited(m_curve);
}

}  // namespace gratin::workbench
