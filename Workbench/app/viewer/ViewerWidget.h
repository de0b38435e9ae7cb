#pragma once

#include <epoxy/gl.h>  // before Qt's GL headers

#include <QOpenGLWidget>
#include <QPointF>
#include <functional>
#include <optional>

#include "gratin/engine/core/Camera.h"
#include "viewer/ViewSettings.h"

namespace gratin::nodes {
class VolumeNode;
}

namespace gratin::workbench {

class Document;

/** @brief An output of a node: what a view shows. */
struct OutputRef {
    QString node;  ///< path of the node
    int port = 0;
    bool operator==(const OutputRef&) const = default;
    bool isNull() const { return node.isEmpty(); }
};

/** @brief The texel under the probe: exact float value and what the viewer shows for it. */
struct ProbeSample {
    OutputRef source;  ///< the output read: B right of an A/B wipe's line
    int x = 0, y = 0;  ///< texel of the shown level, (0, 0) at the bottom left (GL convention)
    int level = 0;
    Rgba value{};    ///< as stored in the texture
    Rgba display{};  ///< after the view settings, in [0, 1]
    /** A volume node's voxel at the first visible sample under the texel ("" for others). */
    QString volume;
};

/**
 * @brief Shows one output of one node, drawn from the engine texture in this widget's context
 *        (same share group, no readback). Images: drag to pan, wheel to zoom at the cursor, F to
 *        fit, 1 for 1:1. Object and grid nodes: drag orbits their camera, right drag pans, wheel
 *        zooms, F frames the mesh — the camera belongs to the node and is saved with it. A right
 *        click without a drag opens the view's menu. Hovering probes a texel
 *        (one 16-byte read of that texel). With a second output set, an A/B wipe shows it right
 *        of the wipe line.
 */
class ViewerWidget : public QOpenGLWidget {
    Q_OBJECT

public:
    ViewerWidget(Document& doc, QWidget* parent = nullptr);

    const OutputRef& source() const { return m_source; }
    void setSource(const OutputRef& source);
    /** @brief Second output of an A/B wipe; null for none. */
    void setWipeSource(const OutputRef& source);
    /** @brief Position of the wipe line, 0 (left) to 1 (right). */
    void setWipePosition(double position);

    const ViewSettings& settings() const { return m_settings; }
    void setSettings(const ViewSettings& settings);

    /** @name Pan and zoom, in level-0 texels; views of a comparison share them. */
    QPointF centre() const { return m_centre; }
    double zoom() const { return m_zoom; }
    /** @brief Shows @p centre at @p zoom; the view stops following the widget's size. */
    void setView(QPointF centre, double zoom);
    /** @brief Shows the whole output, and keeps doing so as the widget or output resizes. */
    void fit();
    void oneToOne();
    /** @brief F, the Fit button and the menu's first item: a mesh node's camera frames its mesh
     *         (undoably, with the linked views); an image is fitted. */
    void fitView();
    /** @brief The view's menu (a right click that does not drag): Frame all for a mesh node,
     *         Fit and 1:1 for an image. */
    void showViewMenu(QPoint at);

    /** @brief Probes level-0 texel coordinates @p texel (views of a comparison share it). */
    void probeAt(QPointF texel);
    void clearProbe();
    const std::optional<ProbeSample>& probe() const { return m_probe; }

    /** @brief Mesh nodes whose cameras follow this view's (the other views of a comparison). */
    void setCameraLinks(std::function<QStringList()> links) { m_cameraLinks = std::move(links); }

    /** @brief Texture size of the source, empty when it has no texture. */
    QSize sourceSize();

signals:
    void viewChanged(QPointF centre, double zoom);
    /** The probe moved to @p texel (level-0 texel coordinates). */
    void probeMoved(QPointF texel);
    /** The mouse left the view: linked views clear their probe too. */
    void probeLeft();
    void probed(const std::optional<ProbeSample>& sample);

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    /** Level-0 texel under a widget position. */
    QPointF texelAt(QPointF widgetPosition) const;
    /** The output shown at the probe: the wipe's second one right of its line. */
    const OutputRef& probedSource() const;
    void applyView(QPointF centre, double zoom);
    void updateProbe();
    /** What the probe says of a volume node under level-0 texel @p texel of its @p size output. */
    QString describeFirstHit(const nodes::VolumeNode& volume, QPointF texel, Size size);
    bool showsCamera();
    /** Changes the shown mesh node's camera, and the linked views'; @p step names an undo
     *  step of its own ("Frame all"), else the change merges with the drag it belongs to. */
    void changeCamera(const std::function<void(Camera&)>& change, const QString& step = {});

    Document& m_doc;
    OutputRef m_source, m_wipeSource;
    double m_wipe = 0.5;
    ViewSettings m_settings;
    QPointF m_centre{0, 0};
    double m_zoom = 1.0;
    bool m_fitted = true;  // follows the widget's size until the user pans or zooms
    std::optional<QPointF> m_probeTexel;
    std::optional<ProbeSample> m_probe;
    QPointF m_lastMouse;
    QPointF m_pressPosition;  // a right click that moved less than a few pixels opens the menu
    Qt::MouseButton m_dragButton = Qt::NoButton;
    std::function<QStringList()> m_cameraLinks;
};

}  // namespace gratin::workbench
