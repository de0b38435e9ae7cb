#pragma once

#include <QObject>

#include "gratin/engine/generic/RenderSettings.h"

class QComboBox;
class QFormLayout;
class QLineEdit;

namespace gratin::workbench {

/** @brief The rows that edit a generic node's OpenGL settings (paper Figure 5): blending, depth
 *         test, output filtering and wrapping, clear colour — in the generic node dialog and in a
 *         node's settings. */
class RenderSettingsFields : public QObject {
    Q_OBJECT

public:
    /** @brief Adds the rows to @p form, showing @p settings. */
    RenderSettingsFields(QFormLayout* form, const RenderSettings& settings, QObject* parent);
    RenderSettings settings() const;

signals:
    /** A value was chosen, or the clear colour field was left. */
    void edited();

private:
    QComboBox* m_blend;
    QComboBox* m_depth;
    QComboBox* m_filter;
    QComboBox* m_wrap;
    QLineEdit* m_clear;
};

}  // namespace gratin::workbench
