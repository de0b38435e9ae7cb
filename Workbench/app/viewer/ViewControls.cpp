#include "viewer/ViewControls.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLinearGradient>
#include <QPainter>
#include <QSpinBox>
#include <QVBoxLayout>

#include "document/Document.h"
#include "gratin/engine/core/GroupNode.h"

namespace gratin::workbench {

SourceSelector::SourceSelector(Document& doc, QWidget* parent)
    : QWidget(parent), m_doc(doc), m_node(new QComboBox), m_output(new QComboBox) {
    m_node->setObjectName("sourceNode");
    m_output->setObjectName("sourceOutput");
    m_node->setMinimumContentsLength(10);
    m_output->setMinimumContentsLength(6);
    m_output->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_node->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_node, 2);
    layout->addWidget(m_output, 1);
    connect(&doc, &Document::structureChanged, this, &SourceSelector::refill);
    connect(m_node, &QComboBox::currentIndexChanged, this, [this] {
        if (m_filling) return;
        fillOutputs();
        emit sourceChanged(source());
    });
    connect(m_output, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_filling) emit sourceChanged(source());
    });
    refill();
}

OutputRef SourceSelector::source() const {
    if (m_node->currentIndex() < 0) return {};
    return {m_node->currentText(), std::max(0, m_output->currentIndex())};
}

void SourceSelector::setSource(const OutputRef& source) {
    if (source == this->source()) return;
    m_filling = true;
    m_node->setCurrentText(source.node);
    fillOutputs();
    m_output->setCurrentIndex(source.port);
    m_filling = false;
    emit sourceChanged(this->source());
}

void SourceSelector::refill() {
    const OutputRef current = source();
    m_filling = true;
    m_node->clear();
    // Nodes inside groups too, by path ("group/inner"); not the groups' port proxies.
    const std::function<void(Graph&, const QString&)> add = [&](Graph& graph,
                                                                const QString& prefix) {
        for (NodeId id : graph.nodeIds()) {
            Node& n = graph.node(id);
            const QString path = prefix + QString::fromStdString(n.name());
            if (n.outputCount() > 0 && !dynamic_cast<GroupInputNode*>(&n) &&
                !dynamic_cast<GroupOutputNode*>(&n))
                m_node->addItem(path);
            if (auto* group = dynamic_cast<GroupNode*>(&n)) add(group->inner(), path + "/");
        }
    };
    add(m_doc.graph(), "");
    const int index = m_node->findText(current.node);
    m_node->setCurrentIndex(index >= 0 ? index : resultIndex());
    fillOutputs();
    if (index >= 0) m_output->setCurrentIndex(std::min(current.port, m_output->count() - 1));
    m_filling = false;
    if (source() != current) emit sourceChanged(source());
}

int SourceSelector::resultIndex() const {
    // The pipeline's result: its last final node (the one added last among those that feed
    // nothing), else the first node.
    const std::vector<NodeId> sinks = m_doc.graph().sinks();
    for (auto it = sinks.rbegin(); it != sinks.rend(); ++it)
        if (const int i = m_node->findText(QString::fromStdString(m_doc.graph().node(*it).name()));
            i >= 0)
            return i;
    return m_node->count() ? 0 : -1;
}

void SourceSelector::fillOutputs() {
    const bool wasFilling = std::exchange(m_filling, true);
    m_output->clear();
    if (Node* n = m_doc.node(m_node->currentText()))
        for (const std::string& name : n->outputNames())
            m_output->addItem(QString::fromStdString(name));
    m_filling = wasFilling;
}

ViewSettingsBar::ViewSettingsBar(QWidget* parent)
    : QWidget(parent),
      m_channel(new QComboBox),
      m_operator(new QComboBox),
      m_exposure(new QDoubleSpinBox),
      m_srgb(new QCheckBox(tr("sRGB"))),
      m_gamma(new QDoubleSpinBox),
      m_falseColour(new QCheckBox(tr("False colour"))),
      m_min(new QDoubleSpinBox),
      m_max(new QDoubleSpinBox),
      m_level(new QSpinBox) {
    for (Channel c : {Channel::Rgb, Channel::Red, Channel::Green, Channel::Blue, Channel::Alpha,
                      Channel::Luminance})
        m_channel->addItem(toString(c));
    for (ToneOperator op : {ToneOperator::Clamp, ToneOperator::Reinhard, ToneOperator::Aces})
        m_operator->addItem(toString(op));
    m_channel->setObjectName("channel");
    m_operator->setObjectName("toneOperator");
    m_exposure->setObjectName("exposure");
    m_exposure->setRange(-20, 20);
    m_exposure->setSingleStep(0.5);
    m_exposure->setPrefix(tr("EV "));
    m_exposure->setToolTip(tr("Exposure in stops: values are multiplied by 2^EV"));
    m_gamma->setRange(0.1, 5.0);
    m_gamma->setSingleStep(0.1);
    m_gamma->setPrefix(tr("γ "));
    m_gamma->setToolTip(tr("Display gamma, used when sRGB is off"));
    m_srgb->setToolTip(tr("sRGB display transfer (else 1/gamma)"));
    m_falseColour->setObjectName("falseColour");
    for (QDoubleSpinBox* s : {m_min, m_max}) {
        s->setRange(-1e9, 1e9);
        s->setDecimals(4);
        s->setSingleStep(0.1);
    }
    m_min->setToolTip(tr("Value at the bottom of the colour map"));
    m_max->setToolTip(tr("Value at the top of the colour map"));
    m_level->setRange(0, 15);
    m_level->setPrefix(tr("level "));
    m_level->setToolTip(tr("Mipmap level shown (pyramid outputs)"));
    // Two short rows, so the viewer can be narrow.
    auto* tone = new QHBoxLayout;
    for (QWidget* w :
         std::initializer_list<QWidget*>{m_channel, m_operator, m_exposure, m_srgb, m_gamma})
        tone->addWidget(w);
    tone->addStretch();
    auto* data = new QHBoxLayout;
    for (QWidget* w : std::initializer_list<QWidget*>{m_falseColour, m_min, m_max, m_level})
        data->addWidget(w);
    data->addStretch();
    for (QDoubleSpinBox* s : {m_exposure, m_gamma, m_min, m_max}) s->setMaximumWidth(90);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addLayout(tone);
    layout->addLayout(data);
    setSettings(ViewSettings{});
    const auto changed = [this] {
        m_gamma->setEnabled(!m_srgb->isChecked());
        m_min->setEnabled(m_falseColour->isChecked());
        m_max->setEnabled(m_falseColour->isChecked());
        if (!m_setting) emit settingsChanged(settings());
    };
    connect(m_channel, &QComboBox::currentIndexChanged, this, changed);
    connect(m_operator, &QComboBox::currentIndexChanged, this, changed);
    connect(m_exposure, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_srgb, &QCheckBox::toggled, this, changed);
    connect(m_gamma, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_falseColour, &QCheckBox::toggled, this, changed);
    connect(m_min, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_max, &QDoubleSpinBox::valueChanged, this, changed);
    connect(m_level, &QSpinBox::valueChanged, this, changed);
}

ViewSettings ViewSettingsBar::settings() const {
    ViewSettings s;
    s.channel = Channel(m_channel->currentIndex());
    s.toneOperator = ToneOperator(m_operator->currentIndex());
    s.exposure = float(m_exposure->value());
    s.srgb = m_srgb->isChecked();
    s.gamma = float(m_gamma->value());
    s.falseColour = m_falseColour->isChecked();
    s.rangeMin = float(m_min->value());
    s.rangeMax = float(m_max->value());
    s.level = m_level->value();
    return s;
}

void ViewSettingsBar::setSettings(const ViewSettings& s) {
    m_setting = true;
    m_channel->setCurrentIndex(int(s.channel));
    m_operator->setCurrentIndex(int(s.toneOperator));
    m_exposure->setValue(s.exposure);
    m_srgb->setChecked(s.srgb);
    m_gamma->setValue(s.gamma);
    m_falseColour->setChecked(s.falseColour);
    m_min->setValue(s.rangeMin);
    m_max->setValue(s.rangeMax);
    m_level->setValue(s.level);
    m_gamma->setEnabled(!s.srgb);
    m_min->setEnabled(s.falseColour);
    m_max->setEnabled(s.falseColour);
    m_setting = false;
    emit settingsChanged(settings());
}

ColourBar::ColourBar(QWidget* parent) : QWidget(parent) {
    setFixedHeight(34);
}

void ColourBar::setRange(float min, float max) {
    m_min = min;
    m_max = max;
    update();
}

void ColourBar::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    const QRect bar(8, 2, width() - 16, 14);
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= 32; ++i) gradient.setColorAt(i / 32.0, falseColourAt(float(i) / 32.f));
    painter.fillRect(bar, gradient);
    painter.setPen(palette().color(QPalette::WindowText));
    const QRect labels(8, 17, width() - 16, 16);
    painter.drawText(labels, Qt::AlignLeft, QString::number(m_min, 'g', 5));
    painter.drawText(labels, Qt::AlignHCenter, QString::number((m_min + m_max) / 2, 'g', 5));
    painter.drawText(labels, Qt::AlignRight, QString::number(m_max, 'g', 5));
}

void keepProbeLayoutFixed(QLabel& label) {
    label.setWordWrap(true);
    label.setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Minimum);
    label.setMinimumHeight(2 * label.fontMetrics().lineSpacing());
}

QString describeProbe(const std::optional<ProbeSample>& s) {
    if (!s) return QObject::tr("Hover the image to probe a texel");
    auto number = [](float v) { return QString::number(double(v), 'g', 7); };
    return QObject::tr("x %1  y %2  level %3   R %4  G %5  B %6  A %7   shown %8 %9 %10")
               .arg(s->x)
               .arg(s->y)
               .arg(s->level)
               .arg(number(s->value[0]), number(s->value[1]), number(s->value[2]),
                    number(s->value[3]))
               .arg(s->display[0], 0, 'f', 3)
               .arg(s->display[1], 0, 'f', 3)
               .arg(s->display[2], 0, 'f', 3) +
           (s->volume.isEmpty() ? QString() : "\n" + s->volume);
}

}  // namespace gratin::workbench
