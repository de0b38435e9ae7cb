#pragma once

#include <QList>
#include <QWidget>

class QComboBox;
class QGridLayout;
class QLabel;
class QSlider;

namespace gratin::workbench {

class Document;
class SourceSelector;
class ViewSettingsBar;
class ViewerWidget;

/**
 * @brief Side-by-side comparison: two to four outputs in synchronized views — same pan and zoom,
 *        same probe position, same view settings; a mesh node's camera is the node's own, so two
 *        variants reading one camera stay linked — or an A/B wipe between two outputs.
 */
class ComparisonPanel : public QWidget {
    Q_OBJECT

public:
    explicit ComparisonPanel(Document& doc, QWidget* parent = nullptr);

    enum class Mode { Grid, Wipe };
    void setMode(Mode mode);
    void setViewCount(int count);
    QList<ViewerWidget*> views() const { return m_views; }
    QList<SourceSelector*> selectors() const { return m_selectors; }
    QSlider* wipeSlider() const { return m_wipe; }
    QLabel* probeLabel() const { return m_probe; }
    /**
     * @brief When the views show one output twice, shows two different ones: the last node of
     *        @p viewed (the viewer's history, the node shown now last) and its variant (a node
     *        of the same type fed by the same outputs), else the node viewed before it, else
     *        another final node. Views that all differ are the user's choice, and stay.
     */
    void showDifferentOutputs(const QStringList& viewed);
    /** @brief The default view settings (a pipeline was opened). */
    void resetViewSettings();

private:
    void rebuild();
    void linkView(ViewerWidget* from);
    void updateProbeText();

    Document& m_doc;
    Mode m_mode = Mode::Grid;
    int m_count = 2;
    ViewSettingsBar* m_settings;
    QComboBox* m_modeBox;
    QComboBox* m_countBox;
    QGridLayout* m_grid;
    QSlider* m_wipe;
    QLabel* m_probe;
    QList<ViewerWidget*> m_views;
    QList<SourceSelector*> m_selectors;
    bool m_linking = false;
};

}  // namespace gratin::workbench
