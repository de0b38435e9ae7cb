#pragma once

#include <QWidget>

class QLabel;

#include "viewer/ViewSettings.h"
#include "viewer/ViewerWidget.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace gratin::workbench {

class Document;

/** @brief Picks a node and one of its outputs; follows the document's structure. */
class SourceSelector : public QWidget {
    Q_OBJECT

public:
    explicit SourceSelector(Document& doc, QWidget* parent = nullptr);
    OutputRef source() const;
    void setSource(const OutputRef& source);

signals:
    void sourceChanged(const OutputRef& source);

private:
    void refill();
    void fillOutputs();
    /** The entry of the pipeline's result, shown when the current one is gone (a pipeline was
     *  opened): its last final node. */
    int resultIndex() const;

    Document& m_doc;
    QComboBox* m_node;
    QComboBox* m_output;
    bool m_filling = false;
};

/** @brief Edits ViewSettings: channel, tone operator, exposure, sRGB / gamma, false colour and
 *         its range, mipmap level. */
class ViewSettingsBar : public QWidget {
    Q_OBJECT

public:
    explicit ViewSettingsBar(QWidget* parent = nullptr);
    ViewSettings settings() const;
    void setSettings(const ViewSettings& settings);

signals:
    void settingsChanged(const ViewSettings& settings);

private:
    QComboBox* m_channel;
    QComboBox* m_operator;
    QDoubleSpinBox* m_exposure;
    QCheckBox* m_srgb;
    QDoubleSpinBox* m_gamma;
    QCheckBox* m_falseColour;
    QDoubleSpinBox* m_min;
    QDoubleSpinBox* m_max;
    QSpinBox* m_level;
    bool m_setting = false;
};

/** @brief The colour map of false colour with its value range. */
class ColourBar : public QWidget {
public:
    explicit ColourBar(QWidget* parent = nullptr);
    void setRange(float min, float max);

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    float m_min = 0.f, m_max = 1.f;
};

/** @brief "x 12 y 40 (level 0)  R 0.25 G ... → display 0.53 ...", or a hint without probe. */
QString describeProbe(const std::optional<ProbeSample>& sample);
/** @brief Makes a probe's label wrap in the width it is given, two lines high at least: a
 *         longer value never widens the dock, nor pushes x, y and R off its edge. */
void keepProbeLayoutFixed(QLabel& label);

}  // namespace gratin::workbench
