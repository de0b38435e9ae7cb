#include "viewer/ComparisonPanel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>

#include "document/Document.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "viewer/ViewControls.h"
#include "viewer/ViewerWidget.h"

namespace gratin::workbench {

namespace {

/** Another node of @p name's type fed by the same outputs: a variant of it ("" for none). */
QString variantOf(const Graph& graph, const QString& name) {
    std::optional<NodeId> original;
    for (NodeId id : graph.nodeIds())
        if (graph.node(id).name() == name.toStdString()) original = id;
    if (!original) return {};
    const Node& a = graph.node(*original);
    auto sameInputs = [&](NodeId other) {
        for (int port = 0; port < a.inputCount(); ++port)
            if (graph.source(*original, port) != graph.source(other, port)) return false;
        return true;
    };
    for (NodeId id : graph.nodeIds()) {
        const Node& b = graph.node(id);
        if (id != *original && b.typeInfo().id == a.typeInfo().id &&
            b.inputCount() == a.inputCount() && b.outputCount() > 0 && sameInputs(id))
            return QString::fromStdString(b.name());
    }
    return {};
}

}  // namespace

ComparisonPanel::ComparisonPanel(Document& doc, QWidget* parent)
    : QWidget(parent),
      m_doc(doc),
      m_settings(new ViewSettingsBar),
      m_modeBox(new QComboBox),
      m_countBox(new QComboBox),
      m_grid(new QGridLayout),
      m_wipe(new QSlider(Qt::Horizontal)),
      m_probe(new QLabel) {
    m_modeBox->addItems({tr("Side by side"), tr("A/B wipe")});
    m_countBox->addItems({"2", "3", "4"});
    m_wipe->setRange(0, 1000);
    m_wipe->setValue(500);
    m_wipe->setToolTip(tr("Position of the wipe line"));
    m_probe->setObjectName("comparisonProbe");
    m_probe->setTextInteractionFlags(Qt::TextSelectableByMouse);
    keepProbeLayoutFixed(*m_probe);
    auto* top = new QHBoxLayout;
    top->addWidget(m_modeBox);
    top->addWidget(new QLabel(tr("views")));
    top->addWidget(m_countBox);
    top->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(top);
    layout->addWidget(m_settings);  // a row of its own: the dock stays as narrow as the viewer
    layout->addLayout(m_grid, 1);
    layout->addWidget(m_wipe);
    layout->addWidget(m_probe);
    connect(m_modeBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { setMode(i == 0 ? Mode::Grid : Mode::Wipe); });
    connect(m_countBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { setViewCount(i + 2); });
    connect(m_settings, &ViewSettingsBar::settingsChanged, this, [this](const ViewSettings& s) {
        for (ViewerWidget* v : m_views) v->setSettings(s);
    });
    connect(m_wipe, &QSlider::valueChanged, this, [this](int v) {
        if (m_mode == Mode::Wipe && !m_views.isEmpty())
            m_views.front()->setWipePosition(v / 1000.0);
    });
    rebuild();
}

void ComparisonPanel::setMode(Mode mode) {
    m_mode = mode;
    m_modeBox->setCurrentIndex(mode == Mode::Grid ? 0 : 1);
    rebuild();
}

void ComparisonPanel::setViewCount(int count) {
    m_count = std::clamp(count, 2, 4);
    m_countBox->setCurrentIndex(m_count - 2);
    rebuild();
}

void ComparisonPanel::rebuild() {
    QList<OutputRef> previous;
    for (SourceSelector* s : m_selectors) previous << s->source();
    while (QLayoutItem* item = m_grid->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    m_views.clear();
    m_selectors.clear();
    m_countBox->setEnabled(m_mode == Mode::Grid);
    m_wipe->setVisible(m_mode == Mode::Wipe);
    // Default choice: different nodes in each view, the last ones (the results, usually).
    const Graph& graph = m_doc.graph();
    std::vector<NodeId> sinks = graph.sinks();
    const int selectorCount = m_mode == Mode::Grid ? m_count : 2;
    constexpr int columns = 2;
    for (int i = 0; i < selectorCount; ++i) {
        auto* selector = new SourceSelector(m_doc);
        if (i < previous.size() && !previous[i].isNull())
            selector->setSource(previous[i]);
        else if (!sinks.empty())
            selector->setSource(
                {QString::fromStdString(graph.node(sinks[std::size_t(i) % sinks.size()]).name()),
                 0});
        m_selectors << selector;
    }
    if (m_mode == Mode::Grid) {
        for (int i = 0; i < selectorCount; ++i) {
            auto* cell = new QWidget;
            auto* v = new QVBoxLayout(cell);
            v->setContentsMargins(0, 0, 0, 0);
            auto* view = new ViewerWidget(m_doc);
            view->setObjectName(QString("comparisonView%1").arg(i));
            v->addWidget(m_selectors[i]);
            v->addWidget(view, 1);
            m_grid->addWidget(cell, i / columns, i % columns);
            view->setSource(m_selectors[i]->source());
            connect(m_selectors[i], &SourceSelector::sourceChanged, view, &ViewerWidget::setSource);
            m_views << view;
        }
    } else {
        auto* cell = new QWidget;
        auto* v = new QVBoxLayout(cell);
        v->setContentsMargins(0, 0, 0, 0);
        auto* pair = new QHBoxLayout;
        pair->addWidget(new QLabel("A"));
        pair->addWidget(m_selectors[0], 1);
        pair->addWidget(new QLabel("B"));
        pair->addWidget(m_selectors[1], 1);
        auto* view = new ViewerWidget(m_doc);
        view->setObjectName("wipeView");
        v->addLayout(pair);
        v->addWidget(view, 1);
        m_grid->addWidget(cell, 0, 0);
        view->setSource(m_selectors[0]->source());
        view->setWipeSource(m_selectors[1]->source());
        view->setWipePosition(m_wipe->value() / 1000.0);
        connect(m_selectors[0], &SourceSelector::sourceChanged, view, &ViewerWidget::setSource);
        connect(m_selectors[1], &SourceSelector::sourceChanged, view, &ViewerWidget::setWipeSource);
        m_views << view;
    }
    for (ViewerWidget* view : m_views) {
        view->setSettings(m_settings->settings());
        connect(view, &ViewerWidget::viewChanged, this, [this, view] { linkView(view); });
        connect(view, &ViewerWidget::probeMoved, this, [this, view](QPointF texel) {
            for (ViewerWidget* other : m_views)
                if (other != view) other->probeAt(texel);
            updateProbeText();
        });
        connect(view, &ViewerWidget::probed, this, &ComparisonPanel::updateProbeText);
        connect(view, &ViewerWidget::probeLeft, this, [this] {
            for (ViewerWidget* other : m_views) other->clearProbe();
        });
        // 3D views are linked: the other mesh nodes shown take the same camera, in one edit.
        view->setCameraLinks([this, view] {
            QStringList linked;
            for (ViewerWidget* other : m_views) {
                const QString node = other->source().node;
                if (node != view->source().node && !linked.contains(node) &&
                    dynamic_cast<GenericCameraNode*>(m_doc.node(node)))
                    linked << node;
            }
            return linked;
        });
    }
    updateProbeText();
}

void ComparisonPanel::showDifferentOutputs(const QStringList& viewed) {
    QStringList shown;
    for (SourceSelector* s : m_selectors) shown << s->source().node;
    if (shown.size() < 2 || (shown.removeDuplicates() == 0 && !shown.contains(QString()))) return;
    auto viewable = [this](const QString& name) {
        const Node* node = m_doc.node(name);
        return node && node->outputCount() > 0;
    };
    QString a, b;
    for (auto it = viewed.rbegin(); it != viewed.rend() && a.isEmpty(); ++it)
        if (viewable(*it)) a = *it;
    if (a.isEmpty()) a = m_selectors[0]->source().node;
    if (!viewable(a)) return;
    b = variantOf(m_doc.graph(), a);
    for (auto it = viewed.rbegin(); it != viewed.rend() && b.isEmpty(); ++it)
        if (*it != a && viewable(*it)) b = *it;
    for (NodeId id : m_doc.graph().sinks()) {
        const QString sink = QString::fromStdString(m_doc.graph().node(id).name());
        if (b.isEmpty() && sink != a) b = sink;
    }
    if (b.isEmpty()) return;  // a pipeline of one output
    m_selectors[0]->setSource({a, 0});
    m_selectors[1]->setSource({b, 0});
}

void ComparisonPanel::resetViewSettings() {
    m_settings->setSettings(ViewSettings{});
}

void ComparisonPanel::linkView(ViewerWidget* from) {
    if (m_linking) return;
    m_linking = true;
    for (ViewerWidget* other : m_views)
        if (other != from) other->setView(from->centre(), from->zoom());
    m_linking = false;
}

void ComparisonPanel::updateProbeText() {
    QStringList lines;
    // The node each view's probe read: in a wipe, A or B by the side of the line.
    for (int i = 0; i < m_views.size(); ++i) {
        const std::optional<ProbeSample>& probe = m_views[i]->probe();
        lines << QString("%1: %2").arg(probe ? probe->source.node : m_selectors[i]->source().node,
                                       describeProbe(probe));
    }
    m_probe->setText(lines.join("\n"));
}

}  // namespace gratin::workbench
