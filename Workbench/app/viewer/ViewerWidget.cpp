#include "viewer/ViewerWidget.h"

#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <cmath>

#include "document/Document.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/nodes/VolumeNode.h"
#include "gratin/nodes/VolumeProbe.h"

namespace gratin::workbench {

ViewerWidget::ViewerWidget(Document& doc, QWidget* parent) : QOpenGLWidget(parent), m_doc(doc) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(160, 120);
    // A new frame, or the first copy of a newly viewed output: fitted, probed and drawn anew.
    connect(&doc, &Document::frameReady, this, [this] {
        if (m_fitted) fit();
        updateProbe();
        update();
    });
    connect(&doc, &Document::structureChanged, this, [this] { update(); });
}

void ViewerWidget::setSource(const OutputRef& source) {
    if (source == m_source) return;
    m_source = source;
    if (m_fitted) fit();
    updateProbe();
    update();
}

void ViewerWidget::setWipeSource(const OutputRef& source) {
    m_wipeSource = source;
    updateProbe();
    update();
}

void ViewerWidget::setWipePosition(double position) {
    m_wipe = std::clamp(position, 0.0, 1.0);
    updateProbe();  // the probe may be on the other side of the line now
    update();
}

void ViewerWidget::setSettings(const ViewSettings& settings) {
    m_settings = settings;
    updateProbe();
    update();
}

QSize ViewerWidget::sourceSize() {
    const gl::Texture2D* t = m_doc.texture(m_source.node, m_source.port);
    return t ? QSize(t->width(), t->height()) : QSize();
}

void ViewerWidget::setView(QPointF centre, double zoom) {
    m_fitted = false;
    applyView(centre, zoom);
}

void ViewerWidget::applyView(QPointF centre, double zoom) {
    if (centre == m_centre && zoom == m_zoom) return;
    m_centre = centre;
    m_zoom = std::clamp(zoom, 1e-3, 1e3);
    update();
    emit viewChanged(m_centre, m_zoom);
}

void ViewerWidget::fit() {
    const QSize size = sourceSize();
    if (size.isEmpty()) return;
    m_fitted = true;
    applyView(QPointF(size.width() / 2.0, size.height() / 2.0),
              TextureDrawer::fitZoom(size, this->size()));
}

void ViewerWidget::oneToOne() {
    setView(m_centre, 1.0);
}

QPointF ViewerWidget::texelAt(QPointF p) const {
    // Widget y goes down, texel y goes up (bottom-left origin, as in GL).
    const QPointF fromCentre(p.x() - width() / 2.0, height() / 2.0 - p.y());
    return m_centre + fromCentre / m_zoom;
}

void ViewerWidget::probeAt(QPointF texel) {
    m_probeTexel = texel;
    updateProbe();
    update();
}

QString ViewerWidget::describeFirstHit(const nodes::VolumeNode& volume, QPointF texel, Size size) {
    const glm::vec2 texcoord((float(std::floor(texel.x())) + 0.5f) / float(size.width),
                             (float(std::floor(texel.y())) + 0.5f) / float(size.height));
    const auto hit =
        nodes::firstVisibleSample(volume, texcoord, size, nodes::transferOpacity(volume));
    if (!hit) return tr("volume: nothing visible under the cursor");
    QStringList values;
    for (int c = 0; c < hit->components; ++c)
        values << QString::number(double(hit->values[c]), 'g', 7);
    return tr("volume: first visible voxel (%1, %2, %3) = %4 at (%5, %6, %7)")
        .arg(hit->voxel.x)
        .arg(hit->voxel.y)
        .arg(hit->voxel.z)
        .arg(values.join(' '))
        .arg(double(hit->world.x), 0, 'g', 5)
        .arg(double(hit->world.y), 0, 'g', 5)
        .arg(double(hit->world.z), 0, 'g', 5);
}

const OutputRef& ViewerWidget::probedSource() const {
    if (m_wipeSource.isNull() || !m_probeTexel) return m_source;
    const double x = width() / 2.0 + (m_probeTexel->x() - m_centre.x()) * m_zoom;
    return x >= m_wipe * width() ? m_wipeSource : m_source;
}

void ViewerWidget::updateProbe() {
    std::optional<ProbeSample> sample;
    const gl::Texture2D* a = m_doc.texture(m_source.node, m_source.port);
    const OutputRef& shown = probedSource();
    const gl::Texture2D* t = m_doc.texture(shown.node, shown.port);
    if (a && t && m_probeTexel) {
        const int level = std::clamp(m_settings.level, 0, t->levels() - 1);
        const int w = std::max(1, t->width() >> level), h = std::max(1, t->height() >> level);
        // The texel the shader shows there: both outputs of a wipe at A's texture coordinates,
        // level coordinates scaled from level 0's, as textureDisplay.glsl does (not halved:
        // odd sizes round down at each level).
        const double u = m_probeTexel->x() / a->width(), v = m_probeTexel->y() / a->height();
        const int x = int(std::floor(u * w));
        const int y = int(std::floor(v * h));
        if (u >= 0 && v >= 0 && x < w && y < h) {
            m_doc.gpu().makeCurrent();  // the engine's context: it made the texture
            ProbeSample s;
            s.source = shown;
            s.x = x;
            s.y = y;
            s.level = level;
            s.value = gl::readbackTexel(*t, x, y, level);
            s.display = toneMap(s.value, m_settings);
            if (auto* volume = dynamic_cast<const nodes::VolumeNode*>(m_doc.node(shown.node)))
                s.volume = describeFirstHit(*volume, {u * t->width(), v * t->height()}, t->size());
            sample = s;
        }
    }
    m_probe = sample;
    emit probed(m_probe);
}

void ViewerWidget::initializeGL() {}

void ViewerWidget::resizeGL(int, int) {
    if (m_fitted) fit();
}

void ViewerWidget::paintGL() {
    // Let go once drawn: compositing the widget needs no engine.
    const EngineThread::Borrow engine(m_doc.gpu().engine());
    glClearColor(0.16f, 0.16f, 0.17f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    const gl::Texture2D* a = m_doc.texture(m_source.node, m_source.port);
    const gl::Texture2D* b =
        m_wipeSource.isNull() ? nullptr : m_doc.texture(m_wipeSource.node, m_wipeSource.port);
    const double ratio = devicePixelRatioF();
    if (a) {
        const QRect viewport(0, 0, int(width() * ratio), int(height() * ratio));
        m_doc.gpu().drawTexture(*a, {viewport, m_centre, m_zoom * ratio}, m_settings, b,
                                float(m_wipe * width() * ratio));
    }
    QPainter painter(this);
    painter.setPen(QColor(230, 230, 230));
    if (!a) {
        painter.drawText(rect(), Qt::AlignCenter,
                         m_source.isNull() ? tr("Select a node to view its output")
                                           : tr("%1 has no output yet").arg(m_source.node));
        return;
    }
    if (m_doc.drewNothing(m_source.node))
        painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                         tr("Nothing drawn: is the camera outside the mesh's bounds, or looking "
                            "away from it? F frames the mesh."));
    // A newer frame is on its way: this is the last complete one.
    if (m_doc.evaluationPending()) {
        painter.setPen(QColor(255, 220, 120));
        painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignRight | Qt::AlignBottom,
                         tr("updating\u2026"));
        painter.setPen(QColor(230, 230, 230));
    }
    if (b) {
        const int x = int(m_wipe * width());
        painter.setPen(QPen(QColor(255, 220, 120), 1.5));
        painter.drawLine(x, 0, x, height());
        painter.drawText(QRect(6, 6, x - 12, 20), Qt::AlignLeft, m_source.node);
        painter.drawText(QRect(x + 6, 6, width() - x - 12, 20), Qt::AlignLeft, m_wipeSource.node);
    }
    const gl::Texture2D* probed =
        m_probe ? m_doc.texture(m_probe->source.node, m_probe->source.port) : nullptr;
    if (m_probe && probed) {
        // A rectangle around the probed texel (level texels span several of A's level 0).
        const double sx = double(a->width()) / std::max(1, probed->width() >> m_probe->level);
        const double sy = double(a->height()) / std::max(1, probed->height() >> m_probe->level);
        const QPointF texel((m_probe->x + 0.5) * sx, (m_probe->y + 0.5) * sy);
        const QPointF at = (texel - m_centre) * m_zoom;
        const QPointF widget(width() / 2.0 + at.x(), height() / 2.0 - at.y());
        const QPointF half(std::max(4.0, m_zoom * sx / 2.0), std::max(4.0, m_zoom * sy / 2.0));
        painter.setPen(QPen(QColor(255, 255, 255), 1.0));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(QRectF(widget - half, widget + half));
    }
}

bool ViewerWidget::showsCamera() {
    return dynamic_cast<GenericCameraNode*>(m_doc.node(m_source.node)) != nullptr;
}

void ViewerWidget::changeCamera(const std::function<void(Camera&)>& change, const QString& step) {
    auto* mesh = dynamic_cast<GenericCameraNode*>(m_doc.node(m_source.node));
    if (!mesh) return;
    Camera camera = mesh->camera();
    change(camera);
    m_doc.setCamera(m_source.node, camera, m_cameraLinks ? m_cameraLinks() : QStringList(), step);
}

void ViewerWidget::fitView() {
    auto* mesh = dynamic_cast<GenericCameraNode*>(m_doc.node(m_source.node));
    if (!mesh) {
        fit();
        return;
    }
    if (const auto box = mesh->sceneBounds())
        changeCamera([&](Camera& c) { c.fit(box->first, box->second); }, tr("Frame %1"));
}

void ViewerWidget::showViewMenu(QPoint at) {
    auto* menu = new QMenu(this);
    menu->setObjectName("viewMenu");
    menu->setAttribute(Qt::WA_DeleteOnClose);
    auto add = [&](const QString& text, const QKeySequence& key, const char* name, auto slot) {
        QAction* action = menu->addAction(text);
        action->setShortcut(key);  // shown in the menu; the keys themselves are keyPressEvent's
        action->setObjectName(name);
        connect(action, &QAction::triggered, this, slot);
        return action;
    };
    if (showsCamera()) {
        auto* mesh = dynamic_cast<GenericCameraNode*>(m_doc.node(m_source.node));
        add(tr("Frame all"), QKeySequence(Qt::Key_F), "frameAll", &ViewerWidget::fitView)
            ->setEnabled(mesh->sceneBounds().has_value());
    } else {
        add(tr("Fit"), QKeySequence(Qt::Key_F), "fit", &ViewerWidget::fit);
        add(tr("1:1"), QKeySequence(Qt::Key_1), "oneToOne", &ViewerWidget::oneToOne);
    }
    menu->popup(mapToGlobal(at));
}

void ViewerWidget::mousePressEvent(QMouseEvent* event) {
    m_lastMouse = event->position();
    m_pressPosition = event->position();
    m_dragButton = event->button();
}

void ViewerWidget::mouseMoveEvent(QMouseEvent* event) {
    const QPointF d = event->position() - m_lastMouse;
    m_lastMouse = event->position();
    if (m_dragButton != Qt::NoButton && showsCamera()) {
        if (m_dragButton == Qt::LeftButton)
            changeCamera([&](Camera& c) { c.orbit(float(-d.x() * 0.01), float(d.y() * 0.01)); });
        else
            changeCamera(
                [&](Camera& c) { c.pan(float(-d.x() / height()), float(d.y() / height())); });
    } else if (m_dragButton == Qt::LeftButton || m_dragButton == Qt::MiddleButton) {
        setView(m_centre - QPointF(d.x(), -d.y()) / m_zoom, m_zoom);
    }
    m_probeTexel = texelAt(event->position());
    updateProbe();
    update();
    emit probeMoved(*m_probeTexel);
}

void ViewerWidget::mouseReleaseEvent(QMouseEvent* event) {
    const bool click = (event->position() - m_pressPosition).manhattanLength() < 4.0;
    if (event->button() == Qt::RightButton && m_dragButton == Qt::RightButton && click)
        showViewMenu(event->position().toPoint());
    m_dragButton = Qt::NoButton;
}

void ViewerWidget::wheelEvent(QWheelEvent* event) {
    const double factor = std::pow(1.0015, event->angleDelta().y());
    if (showsCamera()) {
        changeCamera([&](Camera& c) { c.zoom(float(1.0 / factor)); });
        return;
    }
    // Zoom about the texel under the cursor: it stays where it is.
    const QPointF anchor = texelAt(event->position());
    const double zoom = std::clamp(m_zoom * factor, 1e-3, 1e3);
    setView(anchor + (m_centre - anchor) * (m_zoom / zoom), zoom);
}

void ViewerWidget::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_F)
        fitView();
    else if (event->key() == Qt::Key_1)
        oneToOne();
    else
        QOpenGLWidget::keyPressEvent(event);
}

void ViewerWidget::clearProbe() {
    if (!m_probeTexel) return;
    m_probeTexel.reset();
    updateProbe();
    update();
}

void ViewerWidget::leaveEvent(QEvent*) {
    clearProbe();
    emit probeLeft();
}

}  // namespace gratin::workbench
