#include "panels/RenderSettingsFields.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLineEdit>

namespace gratin::workbench {

namespace {

/** A combo box of the named values of an enum, set to @p current. */
template <class E>
QComboBox* enumBox(std::initializer_list<E> values, E current) {
    using gratin::toString;  // Filter and Wrap live in gl::, their names in gratin::
    auto* box = new QComboBox;
    for (E v : values) {
        box->addItem(toString(v), int(v));
        if (v == current) box->setCurrentIndex(box->count() - 1);
    }
    return box;
}

}  // namespace

RenderSettingsFields::RenderSettingsFields(QFormLayout* form, const RenderSettings& r,
                                           QObject* parent)
    : QObject(parent),
      m_blend(enumBox({Blend::None, Blend::Add, Blend::Alpha}, r.blend)),
      m_depth(enumBox({DepthTest::Less, DepthTest::LessEqual, DepthTest::Greater, DepthTest::Always,
                       DepthTest::Off},
                      r.depth)),
      m_filter(enumBox({gl::Filter::Nearest, gl::Filter::Linear}, r.filter)),
      m_wrap(enumBox({gl::Wrap::ClampToEdge, gl::Wrap::Repeat, gl::Wrap::MirroredRepeat,
                      gl::Wrap::ClampToBorder},
                     r.wrap)),
      m_clear(new QLineEdit(
          QString("%1 %2 %3 %4").arg(r.clear.r).arg(r.clear.g).arg(r.clear.b).arg(r.clear.a))) {
    m_clear->setToolTip(tr("Clear colour, RGBA"));
    form->addRow(tr("Blending"), m_blend);
    form->addRow(tr("Depth test (mesh kinds)"), m_depth);
    form->addRow(tr("Output filtering"), m_filter);
    form->addRow(tr("Output wrapping"), m_wrap);
    form->addRow(tr("Clear colour (RGBA)"), m_clear);
    for (QComboBox* box : {m_blend, m_depth, m_filter, m_wrap})
        connect(box, &QComboBox::activated, this, &RenderSettingsFields::edited);
    connect(m_clear, &QLineEdit::editingFinished, this, &RenderSettingsFields::edited);
}

RenderSettings RenderSettingsFields::settings() const {
    RenderSettings s;
    s.blend = Blend(m_blend->currentData().toInt());
    s.depth = DepthTest(m_depth->currentData().toInt());
    s.filter = gl::Filter(m_filter->currentData().toInt());
    s.wrap = gl::Wrap(m_wrap->currentData().toInt());
    const QStringList c = m_clear->text().split(' ', Qt::SkipEmptyParts);
    for (int i = 0; i < 4 && i < c.size(); ++i) s.clear[i] = c[i].toFloat();
    return s;
}

}  // namespace gratin::workbench
