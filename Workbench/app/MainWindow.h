#pragma once

#include <QMainWindow>
#include <QSet>
#include <memory>

#include "gratin/engine/core/NodeRegistry.h"
#include "panels/SettingsDialog.h"

class QDockWidget;
class QMenu;
class QTabWidget;

namespace gratin::workbench {

class AnimationPanel;
class Autosave;
class ComparisonPanel;
class Document;
class GpuContext;
class GraphScene;
class GraphView;
class LogPanel;
class NodeLibraryPanel;
class ParameterPanel;
class ShaderPanel;
class TimingsPanel;
class ViewerPanel;

/**
 * @brief The workbench window (paper section 2): the pipeline in the centre, the node library on
 *        the left, the viewer / comparison and the node's parameters and GLSL on the right, the
 *        animation, log and timings below. Files, undo and the clipboard live in its menus.
 */
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /** @param loadTypes makes the node types (again on "Reload library") */
    MainWindow(GpuContext& gpu, std::function<std::unique_ptr<NodeRegistry>()> loadTypes,
               QWidget* parent = nullptr);
    ~MainWindow() override;

    Document& document() { return *m_doc; }
    GraphScene& scene() { return *m_scene; }
    GraphView& graphView() { return *m_view; }
    /** @brief The centre: the pipeline's tab and the GLSL editor's. */
    QTabWidget& centre() { return *m_centre; }
    NodeLibraryPanel& library() { return *m_library; }
    ViewerPanel& viewer() { return *m_viewer; }
    ComparisonPanel& comparison() { return *m_comparison; }
    ParameterPanel& parameters() { return *m_parameters; }
    ShaderPanel& shaders() { return *m_shaders; }
    AnimationPanel& animation() { return *m_animation; }
    LogPanel& log() { return *m_log; }
    Autosave& autosave() { return *m_autosave; }

    /** @brief Opens @p path; on error shows it (log, status bar) and keeps the current pipeline. */
    bool openFile(const QString& path);
    /**
     * @brief What File ▸ Open does with the file the user chose: a data file (an image, mesh,
     *        volume or terrain) is offered to this pipeline or a new one, through the nodes
     *        that read it; a pipeline is opened (after the unsaved-changes prompt); a file that
     *        is neither is explained in a dialog.
     */
    void openChosenFile(const QString& path);
    bool saveFile(const QString& path);
    /** @brief The open pipeline is a shipped example or read-only: Save goes to Save As. */
    bool isTemplate() const { return m_template; }
    /** @brief Offers the unsaved work of sessions that crashed. */
    void offerRecovery();
    /** @brief Shows the comparison view in front. */
    void showComparison();
    /** @brief Compare variants: copies of @p node for up to three @p values of @p parameter
     *         (Document::addVariants(), one undo step), shown beside the original in the
     *         comparison view. Errors go to the status bar and the log. */
    void compareVariants(const QString& node, const QString& parameter, const QStringList& values);
    /** @brief Asks which parameter of the selected node, and which values (its range's ends and
     *         middle by default), then compareVariants(). */
    void compareVariantsOfSelection();
    /** @brief Asks, once per folder, about the writes the last evaluation refused (a saver
     *         writing outside the pipeline's folder): allowed, the folder stays writable for the
     *         session and the saver runs again. */
    void askAboutRefusedWrites();

    /** @name Edit actions (menus, shortcuts and tests) */
    void copySelection();
    void cutSelection();
    void pasteClipboard();
    void deleteSelection();
    void groupSelection();
    void ungroupSelection();
    void newGenericNode();
    /** @brief Saves the selected group or generic node as a node file at @p path (the dialog's
     *         choices), then reloads the library. Errors are reported; returns success. */
    bool exportNode(const QString& node, const NodeTypeInfo& info, const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void createMenus();
    void createDocks();
    bool maybeSave();
    void newFile();
    void startNewPipeline();  // without asking about unsaved changes
    /** The viewer's state for the open pipeline's file (ViewerMemory), and its restoration
     *  for a pipeline just opened or made. */
    void rememberViewer();
    void showOpenedPipeline();
    void open();
    bool save();
    bool saveAs();
    void reloadLibrary();
    void exportSelection();
    bool copyToClipboard();
    void editSettings();
    void updateTitle();
    void addRecent(const QString& path);
    void fillRecentMenu();
    void selectionChanged(const QStringList& names);
    void report(const QString& text);
    template <class Edit>
    void tryEdit(Edit&& edit);

    bool m_template = false;
    GpuContext& m_gpu;
    std::function<std::unique_ptr<NodeRegistry>()> m_loadTypes;
    std::unique_ptr<NodeRegistry> m_registry;
    WorkbenchSettings m_settings;
    Document* m_doc;
    GraphScene* m_scene;
    GraphView* m_view;
    QTabWidget* m_centre;
    NodeLibraryPanel* m_library;
    ViewerPanel* m_viewer;
    ComparisonPanel* m_comparison;
    ParameterPanel* m_parameters;
    ShaderPanel* m_shaders;
    AnimationPanel* m_animation;
    LogPanel* m_log;
    TimingsPanel* m_timings;
    Autosave* m_autosave;
    QMenu* m_recentMenu = nullptr;
    QDockWidget* m_viewerDock = nullptr;
    QDockWidget* m_comparisonDock = nullptr;
    std::function<void()> m_arrangeDocks;
    QSet<QString> m_declinedWriteFolders;
    QString m_lastOpenError;  // openFile()'s, for openChosenFile()'s dialog
};

}  // namespace gratin::workbench
