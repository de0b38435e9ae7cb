#include "MainWindow.h"

#include <QAbstractButton>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>

#include "document/Autosave.h"
#include "document/DataFileNodes.h"
#include "document/Document.h"
#include "document/TemplateFiles.h"
#include "graph/GraphItems.h"
#include "graph/GraphScene.h"
#include "graph/GraphView.h"
#include "graph/NodeLibraryPanel.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/io/NodeFile.h"
#include "gratin/engine/io/WriteAccess.h"
#include "gratin/engine/library/NodeLibrary.h"
#include "panels/AnimationPanel.h"
#include "panels/GenericNodeDialog.h"
#include "panels/LogPanel.h"
#include "panels/NodeExportDialog.h"
#include "panels/ParameterPanel.h"
#include "panels/ShaderPanel.h"
#include "panels/TimingsPanel.h"
#include "viewer/ComparisonPanel.h"
#include "viewer/ViewControls.h"
#include "viewer/ViewerMemory.h"
#include "viewer/ViewerPanel.h"

namespace gratin::workbench {

namespace {
constexpr int kMaxRecent = 8;
// Saved window layouts of another version are dropped (1: the GLSL editor moved to the centre).
constexpr int kLayoutVersion = 1;
const char* kFileFilter = "Gratin pipelines (*.gratin);;All files (*)";
const char* kOpenFilter =
    "Gratin pipelines (*.gratin);;Data files: images, meshes, volumes, terrains (*.exr *.png "
    "*.jpg *.jpeg *.tif *.tiff *.obj *.ply *.stl *.vtp *.vtk *.gltf *.glb *.vti *.mhd *.mha "
    "*.nhdr *.nrrd *.slc *.nii *.gz *.asc *.dem *.hgt);;All files (*)";
}  // namespace

MainWindow::MainWindow(GpuContext& gpu, std::function<std::unique_ptr<NodeRegistry>()> loadTypes,
                       QWidget* parent)
    : QMainWindow(parent),
      m_gpu(gpu),
      m_loadTypes(std::move(loadTypes)),
      m_registry(m_loadTypes()),
      m_settings(WorkbenchSettings::load()) {
    m_log = new LogPanel;  // first: it receives the messages of everything made after it
    m_doc = new Document(gpu, *m_registry, this);
    m_doc->graph().setDefaultOutputSize(
        {m_settings.defaultOutputSize.width(), m_settings.defaultOutputSize.height()});
    m_scene = new GraphScene(*m_doc, this);
    m_view = new GraphView(*m_doc, *m_scene);
    m_library = new NodeLibraryPanel;
    m_library->setRegistry(*m_registry);
    m_viewer = new ViewerPanel(*m_doc);
    m_comparison = new ComparisonPanel(*m_doc);
    m_parameters = new ParameterPanel(*m_doc);
    m_shaders = new ShaderPanel(*m_doc);
    m_animation = new AnimationPanel(*m_doc);
    m_timings = new TimingsPanel(*m_doc);
    m_autosave = new Autosave(*m_doc, 30000, this);
    // The pipeline and the GLSL editor share the centre, the largest area: code gets the room
    // of an editor (issue 17: two lines showed in a dock), one tab away from the graph.
    m_centre = new QTabWidget;
    m_centre->setObjectName("centre");
    m_centre->setDocumentMode(true);
    m_centre->addTab(m_view, tr("Pipeline"));
    m_centre->addTab(m_shaders, tr("GLSL"));
    setCentralWidget(m_centre);
    createDocks();
    createMenus();

    connect(m_scene, &GraphScene::nodeSelectionChanged, this, &MainWindow::selectionChanged);
    connect(m_view, &GraphView::message, this, &MainWindow::report);
    connect(m_view, &GraphView::nodeRenamed, this,
            [this](const QString& path) { m_scene->selectNodes({path}); });
    connect(m_view, &GraphView::nodeActivated, this, [this](const QString& name) {
        m_viewerDock->raise();
        m_viewer->followSelection(name);
    });
    connect(m_parameters, &ParameterPanel::message, this, &MainWindow::report);
    // A renamed node stays selected (and shown) under its new name.
    connect(m_parameters, &ParameterPanel::renamed, this,
            [this](const QString& path) { m_scene->selectNodes({path}); });
    connect(m_library, &NodeLibraryPanel::addRequested, this,
            [this](const std::string& id, int version) {
                tryEdit([&] {
                    m_scene->selectNodes({m_doc->addNode(id, version, m_view->placementPoint())});
                });
            });
    connect(m_library, &NodeLibraryPanel::reloadRequested, this, &MainWindow::reloadLibrary);
    connect(m_doc, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_doc, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    // Asked once the evaluation is over, from the event loop (not inside the evaluation).
    connect(m_doc, &Document::evaluated, this,
            [this] { QTimer::singleShot(0, this, &MainWindow::askAboutRefusedWrites); });
    connect(m_log, &LogPanel::errorLogged, this,
            [this](const QString& m) { statusBar()->showMessage(m, 6000); });
    statusBar()->showMessage(tr("OpenGL %1").arg(gpu.description()), 5000);
    resize(1500, 900);
    restoreGeometry(QSettings().value("window/geometry").toByteArray());
    updateTitle();
}

MainWindow::~MainWindow() {
    // The document's nodes may come from plugins of the registry: they go first.
    delete m_autosave;
    delete m_doc;
}

template <class Edit>
void MainWindow::tryEdit(Edit&& edit) {
    try {
        edit();
    } catch (const Error& e) {
        report(QString::fromUtf8(e.what()));
    }
}

void MainWindow::report(const QString& text) {
    statusBar()->showMessage(text, 6000);
    m_log->append(LogLevel::Info, text);
}

void MainWindow::createDocks() {
    setDockNestingEnabled(true);
    auto dock = [this](const QString& title, QWidget* widget, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(title);
        d->setWidget(widget);
        addDockWidget(area, d);
        return d;
    };
    QDockWidget* library = dock(tr("Node library"), m_library, Qt::LeftDockWidgetArea);
    m_viewerDock = dock(tr("Viewer"), m_viewer, Qt::RightDockWidgetArea);
    QDockWidget* parameters = dock(tr("Parameters"), m_parameters, Qt::RightDockWidgetArea);
    splitDockWidget(m_viewerDock, parameters, Qt::Vertical);
    m_comparisonDock = dock(tr("Compare"), m_comparison, Qt::RightDockWidgetArea);
    tabifyDockWidget(m_viewerDock, m_comparisonDock);
    connect(m_comparisonDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible) m_comparison->showDifferentOutputs(m_viewer->viewedNodes());
    });
    QDockWidget* log = dock(tr("Log"), m_log, Qt::RightDockWidgetArea);
    QDockWidget* timings = dock(tr("Timings"), m_timings, Qt::RightDockWidgetArea);
    tabifyDockWidget(parameters, log);
    tabifyDockWidget(log, timings);
    // Alone at the bottom: one row of timeline, until curves are shown (AnimationPanel).
    QDockWidget* animation = dock(tr("Animation"), m_animation, Qt::BottomDockWidgetArea);
    connect(m_animation, &AnimationPanel::curvesShownChanged, this, [this, animation](bool shown) {
        if (shown) resizeDocks({animation}, {height() / 4}, Qt::Vertical);
    });
    parameters->raise();
    m_viewerDock->raise();
    m_arrangeDocks = [=, this] {
        resizeDocks({library, m_viewerDock}, {190, width() * 7 / 20}, Qt::Horizontal);
        resizeDocks({m_viewerDock, parameters}, {height() * 3 / 5, height() * 2 / 5}, Qt::Vertical);
    };
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    // Dock sizes are relative to the window, known once it is shown.
    if (!m_arrangeDocks) return;
    QTimer::singleShot(0, this, [this] {
        // The layout the user left, else the default one.
        const QSettings settings;
        if (!restoreState(settings.value("window/state").toByteArray(), kLayoutVersion))
            m_arrangeDocks();
        m_arrangeDocks = nullptr;
        m_view->frameAll();
    });
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newFile);
    file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::open);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    fillRecentMenu();
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    QAction* saveAs = file->addAction(tr("Save &as…"), this, &MainWindow::saveAs);
    saveAs->setObjectName("saveAs");
    // Not every platform theme gives QKeySequence::SaveAs a key: Ctrl+Shift+S everywhere.
    saveAs->setShortcuts({QKeySequence(tr("Ctrl+Shift+S"))});
    file->addSeparator();
    file->addAction(tr("&Preferences…"), this, &MainWindow::editSettings);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_doc->undoStack().createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_doc->undoStack().createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    // Shortcuts act where the pipeline has focus, so typing in the GLSL editor keeps its own.
    auto graphAction = [this, edit](const QString& text, QKeySequence key,
                                    void (MainWindow::*slot)()) {
        QAction* a = edit->addAction(text, this, slot);
        a->setShortcut(key);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        m_view->addAction(a);
        return a;
    };
    graphAction(tr("Cu&t"), QKeySequence::Cut, &MainWindow::cutSelection);
    graphAction(tr("&Copy"), QKeySequence::Copy, &MainWindow::copySelection);
    graphAction(tr("&Paste"), QKeySequence::Paste, &MainWindow::pasteClipboard);
    graphAction(tr("&Delete"), QKeySequence::Delete, &MainWindow::deleteSelection);
    edit->addSeparator();
    graphAction(tr("&Group"), QKeySequence(tr("Ctrl+G")), &MainWindow::groupSelection);
    graphAction(tr("U&ngroup"), QKeySequence(tr("Ctrl+Shift+G")), &MainWindow::ungroupSelection);
    edit->addSeparator();
    edit->addAction(tr("New &generic node…"), QKeySequence(tr("Ctrl+Shift+N")), this,
                    &MainWindow::newGenericNode);
    edit->addAction(tr("&Export as node type…"), this, &MainWindow::exportSelection);
    edit->addAction(tr("Add node by &name…"), QKeySequence(tr("Ctrl+Space")), m_view,
                    &GraphView::showQuickAdd);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Compare outputs"), this, &MainWindow::showComparison);
    view->addAction(tr("&Fit image"), m_viewer->viewer(), [this] { m_viewer->viewer()->fit(); });
    // F4 goes back and forth between the graph and the selected node's code.
    view->addAction(tr("&GLSL editor / pipeline"), QKeySequence(Qt::Key_F4), this,
                    [this] { m_centre->setCurrentIndex(m_centre->currentIndex() == 0 ? 1 : 0); });
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

    QMenu* pipeline = menuBar()->addMenu(tr("&Pipeline"));
    pipeline->addAction(tr("&Apply now"), QKeySequence(tr("Ctrl+Return")), m_doc, &Document::apply);
    pipeline->addAction(tr("&Play / pause"), QKeySequence(tr("Ctrl+P")), this,
                        [this] { m_animation->setPlaying(!m_animation->isPlaying()); });
    pipeline->addAction(tr("Compare &variants..."), this, &MainWindow::compareVariantsOfSelection);
    pipeline->addSeparator();
    pipeline->setToolTipsVisible(true);
    QAction* keep = pipeline->addAction(tr("&Keep intermediate outputs"));
    keep->setObjectName("keepIntermediates");
    keep->setCheckable(true);
    keep->setToolTip(
        tr("Off: outputs no later node reads are freed once read, as in batch "
           "renders. Less GPU memory; the viewed nodes and the thumbnails stay, and "
           "an edit re-runs the freed nodes upstream of it."));
    connect(keep, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue("keepIntermediates", on);
        m_doc->setKeepIntermediates(on);
    });
    keep->setChecked(QSettings().value("keepIntermediates", true).toBool());
    m_doc->setKeepIntermediates(keep->isChecked());
}

void MainWindow::selectionChanged(const QStringList& names) {
    const QString node = names.size() == 1 ? names.front() : QString();
    m_parameters->setNode(node);
    m_shaders->setNode(node);
    m_animation->setNode(node);
    m_viewer->followSelection(node);
}

void MainWindow::updateTitle() {
    const QString name =
        m_doc->filePath().isEmpty() ? tr("untitled") : QFileInfo(m_doc->filePath()).fileName();
    setWindowTitle(m_template ? tr("%1[*] (example: Save makes a copy) — Gratin").arg(name)
                              : QString("%1[*] — Gratin").arg(name));
    setWindowModified(m_doc->isModified());
}

bool MainWindow::maybeSave() {
    if (!m_doc->isModified()) return true;
    const QString name =
        m_doc->filePath().isEmpty() ? tr("untitled") : QFileInfo(m_doc->filePath()).fileName();
    const QString question =
        m_template ? tr("%1 is an example: save your changes to a new file?").arg(name)
                   : tr("Save the changes to %1?").arg(name);
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"), question,
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    // The next session opens with the panels where the user left them.
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState(kLayoutVersion));
    rememberViewer();
    event->accept();
}

void MainWindow::newFile() {
    if (maybeSave()) startNewPipeline();
}

void MainWindow::rememberViewer() {
    if (!m_doc->filePath().isEmpty()) rememberViewerState(m_doc->filePath(), m_viewer->state());
}

void MainWindow::showOpenedPipeline() {
    m_viewer->restore(m_doc->filePath().isEmpty() ? std::nullopt
                                                  : rememberedViewerState(m_doc->filePath()));
    m_comparison->resetViewSettings();
}

void MainWindow::startNewPipeline() {
    rememberViewer();
    m_doc->newPipeline();
    showOpenedPipeline();
    m_template = false;
    updateTitle();
    m_doc->graph().setDefaultOutputSize(
        {m_settings.defaultOutputSize.width(), m_settings.defaultOutputSize.height()});
}

void MainWindow::open() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open"), QString(), kOpenFilter);
    if (!path.isEmpty()) openChosenFile(path);
}

void MainWindow::openChosenFile(const QString& path) {
    const QString name = QFileInfo(path).fileName();
    const bool pipeline = path.endsWith(".gratin", Qt::CaseInsensitive);
    if (!pipeline && !m_doc->readersOf(path).empty()) {
        QMessageBox box(QMessageBox::Question, tr("Open %1").arg(name),
                        tr("%1 is a data file, not a pipeline. Add the nodes that show it to this "
                           "pipeline, or start a new pipeline with them?")
                            .arg(name),
                        QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, this);
        box.button(QMessageBox::Yes)->setText(tr("Add to this pipeline"));
        box.button(QMessageBox::No)->setText(tr("New pipeline"));
        box.setDefaultButton(QMessageBox::Yes);
        const int answer = box.exec();
        if (answer == QMessageBox::Cancel) return;
        // Which node first: cancelling that question must not have replaced the pipeline.
        const std::optional<DataFileReader> reader = m_view->chooseReader(path);
        if (!reader || (answer == QMessageBox::No && !maybeSave())) return;
        if (answer == QMessageBox::No) startNewPipeline();
        m_view->addDataFile(path, *reader, m_view->placementPoint());  // selected, so shown
        return;
    }
    if (!maybeSave()) return;
    if (openFile(path)) return;
    QMessageBox::warning(this, tr("Cannot open %1").arg(name),
                         m_lastOpenError + tr("\n\nGratin opens pipelines (.gratin files). Images, "
                                              "meshes, volumes and terrains are opened by the "
                                              "nodes that read them: open one, or drop it on the "
                                              "graph."));
}

bool MainWindow::openFile(const QString& path) {
    try {
        rememberViewer();
        m_doc->open(path);
        showOpenedPipeline();
        m_template = isTemplateFile(m_doc->filePath());
        updateTitle();
        addRecent(m_doc->filePath());
        m_view->frameAll();
        report(tr("opened %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        const QString message = tr("cannot open %1: %2").arg(path, QString::fromUtf8(e.what()));
        m_log->append(LogLevel::Error, message);
        m_lastOpenError = message;
        return false;
    }
}

bool MainWindow::saveFile(const QString& path) {
    try {
        m_doc->save(path);
        rememberViewer();
        m_template = false;  // saved where the user chose: theirs now
        updateTitle();
        addRecent(m_doc->filePath());
        report(tr("saved %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        const QString message = tr("cannot save %1: %2").arg(path, QString::fromUtf8(e.what()));
        m_log->append(LogLevel::Error, message);
        QMessageBox::critical(this, tr("Save failed"), message);
        return false;
    }
}

bool MainWindow::save() {
    return m_doc->filePath().isEmpty() || m_template ? saveAs() : saveFile(m_doc->filePath());
}

bool MainWindow::saveAs() {
    // A template's copy is offered in the home folder, not beside the example.
    const QString suggested = m_template
                                  ? QDir::home().filePath(QFileInfo(m_doc->filePath()).fileName())
                                  : m_doc->filePath();
    QString path = QFileDialog::getSaveFileName(this, tr("Save pipeline"), suggested, kFileFilter);
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += ".gratin";
    return saveFile(path);
}

void MainWindow::addRecent(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value("recentFiles").toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecent) recent.removeLast();
    settings.setValue("recentFiles", recent);
    fillRecentMenu();
}

void MainWindow::fillRecentMenu() {
    if (!m_recentMenu) return;
    m_recentMenu->clear();
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    for (const QString& path : recent)
        m_recentMenu->addAction(path, this, [this, path] {
            if (maybeSave()) openFile(path);
        });
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::askAboutRefusedWrites() {
    for (const RefusedWrite& refused : takeRefusedWrites()) {
        const QString folder = QString::fromStdString(refused.folder);
        if (m_declinedWriteFolders.contains(folder)) continue;
        const auto answer = QMessageBox::question(
            this, tr("Write outside the pipeline's folder?"),
            tr("Node '%1' would write %2, outside the folder of the pipeline. A pipeline from "
               "elsewhere could write anywhere, so that is refused unless you allow it.\n\n"
               "Allow pipelines to write inside %3 until Gratin closes?")
                .arg(QString::fromStdString(refused.node), QString::fromStdString(refused.path),
                     folder),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            m_declinedWriteFolders.insert(folder);
            continue;
        }
        allowWritesInside(refused.folder);
        m_doc->runAgain(QString::fromStdString(refused.node));
    }
}

void MainWindow::offerRecovery() {
    for (const Recovery& r : Autosave::pending()) {
        const QString what = r.originalPath.isEmpty() ? tr("an unsaved pipeline") : r.originalPath;
        // A node that ran too long may be why the session ended: it is not run again at once.
        const QString running =
            r.running ? tr("\n\nIt was evaluating node '%1' for more than %2 s when it ended: "
                           "automatic updates stay off until you turn them on again, so that "
                           "you can fix that node first.")
                            .arg(QString::fromStdString(r.running->node))
                            .arg(r.running->seconds)
                      : QString();
        const auto answer = QMessageBox::question(
            this, tr("Recover unsaved work"),
            tr("Gratin did not close properly. Recover the changes to %1 autosaved at %2?")
                    .arg(what, r.savedAt.toString()) +
                running,
            QMessageBox::Yes | QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            Autosave::discard(r);
            continue;
        }
        QFile file(r.autosaveFile);
        try {
            if (!file.open(QIODevice::ReadOnly))
                throw Error("cannot read " + r.autosaveFile.toStdString());
            const std::string text = file.readAll().toStdString();
            if (r.running) m_doc->setAutoUpdate(false);  // before the open evaluates it
            try {
                m_doc->openText(text, r.originalPath);
            } catch (const Error&) {
                if (r.running) m_doc->setAutoUpdate(true);
                throw;
            }
        } catch (const Error& e) {
            // The autosave stays for another try (a plugin that is missing now, say).
            m_log->append(LogLevel::Error,
                          tr("cannot recover %1: %2").arg(what, QString::fromUtf8(e.what())));
            continue;
        }
        // This session's autosave holds the work before the old file goes.
        m_autosave->saveNow();
        Autosave::discard(r);
        report(tr("recovered %1").arg(what));
        return;  // one pipeline per window; the others are offered at the next start
    }
}

void MainWindow::showComparison() {
    m_comparison->showDifferentOutputs(m_viewer->viewedNodes());
    m_comparisonDock->show();
    m_comparisonDock->raise();
}

void MainWindow::compareVariants(const QString& node, const QString& parameter,
                                 const QStringList& values) {
    QStringList copies;
    tryEdit([&] { copies = m_doc->addVariants(node, parameter, values.mid(0, 3)); });
    if (copies.isEmpty()) return;
    m_comparison->setMode(ComparisonPanel::Mode::Grid);
    m_comparison->setViewCount(int(copies.size()) + 1);
    const QStringList shown = QStringList{node} + copies;
    for (int i = 0; i < shown.size() && i < m_comparison->selectors().size(); ++i)
        m_comparison->selectors()[i]->setSource({shown[i], 0});
    showComparison();
}

void MainWindow::compareVariantsOfSelection() {
    const QStringList selected = m_scene->selectedNodes();
    Node* node = selected.size() == 1 ? m_doc->node(selected.front()) : nullptr;
    if (!node || node->parameters().size() == 0) {
        statusBar()->showMessage(tr("Compare variants: select one node that has parameters"), 5000);
        return;
    }
    QStringList names;
    for (std::size_t i = 0; i < node->parameters().size(); ++i)
        names << QString::fromStdString(node->parameters()[i].name());
    bool ok = false;
    const QString parameter =
        QInputDialog::getItem(this, tr("Compare variants"),
                              tr("Parameter of %1:").arg(selected.front()), names, 0, false, &ok);
    if (!ok) return;
    // Found again: the dialog's loop let the engine thread have the pipeline meanwhile.
    node = m_doc->node(selected.front());
    const Parameter* p = node ? node->parameters().find(parameter.toStdString()) : nullptr;
    if (!p) return;
    const double lo = p->minimum(), hi = p->maximum();
    const QString suggested = QStringLiteral("%1, %2, %3").arg(lo).arg((lo + hi) / 2).arg(hi);
    const QString text = QInputDialog::getText(
        this, tr("Compare variants"),
        tr("Values of %1 (up to three, separated by commas; a vector's components by spaces):")
            .arg(parameter),
        QLineEdit::Normal, suggested, &ok);
    if (!ok) return;
    QStringList values;
    for (const QString& value : text.split(',', Qt::SkipEmptyParts)) values << value.trimmed();
    compareVariants(selected.front(), parameter, values);
}

void MainWindow::copySelection() {
    const QStringList names = m_scene->selectedNodes();
    if (names.isEmpty()) return;
    tryEdit(
        [&] { QApplication::clipboard()->setText(QString::fromStdString(m_doc->copy(names))); });
}

void MainWindow::cutSelection() {
    const QString before = QApplication::clipboard()->text();
    copySelection();
    if (QApplication::clipboard()->text() != before || m_scene->selectedNodes().isEmpty())
        deleteSelection();  // only what reached the clipboard
}

void MainWindow::pasteClipboard() {
    tryEdit([&] {
        const QStringList pasted =
            m_doc->paste(QApplication::clipboard()->text().toStdString(), QPointF(40, 40));
        m_scene->selectNodes(pasted);
    });
}

void MainWindow::deleteSelection() {
    tryEdit([&] {
        if (!m_scene->selectedNodes().isEmpty()) {
            m_doc->removeNodes(m_scene->selectedNodes());
            return;
        }
        QList<QPair<QString, int>> inputs;
        for (EdgeItem* e : m_scene->selectedEdges())
            inputs.append({e->to()->nodeName(), e->to()->index()});
        m_doc->disconnectInputs(inputs);
    });
}

void MainWindow::groupSelection() {
    tryEdit([&] { m_scene->selectNodes({m_doc->groupNodes(m_scene->selectedNodes())}); });
}

void MainWindow::ungroupSelection() {
    tryEdit([&] {
        QStringList restored;
        for (const QString& name : m_scene->selectedNodes())
            if (dynamic_cast<GroupNode*>(m_doc->node(name))) restored << m_doc->ungroupNode(name);
        m_scene->selectNodes(restored);
    });
}

void MainWindow::newGenericNode() {
    GenericNodeDialog dialog(*m_registry, m_settings.glslVersion.toStdString(), this);
    if (dialog.exec() != QDialog::Accepted) return;
    std::unique_ptr<Node> node = dialog.takeNode();
    if (!node) return;
    tryEdit(
        [&] { m_scene->selectNodes({m_doc->addNode(std::move(node), m_view->placementPoint())}); });
}

void MainWindow::exportSelection() {
    const QStringList selected = m_scene->selectedNodes();
    if (selected.size() != 1) {
        report(tr("select one group or generic node to export it as a node type"));
        return;
    }
    const QStringList dirs = m_settings.nodeDirectories;
    const QString directory =
        dirs.isEmpty()
            ? QFileInfo(QString::fromStdString(NodeLibrary::settingsFile())).absolutePath() +
                  "/nodes"
            : dirs.front();
    NodeExportDialog dialog(selected.front(), directory, this);
    if (dialog.exec() == QDialog::Accepted)
        exportNode(selected.front(), dialog.info(), dialog.path());
}

bool MainWindow::exportNode(const QString& node, const NodeTypeInfo& info, const QString& path) {
    Node* n = m_doc->node(node);
    if (!n) return false;
    try {
        QDir().mkpath(QFileInfo(path).absolutePath());
        saveNodeFile(*n, info, path.toStdString());
    } catch (const std::exception& e) {
        report(tr("cannot export %1: %2").arg(node, QString::fromUtf8(e.what())));
        return false;
    }
    report(tr("exported %1 as %2 v%3 to %4")
               .arg(node, QString::fromStdString(info.id))
               .arg(info.version)
               .arg(path));
    const QString dir = QFileInfo(path).absolutePath();
    bool inLibrary = false;
    for (const std::string& d : NodeLibrary::searchPath())
        inLibrary = inLibrary || QFileInfo(QString::fromStdString(d)).absoluteFilePath() == dir;
    if (inLibrary)
        reloadLibrary();
    else
        report(
            tr("%1 is not a node directory: add it in Preferences to use the new type").arg(dir));
    return true;
}

void MainWindow::reloadLibrary() {
    std::unique_ptr<NodeRegistry> fresh = m_loadTypes();
    try {
        m_doc->setRegistry(*fresh);
    } catch (const Error& e) {
        report(tr("the pipeline does not load with the reloaded library (%1); kept the old one")
                   .arg(QString::fromUtf8(e.what())));
        return;
    }
    m_library->setRegistry(*fresh);
    m_registry = std::move(fresh);  // the old types die after the nodes made from them
    report(tr("node library reloaded: %1 types").arg(m_registry->handles().size()));
}

void MainWindow::editSettings() {
    SettingsDialog dialog(m_settings, this);
    if (dialog.exec() != QDialog::Accepted) return;
    m_settings = dialog.settings();
    m_settings.save();
}

}  // namespace gratin::workbench
