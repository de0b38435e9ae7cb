#pragma once

#include <QTimer>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSlider;
class QSpinBox;
class QToolButton;

namespace gratin::workbench {

class CurveEditor;
class Document;

/** @brief The animation panel: timeline (play, pause, loop, frame range and rate) and the curve
 *         editor of the selected node's parameters. The curves take room only when needed: shown
 *         while the selected node has animated parameters, or when the user asks (Curves). */
class AnimationPanel : public QWidget {
    Q_OBJECT

public:
    explicit AnimationPanel(Document& doc, QWidget* parent = nullptr);
    void setNode(const QString& path);
    bool isPlaying() const { return m_playTimer.isActive(); }
    void setPlaying(bool play);
    CurveEditor* curveEditor() const { return m_curve; }
    QSlider* frameSlider() const { return m_slider; }
    bool curvesShown() const;
    /** @brief Shows or hides the curve editor (the Curves button). */
    void setCurvesShown(bool shown);

signals:
    void curvesShownChanged(bool shown);

private:
    void showTimeline();
    void fillParameters();
    void showCurve();
    void step();

    Document& m_doc;
    QString m_node;
    QToolButton* m_play;
    QCheckBox* m_loop;
    QSpinBox* m_first;
    QSpinBox* m_last;
    QDoubleSpinBox* m_fps;
    QSlider* m_slider;
    QSpinBox* m_frame;
    QComboBox* m_parameter;
    QComboBox* m_interpolation;
    CurveEditor* m_curve;
    QToolButton* m_curvesButton;
    QWidget* m_curveArea;
    QTimer m_playTimer;
    bool m_updating = false;
    bool m_curvesAutoShown = false;  ///< shown for a node's animation, not by the user
    bool m_curvesClosed = false;     ///< the user closed them for the selected node
};

}  // namespace gratin::workbench
