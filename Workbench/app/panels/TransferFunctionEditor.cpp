#include "panels/TransferFunctionEditor.h"

#include <QColorDialog>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPointer>
#include <algorithm>
#include <cmath>

#include "document/Document.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/nodes/TransferFunctionNode.h"
#include "gratin/nodes/VolumeNode.h"

namespace gratin::workbench {
namespace {

constexpr double kHandleRadius = 5.0;

/** A linear colour as the screen shows it (sRGB). */
QColor shown(const glm::vec4& c) {
    return QColor::fromRgbF(linearToSrgb(std::clamp(c.r, 0.f, 1.f)),
                            linearToSrgb(std::clamp(c.g, 0.f, 1.f)),
                            linearToSrgb(std::clamp(c.b, 0.f, 1.f)));
}

}  // namespace

TransferFunctionEditor::TransferFunctionEditor(Document& doc, QString node, QWidget* parent)
    : QWidget(parent), m_doc(doc), m_node(std::move(node)) {
    setObjectName("transferFunctionEditor");
    setMouseTracking(false);
    reload();
    // The histogram appears once the volume node has read its file.
    connect(&m_doc, &Document::evaluated, this, [this] {
        if (m_dragged < 0) reload();
    });
}

void TransferFunctionEditor::reload() {
    auto* ramp = dynamic_cast<nodes::TransferFunctionNode*>(m_doc.node(m_node));
    if (!ramp) return;
    m_points = ramp->points();
    // The histogram is the volume node's, counted once per volume it reads.
    m_histogram.clear();
    if (Graph* graph = ramp->graph())
        for (const Endpoint& target : graph->targets(ramp->id(), 0))
            if (auto* volume = dynamic_cast<const nodes::VolumeNode*>(&graph->node(target.node)))
                if (volume->volumeData()) {
                    m_histogram = volume->histogram();
                    break;
                }
    update();
}

QRectF TransferFunctionEditor::curveArea() const {
    return QRectF(kHandleRadius + 1, kHandleRadius + 1, width() - 2 * (kHandleRadius + 1),
                  height() - 22 - 2 * (kHandleRadius + 1));
}

QRectF TransferFunctionEditor::rampArea() const {
    const QRectF curve = curveArea();
    return QRectF(curve.left(), height() - 16, curve.width(), 12);
}

QPointF TransferFunctionEditor::handlePosition(int index) const {
    const QRectF a = curveArea();
    const nodes::TransferPoint& p = m_points[std::size_t(index)];
    return {a.left() + double(p.position) * a.width(), a.bottom() - double(p.color.a) * a.height()};
}

int TransferFunctionEditor::handleAt(QPointF p) const {
    for (int i = int(m_points.size()) - 1; i >= 0; --i)
        if (QLineF(p, handlePosition(i)).length() <= kHandleRadius + 2) return i;
    return -1;
}

void TransferFunctionEditor::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
    const QRectF area = curveArea();
    // The histogram, counts on a log scale (a CT's air would flatten the rest).
    if (!m_histogram.empty()) {
        const double top =
            std::log1p(double(*std::max_element(m_histogram.begin(), m_histogram.end())));
        const double bin = area.width() / double(m_histogram.size());
        for (std::size_t i = 0; i < m_histogram.size(); ++i) {
            const double h = top > 0 ? std::log1p(double(m_histogram[i])) / top * area.height() : 0;
            painter.fillRect(QRectF(area.left() + double(i) * bin, area.bottom() - h, bin + 0.5, h),
                             palette().midlight());
        }
    }
    // The colour ramp.
    const QRectF strip = rampArea();
    for (int x = 0; x < int(strip.width()); ++x) {
        const float v = float(x) / float(std::max(1.0, strip.width() - 1));
        painter.fillRect(QRectF(strip.left() + x, strip.top(), 1.5, strip.height()),
                         shown(nodes::evaluateTransfer(m_points, v)));
    }
    // The opacity curve and its handles.
    painter.setRenderHint(QPainter::Antialiasing);
    QPainterPath curve;
    for (int i = 0; i < int(m_points.size()); ++i)
        i == 0 ? curve.moveTo(handlePosition(i)) : curve.lineTo(handlePosition(i));
    painter.setPen(QPen(palette().text(), 1.5));
    painter.drawPath(curve);
    for (int i = 0; i < int(m_points.size()); ++i) {
        painter.setBrush(shown(m_points[std::size_t(i)].color));
        painter.setPen(QPen(i == m_dragged ? palette().highlight() : palette().text(), 1.5));
        painter.drawEllipse(handlePosition(i), kHandleRadius, kHandleRadius);
    }
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* event) {
    if (m_dragged >= 0) return;  // one gesture at a time: another button during a drag waits
    const int hit = handleAt(event->position());
    if (event->button() == Qt::RightButton && hit >= 0 && m_points.size() > 2) {
        m_points.erase(m_points.begin() + hit);
        commit();
    } else if (event->button() == Qt::LeftButton) {
        m_dragged = hit;
    }
    update();
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* event) {
    if (m_dragged < 0) return;
    const QRectF a = curveArea();
    nodes::TransferPoint& p = m_points[std::size_t(m_dragged)];
    // Positions stay in order: a handle moves between its neighbours.
    const float lo = m_dragged > 0 ? m_points[std::size_t(m_dragged - 1)].position : 0.f;
    const float hi =
        m_dragged + 1 < int(m_points.size()) ? m_points[std::size_t(m_dragged + 1)].position : 1.f;
    p.position = std::clamp(float((event->position().x() - a.left()) / a.width()), lo, hi);
    p.color.a = std::clamp(float((a.bottom() - event->position().y()) / a.height()), 0.f, 1.f);
    update();
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent* event) {
    if (m_dragged < 0 || event->button() != Qt::LeftButton) return;
    m_dragged = -1;
    commit();
}

void TransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* event) {
    const int hit = handleAt(event->position());
    if (hit >= 0) {
        const glm::vec4 c = m_points[std::size_t(hit)].color;
        // The dialog runs its own event loop, in which the panel may rebuild and delete us.
        const QPointer<TransferFunctionEditor> alive(this);
        const QColor chosen = QColorDialog::getColor(shown(c), this, tr("Colour of the point"));
        if (alive && chosen.isValid()) setPointColour(hit, chosen);
        return;
    }
    const QRectF a = curveArea();
    if (m_points.size() >= std::size_t(nodes::TransferFunctionNode::kMaxPoints)) return;
    const float position =
        std::clamp(float((event->position().x() - a.left()) / a.width()), 0.f, 1.f);
    nodes::TransferPoint added{position, nodes::evaluateTransfer(m_points, position)};
    added.color.a = std::clamp(float((a.bottom() - event->position().y()) / a.height()), 0.f, 1.f);
    const auto at =
        std::upper_bound(m_points.begin(), m_points.end(), position,
                         [](float x, const nodes::TransferPoint& p) { return x < p.position; });
    m_points.insert(at, added);
    commit();
}

void TransferFunctionEditor::setPointColour(int index, const QColor& colour) {
    glm::vec4& c = m_points.at(std::size_t(index)).color;
    // The dialog speaks sRGB; the ramp is linear.
    c = glm::vec4(srgbToLinear(float(colour.redF())), srgbToLinear(float(colour.greenF())),
                  srgbToLinear(float(colour.blueF())), c.a);
    commit();
}

void TransferFunctionEditor::commit() {
    auto* ramp = dynamic_cast<nodes::TransferFunctionNode*>(m_doc.node(m_node));
    if (!ramp) return;
    if (m_points == ramp->points()) return;  // a click that moved nothing is no edit
    try {
        m_doc.undoStack().beginMacro(tr("Edit the transfer function of %1").arg(m_node));
        m_doc.setSetting(m_node, "points",
                         QString::fromStdString(nodes::formatTransferPoints(m_points)));
        m_doc.setSetting(m_node, "preset", "custom");  // a preset's points, edited, are one's own
        m_doc.undoStack().endMacro();
    } catch (const Error& e) {
        m_doc.undoStack().endMacro();
        emit message(QString::fromUtf8(e.what()));
    }
    reload();
}

}  // namespace gratin::workbench
