#pragma once

#include <QStringList>
#include <QWidget>

#include "viewer/ViewSettings.h"
#include "viewer/ViewerMemory.h"
#include "viewer/ViewerWidget.h"

class QCheckBox;
class QLabel;

namespace gratin::workbench {

class ColourBar;
class Document;
class SourceSelector;
class ViewSettingsBar;

/** @brief The viewer (paper 5.1): which output, how it is shown, the pixel probe, the colour
 *         bar of false colour and the pipeline's frame rate. */
class ViewerPanel : public QWidget {
    Q_OBJECT

public:
    explicit ViewerPanel(Document& doc, QWidget* parent = nullptr);

    ViewerWidget* viewer() const { return m_viewer; }
    ViewSettingsBar* settingsBar() const { return m_settings; }
    SourceSelector* selector() const { return m_selector; }
    QLabel* probeLabel() const { return m_probe; }
    /** @brief Shows @p node's first output, unless the view is pinned. */
    void followSelection(const QString& node);
    /** @brief The nodes shown, each once, the one shown now last. */
    const QStringList& viewedNodes() const { return m_viewed; }
    ViewerState state() const;
    /** @brief For a pipeline just opened: shows @p state, else the pipeline's result with the
     *         default settings (those of the pipeline before do not carry over), fitted. */
    void restore(const std::optional<ViewerState>& state);

private:
    void updateStatus();
    /** Shows data with a range of its own (a DEM) in false colour over that range, and plain
     *  images with the defaults again — only while the settings are the viewer's own choice:
     *  settings the user changed stay. */
    void adaptSettingsToData();

    Document& m_doc;
    SourceSelector* m_selector;
    QCheckBox* m_pin;
    ViewSettingsBar* m_settings;
    ViewerWidget* m_viewer;
    ColourBar* m_colourBar;
    QLabel* m_probe;
    QLabel* m_status;
    ViewSettings m_chosen;  ///< the settings adaptSettingsToData() last chose
    QStringList m_viewed;
};

}  // namespace gratin::workbench
