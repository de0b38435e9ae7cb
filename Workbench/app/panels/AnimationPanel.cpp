#include "panels/AnimationPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include "document/Document.h"
#include "gratin/engine/core/Error.h"
#include "panels/CurveEditor.h"

namespace gratin::workbench {

AnimationPanel::AnimationPanel(Document& doc, QWidget* parent)
    : QWidget(parent),
      m_doc(doc),
      m_play(new QToolButton),
      m_loop(new QCheckBox(tr("Loop"))),
      m_first(new QSpinBox),
      m_last(new QSpinBox),
      m_fps(new QDoubleSpinBox),
      m_slider(new QSlider(Qt::Horizontal)),
      m_frame(new QSpinBox),
      m_parameter(new QComboBox),
      m_interpolation(new QComboBox),
      m_curve(new CurveEditor),
      m_curvesButton(new QToolButton),
      m_curveArea(new QWidget) {
    m_play->setText(tr("Play"));
    m_play->setCheckable(true);
    m_play->setObjectName("play");
    m_loop->setChecked(true);
    for (QSpinBox* s : {m_first, m_last, m_frame}) s->setRange(-100000, 100000);
    m_first->setPrefix(tr("from "));
    m_last->setPrefix(tr("to "));
    m_fps->setRange(0.1, 240);
    m_fps->setSuffix(tr(" fps"));
    m_slider->setObjectName("frameSlider");
    m_interpolation->addItems({tr("Step"), tr("Linear"), tr("Hermite"), tr("Bézier")});
    m_interpolation->setToolTip(tr("Interpolation from the selected key to the next"));
    m_parameter->setToolTip(tr("Parameter component whose curve is shown"));
    m_curvesButton->setText(tr("Curves"));
    m_curvesButton->setObjectName("curves");
    m_curvesButton->setCheckable(true);
    m_curvesButton->setToolTip(tr("Show the keyframe curves of the selected node's parameters"));
    auto* timeline = new QHBoxLayout;
    timeline->addWidget(m_play);
    timeline->addWidget(m_loop);
    timeline->addWidget(m_slider, 1);
    timeline->addWidget(m_frame);
    timeline->addWidget(m_first);
    timeline->addWidget(m_last);
    timeline->addWidget(m_fps);
    timeline->addWidget(m_curvesButton);
    auto* curveBar = new QHBoxLayout;
    curveBar->addWidget(new QLabel(tr("Curve of")));
    curveBar->addWidget(m_parameter, 1);
    curveBar->addWidget(new QLabel(tr("selected key")));
    curveBar->addWidget(m_interpolation);
    auto* curves = new QVBoxLayout(m_curveArea);
    curves->setContentsMargins(0, 0, 0, 0);
    curves->addLayout(curveBar);
    curves->addWidget(m_curve, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(timeline);
    layout->addWidget(m_curveArea, 1);
    m_curveArea->hide();
    setMaximumHeight(sizeHint().height());
    connect(m_curvesButton, &QToolButton::clicked, this, [this](bool shown) {
        m_curvesAutoShown = false;
        m_curvesClosed = !shown;
        setCurvesShown(shown);
    });

    connect(m_play, &QToolButton::toggled, this, &AnimationPanel::setPlaying);
    connect(&m_playTimer, &QTimer::timeout, this, &AnimationPanel::step);
    connect(m_slider, &QSlider::valueChanged, this, [this](int f) {
        if (!m_updating) m_doc.setFrame(f);
    });
    connect(m_frame, &QSpinBox::valueChanged, this, [this](int f) {
        if (!m_updating) m_doc.setFrame(f);
    });
    const auto timelineEdited = [this] {
        if (m_updating) return;
        try {
            m_doc.setTimeline({m_first->value(), m_last->value(), m_fps->value()});
        } catch (const Error&) {
            showTimeline();  // an empty range: back to what the pipeline has
        }
    };
    connect(m_first, &QSpinBox::editingFinished, this, timelineEdited);
    connect(m_last, &QSpinBox::editingFinished, this, timelineEdited);
    connect(m_fps, &QDoubleSpinBox::editingFinished, this, timelineEdited);
    connect(&doc, &Document::frameChanged, this, [this] {
        showTimeline();
        showCurve();
    });
    connect(&doc, &Document::structureChanged, this, [this] {
        showTimeline();
        fillParameters();
    });
    connect(&doc, &Document::nodeChanged, this, [this](const QString& name) {
        if (name == m_node) fillParameters();
    });
    connect(m_parameter, &QComboBox::currentIndexChanged, this, &AnimationPanel::showCurve);
    connect(m_curve, &CurveEditor::curveEdited, this, [this](const Curve& curve) {
        const QStringList target = m_parameter->currentData().toStringList();
        if (target.size() != 2) return;
        try {
            m_doc.setCurve(m_node, target[0], target[1].toInt(), curve);
        } catch (const Error&) {
            showCurve();  // the parameter went away: show what there is
        }
    });
    connect(m_curve, &CurveEditor::keySelected, this, [this](int key) {
        m_interpolation->setEnabled(key >= 0);
        if (key >= 0)
            m_interpolation->setCurrentIndex(
                int(m_curve->curve().keys()[std::size_t(key)].interpolation));
    });
    connect(m_interpolation, &QComboBox::activated, this,
            [this](int i) { m_curve->setSelectedInterpolation(Interpolation(i)); });
    m_interpolation->setEnabled(false);
    showTimeline();
    fillParameters();
}

bool AnimationPanel::curvesShown() const {
    return m_curvesButton->isChecked();
}

void AnimationPanel::setCurvesShown(bool shown) {
    m_curvesButton->setChecked(shown);
    if (m_curveArea->isHidden() != shown) return;  // so already
    m_curveArea->setHidden(!shown);
    // Collapsed, the panel is one row: its dock cannot be dragged taller than that.
    setMaximumHeight(shown ? QWIDGETSIZE_MAX : sizeHint().height());
    emit curvesShownChanged(shown);
}

void AnimationPanel::setNode(const QString& path) {
    if (path != m_node) m_curvesClosed = false;
    m_node = path;
    fillParameters();
}

void AnimationPanel::setPlaying(bool play) {
    if (play)
        m_playTimer.start(int(1000.0 / m_doc.graph().timeline().fps));
    else
        m_playTimer.stop();
    m_play->setChecked(play);
    m_play->setText(play ? tr("Pause") : tr("Play"));
}

void AnimationPanel::step() {
    const Timeline& t = m_doc.graph().timeline();
    int next = m_doc.graph().frame() + 1;
    if (next > t.lastFrame) {
        if (!m_loop->isChecked()) {
            setPlaying(false);
            return;
        }
        next = t.firstFrame;
    }
    m_doc.setFrame(next);
}

void AnimationPanel::showTimeline() {
    m_updating = true;
    const Timeline& t = m_doc.graph().timeline();
    m_first->setValue(t.firstFrame);
    m_last->setValue(t.lastFrame);
    m_fps->setValue(t.fps);
    m_slider->setRange(t.firstFrame, t.lastFrame);
    m_slider->setValue(m_doc.graph().frame());
    m_frame->setValue(m_doc.graph().frame());
    m_curve->setTimeRange(t.firstFrame / t.fps, t.lastFrame / t.fps);
    m_curve->setCurrentTime(m_doc.graph().time());
    if (isPlaying()) m_playTimer.setInterval(int(1000.0 / t.fps));
    m_updating = false;
}

void AnimationPanel::fillParameters() {
    const QStringList current = m_parameter->currentData().toStringList();
    const bool blocked = m_parameter->blockSignals(true);
    m_parameter->clear();
    bool animated = false;
    if (Node* n = m_doc.node(m_node)) {
        static const char* kComponents = "xyzw";
        for (const Parameter& p : n->parameters())
            for (int c = 0; c < p.size(); ++c) {
                QString label = QString::fromStdString(p.label());
                if (p.size() > 1)
                    label +=
                        p.size() <= 4 ? QString(".%1").arg(kComponents[c]) : QString("[%1]").arg(c);
                if (p.curve(c)) {
                    label += QString::fromUtf8(" ◆");
                    animated = true;
                }
                m_parameter->addItem(
                    label, QStringList{QString::fromStdString(p.name()), QString::number(c)});
            }
    }
    const int index = m_parameter->findData(current);
    m_parameter->setCurrentIndex(index >= 0 ? index : 0);
    m_parameter->blockSignals(blocked);
    showCurve();
    // The curves open by themselves for an animated node, and close again after it.
    if (animated && !curvesShown() && !m_curvesClosed) {
        m_curvesAutoShown = true;
        setCurvesShown(true);
    } else if (!animated && m_curvesAutoShown) {
        m_curvesAutoShown = false;
        setCurvesShown(false);
    }
}

void AnimationPanel::showCurve() {
    const QStringList target = m_parameter->currentData().toStringList();
    Node* n = m_doc.node(m_node);
    const Parameter* p =
        n && target.size() == 2 ? n->parameters().find(target[0].toStdString()) : nullptr;
    m_curve->setEnabled(p != nullptr);
    const Curve* curve = p ? p->curve(target[1].toInt()) : nullptr;
    m_curve->setCurve(curve ? *curve : Curve{});
    m_curve->setCurrentTime(m_doc.graph().time());
}

}  // namespace gratin::workbench
