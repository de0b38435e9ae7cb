#include "viewer/ViewerPanel.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "document/Document.h"
#include "viewer/ViewControls.h"

namespace gratin::workbench {

ViewerPanel::ViewerPanel(Document& doc, QWidget* parent)
    : QWidget(parent),
      m_doc(doc),
      m_selector(new SourceSelector(doc)),
      m_pin(new QCheckBox(tr("Pin"))),
      m_settings(new ViewSettingsBar),
      m_viewer(new ViewerWidget(doc)),
      m_colourBar(new ColourBar),
      m_probe(new QLabel),
      m_status(new QLabel) {
    m_pin->setToolTip(tr("Keep showing this output when the selection changes"));
    m_probe->setObjectName("probe");
    m_probe->setTextInteractionFlags(Qt::TextSelectableByMouse);
    keepProbeLayoutFixed(*m_probe);
    auto* fit = new QToolButton;
    fit->setText(tr("Fit"));
    fit->setObjectName("fitView");
    fit->setToolTip(tr("Fit the image in the view, or frame a mesh with its node's camera (F)"));
    auto* one = new QToolButton;
    one->setText(tr("1:1"));
    one->setToolTip(tr("One texel per screen pixel (1)"));
    auto* top = new QHBoxLayout;
    top->addWidget(m_selector, 1);
    top->addWidget(m_pin);
    top->addWidget(fit);
    top->addWidget(one);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(top);
    layout->addWidget(m_settings);
    layout->addWidget(m_viewer, 1);
    layout->addWidget(m_colourBar);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(m_probe, 1);
    bottom->addWidget(m_status);
    layout->addLayout(bottom);
    m_colourBar->hide();

    connect(m_selector, &SourceSelector::sourceChanged, m_viewer, &ViewerWidget::setSource);
    connect(fit, &QToolButton::clicked, m_viewer, &ViewerWidget::fitView);
    connect(one, &QToolButton::clicked, m_viewer, &ViewerWidget::oneToOne);
    connect(m_settings, &ViewSettingsBar::settingsChanged, this, [this](const ViewSettings& s) {
        m_viewer->setSettings(s);
        m_colourBar->setVisible(s.falseColour);
        m_colourBar->setRange(s.rangeMin, s.rangeMax);
    });
    connect(m_viewer, &ViewerWidget::probed, this,
            [this](const std::optional<ProbeSample>& s) { m_probe->setText(describeProbe(s)); });
    connect(&doc, &Document::evaluated, this, &ViewerPanel::updateStatus);
    // After a run: a DEM's range is known once it has been read.
    connect(&doc, &Document::evaluated, this, &ViewerPanel::adaptSettingsToData);
    connect(m_selector, &SourceSelector::sourceChanged, this, &ViewerPanel::adaptSettingsToData);
    connect(m_selector, &SourceSelector::sourceChanged, this, [this](const OutputRef& source) {
        if (source.isNull()) return;
        m_viewed.removeAll(source.node);
        m_viewed << source.node;
        if (m_viewed.size() > 16) m_viewed.removeFirst();
    });
    // Also between evaluations, so the rate falls to 0 when nothing runs.
    auto* status = new QTimer(this);
    connect(status, &QTimer::timeout, this, &ViewerPanel::updateStatus);
    status->start(1000);
    m_viewer->setSource(m_selector->source());
    m_probe->setText(describeProbe(std::nullopt));
}

void ViewerPanel::followSelection(const QString& node) {
    if (m_pin->isChecked() || node.isEmpty() || m_selector->source().node == node) return;
    if (Node* n = m_doc.node(node); n && n->outputCount() > 0) m_selector->setSource({node, 0});
}

ViewerState ViewerPanel::state() const {
    return {m_selector->source(), m_settings->settings()};
}

void ViewerPanel::restore(const std::optional<ViewerState>& state) {
    m_viewed.clear();
    m_chosen = ViewSettings{};
    m_settings->setSettings(state ? state->settings : ViewSettings{});
    if (state && m_doc.node(state->source.node)) m_selector->setSource(state->source);
    m_viewer->fit();
    adaptSettingsToData();
}

void ViewerPanel::adaptSettingsToData() {
    const OutputRef source = m_selector->source();
    const Node* node = m_doc.node(source.node);
    const ViewSettings wanted = thumbnailSettings(
        node && source.port < node->outputCount() ? node->outputMetadata(source.port) : nullptr);
    const ViewSettings current = m_settings->settings();
    if (current == wanted || current != m_chosen) return;  // done, or the user's own choice
    m_chosen = wanted;
    m_settings->setSettings(wanted);
}

void ViewerPanel::updateStatus() {
    m_status->setText(tr("%1 evaluations/s · last %2 ms CPU")
                          .arg(m_doc.framesPerSecond(), 0, 'f', 0)
                          .arg(m_doc.lastEvaluationMilliseconds(), 0, 'f', 2));
}

}  // namespace gratin::workbench
