// Qt Test suite of the workbench: drives the real widgets under a display (Xvfb in ctest).
#include <signal.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QCompleter>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QUrl>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "Application.h"
#include "MainWindow.h"
#include "document/Autosave.h"
#include "document/Document.h"
#include "document/EngineThread.h"
#include "document/GpuContext.h"
#include "graph/GraphItems.h"
#include "graph/GraphScene.h"
#include "graph/GraphView.h"
#include "graph/NodeLibraryPanel.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/generic/GenericMeshNode.h"
#include "gratin/engine/generic/GenericNode.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/gl/Program.h"
#include "gratin/engine/gl/TextureMemory.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/BuiltinNodes.h"
#include "gratin/nodes/Provenance.h"
#include "gratin/nodes/TransferFunctionNode.h"
#include "gratin/readers/ReadCount.h"
#include "panels/AnimationPanel.h"
#include "panels/CodeEditor.h"
#include "panels/CurveEditor.h"
#include "panels/GenericNodeDialog.h"
#include "panels/LogPanel.h"
#include "panels/NodeSettingsEditor.h"
#include "panels/ParameterPanel.h"
#include "panels/ShaderPanel.h"
#include "panels/TransferFunctionEditor.h"
#include "viewer/ComparisonPanel.h"
#include "viewer/ViewControls.h"
#include "viewer/ViewSettings.h"
#include "viewer/ViewerPanel.h"
#include "viewer/ViewerWidget.h"

using namespace gratin;
using namespace gratin::workbench;

namespace {

const QString kExamples = GRATIN_EXAMPLES_DIR "/pipelines/";

std::unique_ptr<NodeRegistry> loadTypes() {
    LibraryReport report;
    return nodes::loadNodeTypes(report);
}

/** The text of the last message box answered by answerNextMessageBox(). */
QString lastAnsweredMessage;

/** Clicks @p button of the next message box as soon as it is open (looked for every 20 ms,
 *  however late it comes; given up after 30 s, when the test's own timeout is near). */
void answerNextMessageBox(QMessageBox::StandardButton button) {
    auto* poll = new QTimer;
    auto* clock = new QElapsedTimer;
    clock->start();
    QObject::connect(poll, &QTimer::timeout, [poll, clock, button] {
        bool answered = false;
        for (QWidget* w : QApplication::topLevelWidgets()) {
            auto* box = qobject_cast<QMessageBox*>(w);
            if (answered || !box || !box->isVisible() || !box->button(button)) continue;
            lastAnsweredMessage = box->text();
            box->button(button)->click();
            answered = true;
        }
        if (answered || clock->elapsed() > 30000) {
            poll->stop();
            poll->deleteLater();
            delete clock;
        }
    });
    poll->start(20);
}

const char* kEditedCode =
    "// edited before the kill\nvoid main() { blended = texture(a, texcoord).bgra; }\n";

/** The killed process of anEditSurvivesAKill9 (GRATIN_EDIT_AND_WAIT=1): the workbench opens
 *  blend, edits a parameter and the code (each autosaved before it runs), says READY once the
 *  autosave holds both, and waits to be killed. */
int editAndWait(GpuContext& gpu) {
    MainWindow w(gpu, loadTypes);
    w.resize(1000, 700);
    if (!w.openFile(kExamples + "blend.gratin")) return 3;
    w.show();
    Document& doc = w.document();
    doc.setParameter("blend", "amount", {0.875});
    doc.setSource("blend", gl::ShaderStage::Fragment, kEditedCode);
    const QString autosave = w.autosave().file();
    const bool saved = QTest::qWaitFor(
        [&] {
            QFile file(autosave);
            const QByteArray text = file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
            return text.contains("edited before the kill") && text.contains("0.875");
        },
        20000);
    if (!saved) return 4;
    std::printf("READY\n");
    std::fflush(stdout);
    return QApplication::exec();  // until SIGKILL
}

}  // namespace

class WorkbenchTest : public QObject {
    Q_OBJECT

public:
    explicit WorkbenchTest(GpuContext& gpu) : m_gpu(gpu) {}

private:
    std::unique_ptr<MainWindow> window(const QString& pipeline = {}) {
        auto w = std::make_unique<MainWindow>(m_gpu, loadTypes);
        w->resize(1400, 900);
        if (!pipeline.isEmpty()) {
            if (!w->openFile(pipeline)) qFatal("cannot open %s", qPrintable(pipeline));
        }
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get())) qFatal("window not exposed");
        settle();
        return w;
    }

    /** Lets what an action queued run to its end: the events it posted, the evaluation it
     *  requested (waited for as such, failing the test after 10 s), the repaints that follow. No
     *  fixed delay: it returns as soon as nothing is pending. The test's own code held the
     *  engine (it called the document outside any event): it lets go first, as the event loop
     *  does before it sleeps. */
    static void settle() {
        EngineThread::letGoAll();
        const auto pending = [] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* main = qobject_cast<MainWindow*>(w);
                    main && main->document().evaluationPending())
                    return true;
            return false;
        };
        QCoreApplication::processEvents();
        if (!QTest::qWaitFor([&] { return !pending(); }, 10000))
            QFAIL("an evaluation still pending after 10 s");
        QCoreApplication::sendPostedEvents();  // the repaints that follow an evaluation
        QCoreApplication::processEvents();
    }

    static QImage viewerImage(MainWindow& w) { return w.viewer().viewer()->grabFramebuffer(); }

    static QPoint viewPoint(MainWindow& w, QGraphicsItem* item) {
        return w.graphView().mapFromScene(item->scenePos());
    }

    /** Drags from one port to another in the pipeline view, as a user does. */
    static void dragBetween(MainWindow& w, PortItem* from, PortItem* to) {
        QWidget* viewport = w.graphView().viewport();
        const QPoint a = viewPoint(w, from), b = viewPoint(w, to);
        QTest::mousePress(viewport, Qt::LeftButton, {}, a);
        QTest::mouseMove(viewport, (a + b) / 2);
        QTest::mouseMove(viewport, b);
        QTest::mouseRelease(viewport, Qt::LeftButton, {}, b);
        settle();
    }

    static void addFromLibrary(MainWindow& w, const char* id) {
        QTreeWidget* tree = w.library().tree();
        QTreeWidgetItem* item = w.library().itemOf(id, 1);
        QVERIFY2(item, id);
        tree->scrollToItem(item);
        const QPoint at = tree->visualItemRect(item).center();
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, at);
        QTest::mouseDClick(tree->viewport(), Qt::LeftButton, {}, at);
        settle();
    }

    GpuContext& m_gpu;

private slots:
    void initTestCase() {
        // Autosaves, recent files and preferences of the tests stay in the build tree.
        QVERIFY(qEnvironmentVariableIsSet("XDG_DATA_HOME"));
        QVERIFY(qEnvironmentVariableIsSet("XDG_CONFIG_HOME"));
        for (const Recovery& r : Autosave::pending()) Autosave::discard(r);
        // Each run starts as a first launch: what an earlier run of the same test remembered
        // (the viewer's state per pipeline) would change what this one sees.
        QSettings().clear();
    }

    void addNodesFromTheLibraryAndConnectByDragging() {
        auto w = window();
        addFromLibrary(*w, "gratin.image.load");
        addFromLibrary(*w, "gratin.filter.gaussian-blur");
        addFromLibrary(*w, "gratin.filter.gaussian-blur");
        Graph& graph = w->document().graph();
        QCOMPARE(int(graph.nodeCount()), 3);
        const QStringList names = [&] {
            QStringList out;
            for (NodeId id : graph.nodeIds()) out << QString::fromStdString(graph.node(id).name());
            return out;
        }();
        // Spread them out so ports do not overlap.
        QHash<QString, QPointF> positions{
            {names[0], {0, 0}}, {names[1], {300, 0}}, {names[2], {600, 0}}};
        w->document().moveNodes(positions);
        w->graphView().frameAll();
        settle();
        // Every edit rebuilds the scene: items are looked up again after each.
        auto item = [&](int i) { return w->scene().nodeItem(names[i]); };
        dragBetween(*w, item(0)->output(0), item(1)->input(0));
        dragBetween(*w, item(1)->output(0), item(2)->input(0));
        QCOMPARE(int(graph.connections().size()), 2);

        // Two inputs: refused, with the reason shown over the view.
        dragBetween(*w, item(1)->input(0), item(2)->input(0));
        QCOMPARE(int(graph.connections().size()), 2);
        QVERIFY(w->graphView().refusal()->isVisible());
        QVERIFY(w->graphView().refusal()->text().contains("two inputs"));
        // A cycle: refused, naming it; the pipeline is unchanged.
        const std::string before = w->document().text();
        dragBetween(*w, item(2)->output(0), item(1)->input(0));
        QVERIFY2(w->graphView().refusal()->text().contains("cycle"),
                 qPrintable(w->graphView().refusal()->text()));
        QCOMPARE(w->document().text(), before);
        // However long, and wherever the port is, the refusal shows whole inside the view.
        QLabel* refusal = w->graphView().refusal();
        QVERIFY(w->graphView().rect().contains(refusal->geometry()));
        QVERIFY(refusal->height() >= refusal->heightForWidth(refusal->width()) ||
                refusal->sizeHint().width() <= refusal->width());

        // Undo takes back the edges, then the nodes.
        w->document().undoStack().undo();  // the second edge
        QCOMPARE(int(w->document().graph().connections().size()), 1);
        while (w->document().undoStack().canUndo()) w->document().undoStack().undo();
        QCOMPARE(int(w->document().graph().nodeCount()), 0);
        w->document().undoStack().setClean();
    }

    /** Issue 6's "done when": Figure 6 from scratch, each step through the widgets a user uses. */
    void buildFigure6FromScratchCompareProbeSaveAndReopen() {
        auto w = window();
        Document& doc = w->document();
        // Two image loaders from the library, their files chosen in the parameter panel.
        addFromLibrary(*w, "gratin.image.load");
        addFromLibrary(*w, "gratin.image.load");
        const QStringList loaders = w->scene().selectedNodes();
        QCOMPARE(int(doc.graph().nodeCount()), 2);
        const char* files[] = {"chelsea-240.png", "coffee-240.png"};
        int i = 0;
        for (NodeId id : doc.graph().nodeIds()) {
            const QString name = QString::fromStdString(doc.graph().node(id).name());
            w->scene().selectNodes({name});
            settle();
            QLineEdit* file = w->parameters().settings()->fileField();
            QVERIFY(file);
            file->setText(QString(GRATIN_SOURCE_DIR "/Testing/Data/") + files[i++]);
            emit file->editingFinished();
            settle();
            QVERIFY2(doc.node(name)->error().empty(), doc.node(name)->error().c_str());
        }
        // The generic node of the dialog, with the ports of Figure 6.
        GenericNodeSpec spec;
        spec.inputs = {"img1", "img2"};
        spec.outputs = {"maxColor"};
        const QString max = doc.addNode(makeGenericNode(doc.registry(), spec), QPointF(300, 60));
        QHash<QString, QPointF> positions;
        const std::vector<NodeId> ids = doc.graph().nodeIds();
        const QString img1 = QString::fromStdString(doc.graph().node(ids[0]).name());
        const QString img2 = QString::fromStdString(doc.graph().node(ids[1]).name());
        positions.insert(img1, {0, 0});
        positions.insert(img2, {0, 240});
        doc.moveNodes(positions);
        w->graphView().frameAll();
        settle();
        // Connect by dragging.
        dragBetween(*w, w->scene().nodeItem(img1)->output(0), w->scene().nodeItem(max)->input(0));
        dragBetween(*w, w->scene().nodeItem(img2)->output(0), w->scene().nodeItem(max)->input(1));
        QCOMPARE(int(doc.graph().connections().size()), 2);
        // Write the shader in the GLSL editor.
        w->scene().selectNodes({max});
        settle();
        CodeEditor* code = w->shaders().editor(gl::ShaderStage::Fragment);
        code->selectAll();
        for (const char* line :
             {"void main() {",
              "    maxColor = max(texture(img1, texcoord), texture(img2, texcoord));", "}"}) {
            QTest::keyClicks(code, line);
            QTest::keyClick(code, Qt::Key_Return);
        }
        auto* generic = dynamic_cast<GenericNode*>(doc.node(max));
        QTRY_COMPARE_WITH_TIMEOUT(
            QString::fromStdString(generic->source(gl::ShaderStage::Fragment)), code->toPlainText(),
            10000);
        settle();
        QVERIFY(generic->hasProgram());
        QVERIFY(code->lineMessages().isEmpty());
        // The same pixels as the bundled Figure 6.
        doc.gpu().makeCurrent();
        const Image built = gl::readbackImage(*doc.texture(max, 0));
        {
            std::unique_ptr<Graph> reference =
                loadPipeline((kExamples + "figure6-max.gratin").toStdString(), doc.registry());
            reference->evaluate();
            const Image expected = gl::readbackImage(*reference->findNode("max")->outputTexture(0));
            QCOMPARE(built.pixels, expected.pixels);
        }
        // A variant: the minimum, pasted beside and edited, compared side by side and probed.
        w->copySelection();
        w->pasteClipboard();
        settle();
        const QString variant = w->scene().selectedNodes().front();
        doc.connectPorts(img1, 0, variant, 0);
        doc.connectPorts(img2, 0, variant, 1);
        doc.setSource(variant, gl::ShaderStage::Fragment,
                      "void main() {\n    maxColor = min(texture(img1, texcoord), texture(img2, "
                      "texcoord));\n}\n");
        settle();
        w->showComparison();
        w->comparison().selectors()[0]->setSource({max, 0});
        w->comparison().selectors()[1]->setSource({variant, 0});
        settle();
        const QList<ViewerWidget*> views = w->comparison().views();
        {  // hover the first view
            const QPointF at = views[0]->rect().center();
            QMouseEvent move(QEvent::MouseMove, at, views[0]->mapToGlobal(at), Qt::NoButton,
                             Qt::NoButton, Qt::NoModifier);
            QApplication::sendEvent(views[0], &move);
        }
        QVERIFY(views[0]->probe() && views[1]->probe());
        QCOMPARE(views[1]->probe()->x, views[0]->probe()->x);
        QCOMPARE(views[1]->probe()->y, views[0]->probe()->y);
        for (int c = 0; c < 3; ++c)
            QVERIFY(views[0]->probe()->value[std::size_t(c)] >=
                    views[1]->probe()->value[std::size_t(c)]);
        QVERIFY(views[0]->grabFramebuffer() != views[1]->grabFramebuffer());
        // Save, reopen: the same pipeline.
        QTemporaryDir dir;
        const QString path = dir.filePath("my-figure6.gratin");
        QVERIFY(w->saveFile(path));
        const std::string saved = doc.text();
        auto reopened = window(path);
        QCOMPARE(reopened->document().text(), saved);
        reopened->document().gpu().makeCurrent();
        QCOMPARE(gl::readbackImage(*reopened->document().texture(max, 0)).pixels, built.pixels);
    }

    /** Issue 17: a node is renamed from its name field, undoably, and stays selected and shown;
     *  a taken or unusable name is refused and the field shows the node's name again. */
    void aNodeIsRenamedFromItsNameFieldUndoably() {
        auto w = window(kExamples + "deferred-shading.gratin");
        Document& doc = w->document();
        w->scene().selectNodes({"lighting"});
        settle();
        auto* name = w->parameters().findChild<QLineEdit*>("nodeName");
        QVERIFY(name && name->isVisible());
        QCOMPARE(name->text(), QString("lighting"));
        const std::size_t edges = doc.graph().connections().size();
        name->setText("key light");
        emit name->editingFinished();
        settle();
        QVERIFY(doc.node("key light") && !doc.node("lighting"));
        QCOMPARE(doc.graph().connections().size(), edges);
        QCOMPARE(w->parameters().node(), QString("key light"));
        QCOMPARE(w->scene().selectedNodes(), QStringList{"key light"});
        QCOMPARE(w->viewer().viewer()->source().node, QString("key light"));
        for (const char* refused : {"gbuffer", "a/b", ""}) {
            name->setText(refused);
            emit name->editingFinished();
            settle();
            QCOMPARE(name->text(), QString("key light"));
            QVERIFY(doc.node("key light"));
        }
        QVERIFY(doc.node("gbuffer"));
        doc.undoStack().undo();
        settle();
        QVERIFY(doc.node("lighting") && !doc.node("key light"));
        doc.undoStack().setClean();
    }

    /** Issue 17: an opened pipeline is shown by its result, not by its first node; selecting a
     *  node then shows it. */
    void theViewerOpensOnThePipelinesResult() {
        auto w = window(kExamples + "relief-map.gratin");
        QCOMPARE(w->viewer().viewer()->source().node, QString("relief"));
        w->scene().selectNodes({"hillshade"});
        settle();
        QCOMPARE(w->viewer().viewer()->source().node, QString("hillshade"));
        QVERIFY(w->openFile(kExamples + "object.gratin"));
        settle();
        QCOMPARE(w->viewer().viewer()->source().node, QString("angel"));
    }

    void aTerrainNodeShowsItsGeoreferencingAndFollowsANewFile() {
        auto w = window(kExamples + "relief-map.gratin");
        w->scene().selectNodes({"dem"});
        settle();
        const QString before = w->parameters().summary();
        QVERIFY2(before.contains("UTM zone 10N") && before.contains("cell 30 x 30 m"),
                 qPrintable(QString(before).replace('\n', " | ")));
        QVERIFY(w->parameters().findChild<QLabel*>("nodeSummary")->isVisible());
        QLineEdit* file = w->parameters().settings()->fileField();
        QVERIFY(file);
        file->setText(QString(GRATIN_SOURCE_DIR "/Testing/Data/elev_vinschgau.tif"));
        emit file->editingFinished();
        settle();
        QVERIFY2(w->parameters().summary().contains("cell 250 x 250 m"),
                 qPrintable(w->parameters().summary().replace('\n', " | ")));
        // The shaded result follows: the relief is now the valley's size.
        QCOMPARE(w->document().node("relief")->outputSize(), (Size{252, 194}));
        w->document().undoStack().undo();
        settle();
        QCOMPARE(w->parameters().summary(), before);
        // Its thumbnail shows the elevations in false colour over their range, not white; the
        // relief made of them is a picture, shown as one.
        const ViewSettings dem = thumbnailSettings(w->document().node("dem")->outputMetadata(0));
        QVERIFY(dem.falseColour);
        QCOMPARE(dem.rangeMin, 682.f);
        QCOMPARE(dem.rangeMax, 2543.f);
        QVERIFY(thumbnailSettings(w->document().node("relief")->outputMetadata(0)) ==
                ViewSettings{});
        QVERIFY(thumbnailSettings(nullptr) == ViewSettings{});
        // The viewer too: the DEM in false colour over its range, the relief with the defaults
        // again; settings the user changed are left alone.
        w->scene().selectNodes({"dem"});
        settle();
        ViewSettingsBar* bar = w->viewer().settingsBar();
        QVERIFY(bar->settings() == dem);
        w->scene().selectNodes({"relief"});
        settle();
        QVERIFY(bar->settings() == ViewSettings{});
        ViewSettings mine;
        mine.exposure = 2.f;
        bar->setSettings(mine);
        w->scene().selectNodes({"dem"});
        settle();
        QVERIFY(bar->settings() == mine);
        // A node that holds nothing to tell shows no empty box.
        w->scene().selectNodes({"relief"});
        settle();
        QVERIFY(w->parameters().summary().isEmpty());
        QVERIFY(!w->parameters().findChild<QLabel*>("nodeSummary")->isVisible());
    }

    void parameterChangeUpdatesTheViewerAndUndoRestoresIt() {
        auto w = window(kExamples + "blend.gratin");
        w->scene().selectNodes({"blend"});
        settle();
        const QImage before = viewerImage(*w);
        ParameterEditor* editor = w->parameters().editor("amount");
        QVERIFY(editor);
        auto* spin = editor->findChild<QDoubleSpinBox*>();
        QVERIFY(spin);
        spin->setValue(0.9);
        settle();
        QCOMPARE(w->document().node("blend")->parameters().at("amount").component(0), 0.9f);
        const QImage after = viewerImage(*w);
        QVERIFY(after != before);
        w->document().undoStack().undo();
        settle();
        QCOMPARE(spin->value(), 0.5);
        QCOMPARE(viewerImage(*w), before);
        w->document().undoStack().setClean();
    }

    /** A chain of @p count image nodes at @p size², node i "pass i", each with a `gain`. */
    static std::string gainChain(const NodeRegistry& registry, int count, int size) {
        Graph graph;
        graph.setDefaultOutputSize({size, size});
        NodeId previous = kNoNode;
        for (int i = 0; i < count; ++i) {
            auto node = registry.create(GenericImageNode::kTypeId, GenericImageNode::kVersion);
            auto& image = dynamic_cast<GenericImageNode&>(*node);
            image.setPortNames(
                i == 0 ? std::vector<std::string>{} : std::vector<std::string>{"src"}, {"o"});
            Parameter gain("gain", ParameterType::Float);
            gain.setDefault({1.0});
            image.addUserParameter(gain);
            image.setSource(gl::ShaderStage::Fragment,
                            i == 0 ? "void main() { o = gain * vec4(texcoord, 0.5, 1.0); }\n"
                                   : "void main() { o = gain * sqrt(texture(src, texcoord)); }\n");
            const NodeId id = graph.addNode(std::move(node), "pass " + std::to_string(i));
            if (i > 0) graph.connect(previous, 0, id, 0);
            previous = id;
        }
        return serializePipeline(graph);
    }

    /** Opens gainChain(@p passes, 512) in @p w, its last node in the viewer; returns its name. */
    static QString openChainViewingItsEnd(MainWindow& w, int passes) {
        const QString last = QString("pass %1").arg(passes - 1);
        w.document().openText(gainChain(w.document().registry(), passes, 512), "");
        w.viewer().viewer()->setSource({last, 0});
        settle();
        return last;
    }

    /** How long the engine thread takes to evaluate the chain open in @p w again from its
     *  first node: what the threading tests scale their waits by (llvmpipe or a GPU). */
    static std::chrono::microseconds wholeChainTime(MainWindow& w) {
        Document& doc = w.document();
        doc.setParameter("pass 0", "gain", {0.999});
        settle();
        return std::chrono::microseconds(std::lround(doc.lastEvaluationMilliseconds() * 1e3));
    }

    /** What the document shows of @p node is the engine's own render of the pipeline's text. */
    static void compareWithTheEnginesRender(Document& doc, const QString& node) {
        doc.gpu().makeCurrent();
        const Image shown = gl::readbackImage(*doc.texture(node, 0));
        std::unique_ptr<Graph> reference = parsePipeline(doc.text(), doc.registry());
        reference->evaluate();
        QCOMPARE(
            shown.pixels,
            gl::readbackImage(*reference->findNode(node.toStdString())->outputTexture(0)).pixels);
    }

    void fastSliderEditsEndOnTheEnginesRenderOfTheLastValue() {
        auto w = window();
        Document& doc = w->document();
        const QString last = openChainViewingItsEnd(*w, 24);
        w->scene().selectNodes({"pass 0"});
        settle();
        auto* spin = w->parameters().editor("gain")->findChild<QDoubleSpinBox*>();
        QVERIFY(spin);
        // A drag: each value its own event, a quarter of an evaluation of the chain apart, so
        // that each edit finds one running (the window's own events, its repaints, wait for
        // the end: they would give the engine thread the time to finish).
        const auto interval = wholeChainTime(*w) / 4;
        int evaluations = 0;
        connect(&doc, &Document::evaluated, this, [&] { ++evaluations; });
        const int stoppedBefore = doc.stoppedEvaluations();
        constexpr int kEdits = 40;
        for (int i = 1; i <= kEdits; ++i) {
            spin->setValue(1.0 - 0.01 * i);
            EngineThread::letGoAll();  // the event handled: the engine thread goes on
            std::this_thread::sleep_for(interval);
        }
        settle();
        QCOMPARE(spin->value(), 1.0 - 0.01 * kEdits);
        QCOMPARE(doc.node("pass 0")->parameters().at("gain").component(0),
                 float(1.0 - 0.01 * kEdits));
        // Latest wins: fewer evaluations ended than edits, and running ones were stopped.
        QVERIFY2(evaluations >= 1 && evaluations < kEdits,
                 qPrintable(QString::number(evaluations)));
        QVERIFY(doc.stoppedEvaluations() > stoppedBefore);
        QVERIFY(!viewerImage(*w).isNull());
        // What the viewer shows is the engine's own render of the last value.
        compareWithTheEnginesRender(doc, last);
        doc.undoStack().setClean();
    }

    void droppedIntermediatesFreeTheirMemoryAndTheViewAndThumbnailsStay() {
        auto w = window();
        Document& doc = w->document();
        constexpr int kPasses = 12;
        const QString last = openChainViewingItsEnd(*w, kPasses);
        const QImage shown = viewerImage(*w);
        const std::size_t kept = gl::liveTextureBytes();
        auto* keep = w->findChild<QAction*>("keepIntermediates");
        QVERIFY(keep && keep->isChecked());
        keep->trigger();
        settle();
        QVERIFY(!doc.keepsIntermediates());
        // Ten of the twelve 4 MiB outputs are gone at least; the view is the same.
        const std::size_t output = 512 * 512 * 16;
        QVERIFY2(gl::liveTextureBytes() + 10 * output <= kept,
                 qPrintable(QString("%1 then %2").arg(kept).arg(gl::liveTextureBytes())));
        QVERIFY(!doc.node("pass 3")->outputTexture(0));
        QCOMPARE(viewerImage(*w), shown);
        for (int i = 0; i < kPasses; ++i) QVERIFY(doc.thumbnail(QString("pass %1").arg(i)));
        // An edit upstream runs the dropped nodes again: the view and their thumbnails follow.
        doc.gpu().makeCurrent();
        const Image before = gl::readbackImage(*doc.thumbnail("pass 5"));
        doc.setParameter("pass 0", "gain", {0.5});
        settle();
        doc.gpu().makeCurrent();
        QVERIFY(gl::readbackImage(*doc.thumbnail("pass 5")).pixels != before.pixels);
        compareWithTheEnginesRender(doc, last);
        // Kept again: every node holds its outputs after the next evaluation.
        keep->trigger();
        settle();
        QVERIFY(doc.node("pass 3")->outputTexture(0));
        QVERIFY(gl::liveTextureBytes() >= kept - output);
        doc.undoStack().setClean();
    }

    /** Closing, or opening another pipeline, while the engine thread evaluates: it stops
     *  between two nodes, and nothing of the old pipeline is drawn or left. */
    void aPipelineClosedWhileItEvaluatesStopsBetweenTwoNodes() {
        const std::size_t before = gl::liveTextureBytes();
        std::chrono::microseconds whole{};
        {
            auto w = window();
            openChainViewingItsEnd(*w, 24);
            whole = wholeChainTime(*w);
            w->document().undoStack().setClean();
        }
        for (int round = 0; round < 2; ++round) {
            auto w = window();
            Document& doc = w->document();
            doc.openText(gainChain(doc.registry(), 24, 512), "");
            EngineThread::letGoAll();
            // A quarter of an evaluation in (the first also compiles): taking the engine stops
            // it between two nodes, before the last.
            std::this_thread::sleep_for(whole / 4);
            QVERIFY(doc.evaluationPending());
            QVERIFY(!doc.node("pass 23")->outputTexture(0));
            EngineThread::letGoAll();
            std::this_thread::sleep_for(whole / 8);
            if (round == 0) {
                doc.undoStack().setClean();
                w.reset();  // the window closed
            } else {
                QVERIFY(w->openFile(kExamples + "blend.gratin"));  // another pipeline instead
                settle();
                QVERIFY(doc.node("blend") && !doc.node("pass 3"));
                QVERIFY(!viewerImage(*w).isNull());
                w.reset();
            }
        }
        m_gpu.makeCurrent();
        QCOMPARE(gl::liveTextureBytes(), before);
    }

    void savedPipelineReopensIdentical() {
        QTemporaryDir dir;
        const QString path = dir.filePath("blend-edited.gratin");
        std::string saved;
        QImage shown;
        {
            auto w = window(kExamples + "blend.gratin");
            w->scene().selectNodes({"blend"});
            w->document().setParameter("blend", "amount", {0.25});
            settle();
            QVERIFY(w->document().isModified());
            QVERIFY(w->saveFile(path));
            QVERIFY(!w->document().isModified());
            saved = w->document().text();
            shown = viewerImage(*w);
        }
        // The images' relative paths were rewritten from the new folder.
        QVERIFY(saved.find("../../Testing") == std::string::npos);
        auto w = window(path);
        w->scene().selectNodes({"blend"});
        settle();
        QCOMPARE(w->document().text(), saved);
        QVERIFY(w->document().node("cat")->error().empty());
        QCOMPARE(viewerImage(*w), shown);
    }

    void compileErrorIsMarkedOnTheRightLineAndTheLastProgramStays() {
        auto w = window(kExamples + "figure6-max.gratin");
        w->scene().selectNodes({"max"});
        settle();
        const QImage before = viewerImage(*w);
        CodeEditor* code = w->shaders().editor(gl::ShaderStage::Fragment);
        QVERIFY(code);
        code->setPlainText(
            "void main() {\n    vec4 a = texture(img1, texcoord);\n    maxColor = a + "
            "undefinedThing;\n}\n");
        EngineThread::letGoAll();  // the edit made: the engine thread evaluates it
        QTRY_VERIFY_WITH_TIMEOUT(code->lineMessages().contains(3), 10000);
        settle();
        QVERIFY2(code->lineMessages().contains(3), "no mark on line 3");
        QCOMPARE(code->lineMessages().size(), 1);
        auto* messages = w->shaders().findChild<QListWidget*>("shaderMessages");
        QVERIFY(messages->count() > 0);
        QVERIFY(messages->item(0)->text().contains("line 3"));
        auto* generic = dynamic_cast<GenericNode*>(w->document().node("max"));
        QVERIFY(generic->hasProgram());
        QCOMPARE(viewerImage(*w), before);  // the last good program still draws
        // The header above is the generated one, read-only.
        QVERIFY(w->shaders().header(gl::ShaderStage::Fragment)->isReadOnly());
        QVERIFY(w->shaders().header(gl::ShaderStage::Fragment)->toPlainText().contains("img1"));
        w->document().undoStack().undo();
        settle();
        QVERIFY(code->lineMessages().isEmpty());
        w->document().undoStack().setClean();
    }

    void probeShowsTheExactTexelAndTheViewerDrawsItsToneMappedValue() {
        auto w = window(kExamples + "figure6-max.gratin");
        w->scene().selectNodes({"max"});
        settle();
        ViewerWidget* viewer = w->viewer().viewer();
        ViewSettings settings;
        settings.exposure = 1.f;
        settings.toneOperator = ToneOperator::Reinhard;
        w->viewer().settingsBar()->setSettings(settings);
        viewer->setView(QPointF(64, 48), 4.0);  // 4 screen pixels per texel
        const QPointF texel(70.5, 50.5);
        viewer->probeAt(texel);
        settle();
        QVERIFY(viewer->probe());
        const ProbeSample probe = *viewer->probe();
        QCOMPARE(probe.x, 70);
        QCOMPARE(probe.y, 50);
        // The probe's value is the texture's, read the slow way for comparison.
        w->document().gpu().makeCurrent();
        const Image image = gl::readbackImage(*w->document().texture("max", 0));
        const std::size_t at =
            (std::size_t(image.height - 1 - 50) * std::size_t(image.width) + 70) * 4;
        for (int c = 0; c < 4; ++c)
            QCOMPARE(probe.value[std::size_t(c)], image.pixels[at + std::size_t(c)]);
        QVERIFY(w->viewer().probeLabel()->text().contains(
            QString::number(double(probe.value[0]), 'g', 7)));
        // What the shader draws there is what toneMap() computes for the probe.
        const QImage shown = viewer->grabFramebuffer();
        const double ratio = viewer->devicePixelRatioF();
        const QPointF widget(viewer->width() / 2.0 + (texel.x() - 64) * 4,
                             viewer->height() / 2.0 - (texel.y() - 48) * 4);
        const QColor pixel = shown.pixelColor((widget * ratio).toPoint());
        const Rgba expected = toneMap(probe.value, settings);
        QVERIFY(std::abs(pixel.redF() - expected[0]) < 2.0 / 255);
        QVERIFY(std::abs(pixel.greenF() - expected[1]) < 2.0 / 255);
        QVERIFY(std::abs(pixel.blueF() - expected[2]) < 2.0 / 255);
    }

    void comparisonViewsShareViewAndProbeAndWipeBetweenTwoOutputs() {
        auto w = window(kExamples + "figure6-max.gratin");
        w->showComparison();
        ComparisonPanel& compare = w->comparison();
        compare.selectors()[0]->setSource({"img1", 0});
        compare.selectors()[1]->setSource({"img2", 0});
        settle();
        QList<ViewerWidget*> views = compare.views();
        QCOMPARE(views.size(), 2);
        views[0]->setView(QPointF(30, 40), 2.5);
        QCOMPARE(views[1]->centre(), QPointF(30, 40));
        QCOMPARE(views[1]->zoom(), 2.5);
        emit views[0]->probeMoved(QPointF(12.5, 7.5));
        QVERIFY(views[1]->probe());
        QCOMPARE(views[1]->probe()->x, 12);
        QCOMPARE(views[1]->probe()->y, 7);
        QVERIFY(compare.probeLabel()->text().contains("img1:"));
        QVERIFY(compare.probeLabel()->text().contains("img2:"));

        compare.setMode(ComparisonPanel::Mode::Wipe);
        settle();
        ViewerWidget* wipe = compare.views().front();
        // The probe reads what is under the cursor: A left of the line, B right of it.
        wipe->setWipePosition(0.5);
        for (const auto& [x, node] :
             {std::pair{wipe->width() * 3 / 4, "img2"}, std::pair{wipe->width() / 4, "img1"}}) {
            // A hover as the widget receives it (QTest::mouseMove may send none in a fresh
            // process whose cursor the X server already has there).
            const QPointF at(x, wipe->height() / 2);
            QMouseEvent hover(QEvent::MouseMove, at, wipe->mapToGlobal(at), Qt::NoButton,
                              Qt::NoButton, Qt::NoModifier);
            QApplication::sendEvent(wipe, &hover);
            QVERIFY(wipe->probe().has_value());
            QCOMPARE(wipe->probe()->source.node, QString(node));
            QCOMPARE(wipe->probe()->value, gl::readbackTexel(*w->document().texture(node, 0),
                                                             wipe->probe()->x, wipe->probe()->y));
            QVERIFY(compare.probeLabel()->text().startsWith(QString(node) + ":"));
        }
        wipe->setWipePosition(1.0);
        const QImage onlyA = wipe->grabFramebuffer();
        wipe->setWipePosition(0.0);
        const QImage onlyB = wipe->grabFramebuffer();
        QVERIFY(onlyA != onlyB);
        wipe->setWipeSource({});
        wipe->setSource({"img2", 0});
        const QImage b = wipe->grabFramebuffer();
        // Same texels; the wipe line and labels are drawn over, so compare away from them.
        const QRect inside(wipe->width() / 4, wipe->height() / 4, wipe->width() / 2,
                           wipe->height() / 2);
        QCOMPARE(onlyB.copy(inside), b.copy(inside));
    }

    void aNodeIsRenamedByDoubleClickingItsTitle() {
        auto w = window(kExamples + "deferred-shading.gratin");
        Document& doc = w->document();
        QWidget* viewport = w->graphView().viewport();
        auto titleOf = [&](const QString& name) {
            return w->graphView().mapFromScene(
                w->scene().nodeItem(name)->mapToScene(QPointF(40, 10)));
        };
        QTest::mouseDClick(viewport, Qt::LeftButton, {}, titleOf("lighting"));
        settle();
        auto* box = viewport->findChild<QLineEdit*>("renameNode");
        QVERIFY(box);
        QVERIFY(box->isVisible());
        QCOMPARE(box->text(), QString("lighting"));
        QTest::keyClicks(box, "key light");  // the name is selected: typing replaces it
        QTest::keyClick(box, Qt::Key_Return);
        settle();
        QVERIFY(doc.node("key light") && !doc.node("lighting"));
        QCOMPARE(w->scene().selectedNodes(), QStringList{"key light"});
        // A name taken is refused, saying why; Escape leaves the name as it is.
        QTest::mouseDClick(viewport, Qt::LeftButton, {}, titleOf("key light"));
        box = viewport->findChild<QLineEdit*>("renameNode");
        QVERIFY(box);
        box->setText("gbuffer");
        QTest::keyClick(box, Qt::Key_Return);
        settle();
        QVERIFY(doc.node("key light") && doc.node("gbuffer"));
        QVERIFY(w->graphView().refusal()->text().contains("cannot rename key light"));
        QTest::mouseDClick(viewport, Qt::LeftButton, {}, titleOf("key light"));
        box = viewport->findChild<QLineEdit*>("renameNode");
        QVERIFY(box);
        box->setText("other");
        QTest::keyClick(box, Qt::Key_Escape);
        QTRY_VERIFY(!viewport->findChild<QLineEdit*>("renameNode"));
        QVERIFY(doc.node("key light") && !doc.node("other"));
        // Below the title, a double click shows the node instead.
        QTest::mouseDClick(viewport, Qt::LeftButton, {},
                           w->graphView().mapFromScene(
                               w->scene().nodeItem("gbuffer")->mapToScene(QPointF(80, 90))));
        settle();
        QVERIFY(!viewport->findChild<QLineEdit*>("renameNode"));
        QCOMPARE(w->viewer().selector()->source().node, QString("gbuffer"));
        doc.undoStack().undo();
        settle();
        QVERIFY(doc.node("lighting"));
        doc.undoStack().setClean();
    }

    /** Issue 17's stranger: open a mesh, see it shaded, rename, compare two variants, save —
     *  with the widgets a user touches, and nothing read from the docs. */
    void aStrangersFirstSessionFromAMeshToASavedComparison() {
        QSettings().remove("window/state");
        auto w = window();
        Document& doc = w->document();
        // The mesh dropped on the pipeline: shaded and shown at once.
        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(GRATIN_SOURCE_DIR "/Testing/Data/Angel_decimated.vtp")});
        QWidget* viewport = w->graphView().viewport();
        QDragEnterEvent enter(QPoint(80, 80), Qt::CopyAction, &data, Qt::LeftButton,
                              Qt::NoModifier);
        QApplication::sendEvent(viewport, &enter);
        QDropEvent drop(QPointF(80, 80), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &drop);
        settle();
        QCOMPARE(w->viewer().selector()->source().node, QString("shading"));
        QVERIFY(!doc.drewNothing("mesh"));
        const QImage shown = viewerImage(*w);
        QVERIFY(shown.pixelColor(shown.width() / 2, shown.height() / 2) != QColor(41, 41, 43));
        // Renamed on its title.
        const QPoint title = w->graphView().mapFromScene(
            w->scene().nodeItem("shading")->mapToScene(QPointF(40, 10)));
        QTest::mouseDClick(viewport, Qt::LeftButton, {}, title);
        auto* box = viewport->findChild<QLineEdit*>("renameNode");
        QVERIFY(box);
        QTest::keyClicks(box, "clay");
        QTest::keyClick(box, Qt::Key_Return);
        settle();
        QVERIFY(doc.node("clay"));
        // Two variants of its colour, side by side with it.
        w->compareVariants("clay", "colour", {"0.9 0.3 0.2 1", "0.2 0.5 0.9 1"});
        settle();
        const QList<ViewerWidget*> views = w->comparison().views();
        QCOMPARE(int(views.size()), 3);
        QVERIFY(views[0]->grabFramebuffer() != views[1]->grabFramebuffer());
        QVERIFY(views[1]->grabFramebuffer() != views[2]->grabFramebuffer());
        // Saved, and opened again as it was.
        QTemporaryDir dir;
        const QString file = dir.filePath("statue.gratin");
        QVERIFY(w->saveFile(file));
        auto again = window(file);
        QVERIFY(again->document().node("clay"));
        QCOMPARE(int(again->document().graph().nodeCount()), 4);
        QCOMPARE(again->viewer().selector()->source().node, w->viewer().selector()->source().node);
    }

    void theLayoutGivesRoomToTheCodeTheGraphAndTheProbe() {
        // GRATIN_SCREENSHOT_DIR=DIR writes each size's window there (the docs' screenshots).
        const QString shots = qEnvironmentVariable("GRATIN_SCREENSHOT_DIR");
        for (const QSize size : {QSize(1280, 800), QSize(1500, 900), QSize(1920, 1080)}) {
            QSettings().remove("window/state");  // the default layout, not the last test's
            auto w = std::make_unique<MainWindow>(m_gpu, loadTypes);
            QVERIFY(w->openFile(kExamples + "statue-matcap.gratin"));
            w->resize(size);
            w->show();
            QVERIFY(QTest::qWaitForWindowExposed(w.get()));
            settle();
            QCOMPARE(w->size(), size);
            const QString at = QString("at %1x%2").arg(size.width()).arg(size.height());
            // Every node and port of the pipeline in sight.
            GraphView& view = w->graphView();
            const QRectF visible = view.mapToScene(view.viewport()->rect()).boundingRect();
            for (const QString& name : {"clay", "statue", "matcap", "radianceScaling", "sheet"})
                QVERIFY2(visible.contains(w->scene().nodeItem(name)->sceneBoundingRect()),
                         qPrintable(name + " out of sight " + at));
            // The timeline is one row while nothing is animated; Curves opens the editor.
            auto* animation = w->findChild<QDockWidget*>("Animation");
            QVERIFY2(animation->height() < 60, qPrintable(at));
            w->animation().findChild<QToolButton*>("curves")->click();
            settle();
            QVERIFY2(animation->height() > 150, qPrintable(at));
            QVERIFY(w->animation().curveEditor()->isVisible());
            w->animation().findChild<QToolButton*>("curves")->click();
            settle();
            QVERIFY2(animation->height() < 60, qPrintable(at));
            // A probe's text, however long, leaves the docks' widths alone.
            QDockWidget* viewer = w->findChild<QDockWidget*>("Viewer");
            const int viewerWidth = viewer->width();
            w->viewer().viewer()->probeAt(QPointF(250, 200));
            settle();
            QVERIFY(w->viewer().probeLabel()->text().contains("R "));
            QCOMPARE(viewer->width(), viewerWidth);
            QVERIFY2(w->viewer().probeLabel()->height() >= w->viewer().probeLabel()->heightForWidth(
                                                               w->viewer().probeLabel()->width()),
                     qPrintable("the probe's text is cut " + at));
            // The GLSL editor has the room of an editor: 25 lines at 1500x900.
            w->scene().selectNodes({"matcap"});
            w->centre().setCurrentIndex(1);
            settle();
            CodeEditor* code = w->shaders().editor(gl::ShaderStage::Fragment);
            QVERIFY(code && code->isVisible());
            const int lines = code->viewport()->height() / code->fontMetrics().lineSpacing();
            if (size.width() >= 1500) QVERIFY2(lines >= 25, qPrintable(QString::number(lines)));
            if (!shots.isEmpty())
                w->grab().save(QString("%1/workbench-%2x%3.png")
                                   .arg(shots)
                                   .arg(size.width())
                                   .arg(size.height()));
            w->centre().setCurrentIndex(0);
            w->document().undoStack().setClean();
        }
    }

    void theViewersStateIsKeptPerPipeline() {
        ViewSettings dark;
        dark.exposure = -4.f;
        dark.channel = Channel::Red;
        {
            auto w = window(kExamples + "hdr-rings.gratin");
            w->viewer().selector()->setSource({"rings", 0});
            w->viewer().settingsBar()->setSettings(dark);
            w->comparison().findChild<ViewSettingsBar*>()->setSettings(dark);
            settle();
            // The next pipeline opens with the default settings, on its result.
            QVERIFY(w->openFile(kExamples + "figure6-max.gratin"));
            settle();
            QVERIFY(w->viewer().settingsBar()->settings() == ViewSettings{});
            QVERIFY(w->viewer().viewer()->settings() == ViewSettings{});
            QVERIFY(w->comparison().findChild<ViewSettingsBar*>()->settings() == ViewSettings{});
            QCOMPARE(w->viewer().selector()->source().node, QString("max"));
            // Back to the first: its node and settings again.
            QVERIFY(w->openFile(kExamples + "hdr-rings.gratin"));
            settle();
            QVERIFY(w->viewer().settingsBar()->settings() == dark);
            QCOMPARE(w->viewer().selector()->source().node, QString("rings"));
            QVERIFY(w->close());
        }
        // And in the next session.
        auto w = window(kExamples + "hdr-rings.gratin");
        QVERIFY(w->viewer().viewer()->settings() == dark);
        QCOMPARE(w->viewer().selector()->source().node, QString("rings"));
        // A new pipeline starts from the defaults.
        for (QAction* a : w->findChildren<QAction*>())
            if (a->text() == "&New") a->trigger();
        settle();
        QCOMPARE(int(w->document().graph().nodeCount()), 0);
        QVERIFY(w->viewer().settingsBar()->settings() == ViewSettings{});
    }

    void warningsAreShownOnceInTheirOwnColour() {
        auto w = window();
        LogPanel& log = w->log();
        for (int i = 0; i < 3; ++i) {
            log.append(LogLevel::Warning, "shader 'x': unused variable");
            log.append(LogLevel::Error, "node 'x': cannot compile");
        }
        const QString html = log.document()->toHtml();
        QCOMPARE(html.count("unused variable"), 1);
        QCOMPARE(html.count("cannot compile"), 3);
        QVERIFY(html.contains("#e0c060"));  // amber
        QVERIFY(html.contains("#f07060"));  // red
    }

    void compareOpensOnTwoDifferentOutputs() {
        auto w = window(kExamples + "statue-matcap.gratin");
        ComparisonPanel& compare = w->comparison();
        // Both views on the only final node: Compare takes the node viewed now and the one
        // viewed before it.
        for (SourceSelector* s : compare.selectors()) s->setSource({"sheet", 0});
        w->scene().selectNodes({"matcap"});
        settle();
        QCOMPARE(w->viewer().selector()->source().node, QString("matcap"));
        w->showComparison();
        QCOMPARE(compare.selectors()[0]->source().node, QString("matcap"));
        QCOMPARE(compare.selectors()[1]->source().node, QString("sheet"));
        // Two different outputs chosen by the user stay.
        compare.selectors()[1]->setSource({"clay", 0});
        w->showComparison();
        QCOMPARE(compare.selectors()[1]->source().node, QString("clay"));
        // A variant of the node shown (same type, same inputs) comes first.
        const QStringList copies =
            w->document().addVariants("radianceScaling", "enhancement", {"4"});
        QCOMPARE(copies.size(), 1);
        w->scene().selectNodes({"radianceScaling"});
        settle();
        for (SourceSelector* s : compare.selectors()) s->setSource({"radianceScaling", 0});
        w->showComparison();
        QCOMPARE(compare.selectors()[0]->source().node, QString("radianceScaling"));
        QCOMPARE(compare.selectors()[1]->source().node, copies.front());
        w->document().undoStack().setClean();
    }

    void copyPasteGroupUngroupAndUndo() {
        auto w = window(kExamples + "figure6-max.gratin");
        Document& doc = w->document();
        w->document().gpu().makeCurrent();
        const Image result = gl::readbackImage(*doc.texture("max", 0));
        w->scene().selectNodes({"img1", "img2"});
        w->copySelection();
        QVERIFY(QApplication::clipboard()->text().contains("gratin.image.load"));
        w->pasteClipboard();
        settle();
        QCOMPARE(int(doc.graph().nodeCount()), 5);
        // Copies are named after what they copy, not after their kind.
        QStringList pasted = w->scene().selectedNodes();
        pasted.sort();
        QCOMPARE(pasted, (QStringList{"img1 2", "img2 2"}));
        doc.undoStack().undo();
        QCOMPARE(int(doc.graph().nodeCount()), 3);
        // Paste of something that is not a pipeline: a message, nothing changes.
        QApplication::clipboard()->setText("not a pipeline");
        w->pasteClipboard();
        QCOMPARE(int(doc.graph().nodeCount()), 3);

        w->scene().selectNodes({"img1", "img2", "max"});
        w->groupSelection();
        settle();
        QCOMPARE(int(doc.graph().nodeCount()), 1);
        const QString group = w->scene().selectedNodes().front();
        doc.gpu().makeCurrent();
        QVERIFY(doc.node(group + "/max"));
        const Image grouped = gl::readbackImage(*doc.texture(group, 0));
        QCOMPARE(grouped.pixels, result.pixels);
        // Nodes inside the group can be viewed by path.
        auto* sourceNode = w->viewer().selector()->findChild<QComboBox*>("sourceNode");
        QVERIFY(sourceNode->findText(group + "/max") >= 0);
        w->viewer().selector()->setSource({group + "/max", 0});
        QVERIFY(doc.texture(group + "/max", 0));
        w->ungroupSelection();
        settle();
        QCOMPARE(int(doc.graph().nodeCount()), 3);
        doc.undoStack().undo();
        doc.undoStack().undo();
        settle();
        QCOMPARE(int(doc.graph().nodeCount()), 3);
        QVERIFY(doc.node("max"));
        doc.undoStack().setClean();
    }

    void timingsArriveForEveryNode() {
        auto w = window(kExamples + "figure6-max.gratin");
        Document& doc = w->document();
        EngineThread::letGoAll();
        QTRY_VERIFY_WITH_TIMEOUT(doc.timer().pending() == 0, 3000);
        for (NodeId id : doc.graph().nodeIds()) QVERIFY(doc.timer().timing(id));
        auto* table = w->findChild<QTableWidget*>("timings");
        QCOMPARE(table->rowCount(), int(doc.graph().nodeCount()));
        // The median of the recent runs beside the last one, GPU and CPU.
        QCOMPARE(table->columnCount(), 7);
        QVERIFY(table->horizontalHeaderItem(2)->toolTip().contains("median of the last 16"));
        QCOMPARE(table->horizontalHeaderItem(3)->text(), QString("GPU last"));
        // Each node's outputs' texture memory (RGBA32F: 16 bytes a pixel).
        QCOMPARE(table->horizontalHeaderItem(6)->text(), QString("Outputs MiB"));
        for (int row = 0; row < table->rowCount(); ++row) {
            const Node* node = doc.node(table->item(row, 0)->text());
            QVERIFY(node);
            const Size size = node->outputSize();
            QVERIFY(!size.empty());
            QCOMPARE(table->item(row, 6)->data(Qt::UserRole).toDouble(),
                     double(size.width) * size.height * 16 * node->outputCount() / (1 << 20));
        }
    }

    void keyframeToggleAnimatesAParameter() {
        auto w = window(kExamples + "blend.gratin");
        Document& doc = w->document();
        w->scene().selectNodes({"blend"});
        settle();
        ParameterEditor* editor = w->parameters().editor("amount");
        auto* key = editor->findChild<QToolButton*>("key");
        key->click();  // key at frame 0 with 0.5
        doc.setFrame(50);
        settle();
        editor->findChild<QDoubleSpinBox*>()->setValue(1.0);  // an animated parameter: a key at 50
        settle();
        const Parameter& amount = doc.node("blend")->parameters().at("amount");
        QVERIFY(amount.isAnimated());
        QCOMPARE(int(amount.curve(0)->keys().size()), 2);
        doc.setFrame(25);
        settle();
        QCOMPARE(doc.node("blend")->parameters().at("amount").component(0), 0.75);
        QCOMPARE(w->animation().curveEditor()->curve().keys().size(), std::size_t(2));
        QCOMPARE(w->animation().frameSlider()->value(), 25);
        doc.undoStack().setClean();
    }

    void closingAsksBeforeLosingChanges() {
        auto w = window(kExamples + "blend.gratin");
        w->document().setParameter("blend", "amount", {0.1});
        answerNextMessageBox(QMessageBox::Cancel);
        QVERIFY(!w->close());
        QVERIFY(w->isVisible());
        answerNextMessageBox(QMessageBox::Discard);
        QVERIFY(w->close());
        // Closing keeps the panel layout for the next window.
        QVERIFY(!QSettings().value("window/state").toByteArray().isEmpty());
        auto next = window();
        QVERIFY(next->isVisible());
    }

    /** Issue 17: a shipped example opens as a template: Save (even Return in the prompt) goes to
     *  Save As and never overwrites it; the prompt names the file; Save As has Ctrl+Shift+S. */
    void anExampleOpensAsATemplateAndSaveNeverOverwritesIt() {
        const QString example = kExamples + "blend.gratin";
        QFile file(example);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray original = file.readAll();
        file.close();
        auto w = window(example);
        QVERIFY(w->isTemplate());
        QVERIFY(w->windowTitle().contains("example"));
        w->document().setParameter("blend", "amount", {0.3});
        settle();
        // The prompt names the file; its default answer (Return) is Save, which asks for a new
        // file: the dialog is closed without one, and the example is untouched.
        QString asked;
        auto* poll = new QTimer;
        QObject::connect(poll, &QTimer::timeout, [poll, &asked] {
            for (QWidget* top : QApplication::topLevelWidgets()) {
                if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible()) {
                    asked = box->text();
                    QTest::keyClick(box, Qt::Key_Return);
                } else if (auto* dialog = qobject_cast<QFileDialog*>(top);
                           dialog && dialog->isVisible()) {
                    dialog->reject();
                    poll->stop();
                    poll->deleteLater();
                }
            }
        });
        poll->start(20);
        QVERIFY(!w->close());  // the save was not made: the window stays
        QVERIFY2(asked.contains("blend.gratin is an example"), qPrintable(asked));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), original);
        file.close();
        auto* saveAs = w->findChild<QAction*>("saveAs");
        QVERIFY(saveAs && saveAs->shortcuts().contains(QKeySequence("Ctrl+Shift+S")));
        // Saved elsewhere, the pipeline is the user's: no template any more.
        QTemporaryDir dir;
        QVERIFY(w->saveFile(dir.filePath("mine.gratin")));
        QVERIFY(!w->isTemplate());
        QVERIFY(!w->windowTitle().contains("example"));
    }

    void autosaveIsOfferedForRecoveryAfterACrash() {
        QString autosaved;
        {
            auto w = window(kExamples + "blend.gratin");
            w->document().setParameter("blend", "amount", {0.125});
            w->autosave().saveNow();
            autosaved = w->autosave().file();
            QVERIFY(QFile::exists(autosaved));
            // A crash leaves the file of a process that no longer runs.
            const QString crashed = Autosave::directory() + "/999999999.gratin";
            QFile::remove(crashed);
            QVERIFY(QFile::copy(autosaved, crashed));
            QFile::copy(autosaved.chopped(7) + ".origin",
                        Autosave::directory() + "/999999999.origin");
            w->document().undoStack().setClean();
        }
        QVERIFY(!QFile::exists(autosaved));  // a clean exit removes its own autosave
        QCOMPARE(Autosave::pending().size(), 1);
        auto w = window();
        answerNextMessageBox(QMessageBox::Yes);
        w->offerRecovery();
        settle();
        QCOMPARE(w->document().node("blend")->parameters().at("amount").component(0), 0.125);
        QVERIFY(w->document().isModified());
        QVERIFY(w->document().filePath().endsWith("blend.gratin"));
        QVERIFY(Autosave::pending().isEmpty());
        w->document().undoStack().setClean();
    }

    void anEditSurvivesAKill9() {
        // The workbench in a process of its own, killed for real once its edits are made.
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("GRATIN_EDIT_AND_WAIT", "1");
        child.setProcessEnvironment(env);
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(QCoreApplication::applicationFilePath(), {});
        QVERIFY(child.waitForStarted());
        QVERIFY2(QTest::qWaitFor(
                     [&] {
                         child.waitForReadyRead(100);
                         return child.peek(64).contains("READY") ||
                                child.state() == QProcess::NotRunning;
                     },
                     60000),
                 "the workbench did not make its edits");
        QVERIFY2(child.state() == QProcess::Running,
                 qPrintable(QString("it exited with %1").arg(child.exitCode())));
        ::kill(pid_t(child.processId()), SIGKILL);
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        // Started again, the workbench offers the autosave and recovers both edits.
        QCOMPARE(Autosave::pending().size(), 1);
        auto w = window();
        answerNextMessageBox(QMessageBox::Yes);
        w->offerRecovery();
        settle();
        Document& doc = w->document();
        QCOMPARE(doc.node("blend")->parameters().at("amount").component(0), 0.875);
        QCOMPARE(dynamic_cast<GenericNode*>(doc.node("blend"))->source(gl::ShaderStage::Fragment),
                 std::string(kEditedCode));
        QVERIFY(doc.isModified());
        QVERIFY(doc.filePath().endsWith("blend.gratin"));
        QVERIFY(doc.autoUpdate());  // nothing was running past the limit
        doc.undoStack().setClean();
    }

    void aSaverOutsideThePipelinesFolderIsAskedAbout() {
        QTemporaryDir dir;
        QDir(dir.path()).mkpath("work");
        QDir(dir.path()).mkpath("outside");
        const QString pipeline = dir.filePath("work/save.gratin");
        QVERIFY(QFile::copy(kExamples + "save.gratin", pipeline));
        auto w = window(pipeline);
        Document& doc = w->document();
        QVERIFY(QFile::exists(dir.filePath("work/waves-00.png")));  // beside it: no question
        // What the workbench's saver writes can be made again: it names this pipeline.
        const auto recorded = nodes::Provenance::fromText(
            readImageText(dir.filePath("work/waves-00.png").toStdString()));
        QVERIFY(recorded);
        QCOMPARE(QString::fromStdString(recorded->pipelineFile),
                 QFileInfo(pipeline).absoluteFilePath());
        QCOMPARE(recorded->writtenBy, std::string("save"));
        // Outside: refused, then asked about once the evaluation is over; allowed, written.
        answerNextMessageBox(QMessageBox::Yes);
        doc.setSetting("save", "file", "../outside/w-##.png");
        settle();
        QVERIFY(QTest::qWaitFor([&] { return QFile::exists(dir.filePath("outside/w-00.png")); },
                                10000));
        QVERIFY(w->log().toPlainText().contains("refusing to write"));
        doc.undoStack().setClean();
    }

    /** A mesh file dropped on the graph, as a file manager drops it: an object node drawing a
     *  g-buffer and a shading node after it, framed and drawn, in one undo step. */
    void droppingAMeshMakesAShadedObjectInOneUndoStep() {
        auto w = window();
        Document& doc = w->document();
        const QString mesh =
            QFileInfo(GRATIN_SOURCE_DIR "/Testing/Data/Angel_decimated.vtp").absoluteFilePath();
        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(mesh)});
        QWidget* viewport = w->graphView().viewport();
        QDragEnterEvent enter(QPoint(60, 60), Qt::CopyAction, &data, Qt::LeftButton,
                              Qt::NoModifier);
        QApplication::sendEvent(viewport, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(60, 60), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &drop);
        settle();
        Node* object = doc.node("mesh");
        QVERIFY(object);
        QCOMPARE(QString::fromStdString(object->settings().at("mesh").text()), mesh);
        QVERIFY(doc.node("shading"));
        QCOMPARE(doc.undoStack().undoText(), QString("Add Angel_decimated.vtp"));
        // Drawn: the statue's pixels lit, the background transparent.
        const Image shaded = gl::readbackImage(*doc.texture("shading", 0));
        int surface = 0, background = 0;
        for (std::size_t i = 3; i < shaded.pixels.size(); i += 4)
            (shaded.pixels[i] > 0.5f ? surface : background)++;
        QVERIFY2(surface > 100 && background > 100,
                 qPrintable(QString("%1 surface, %2 background").arg(surface).arg(background)));
        doc.undoStack().undo();
        QVERIFY(!doc.node("mesh") && !doc.node("shading"));
        // A file no node reads says so.
        QMimeData text;
        text.setUrls({QUrl::fromLocalFile(GRATIN_SOURCE_DIR "/README.md")});
        QDragEnterEvent enterOther(QPoint(60, 60), Qt::CopyAction, &text, Qt::LeftButton,
                                   Qt::NoModifier);
        QApplication::sendEvent(viewport, &enterOther);
        QDropEvent other(QPointF(60, 60), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &other);
        settle();  // the nodes are added after the drop
        QVERIFY(w->log().toPlainText().contains("no node reads README.md"));
        doc.undoStack().setClean();
    }

    /** File ▸ Open on an image offers to add it; on a file that is not a pipeline it explains
     *  itself in a dialog, and the open pipeline is kept. */
    void openingADataFileOffersItsNodesAndAnythingElseExplainsItself() {
        auto w = window(kExamples + "blend.gratin");
        Document& doc = w->document();
        const QString before = doc.filePath();
        const QString image =
            QFileInfo(GRATIN_SOURCE_DIR "/Testing/Data/chelsea-48.png").absoluteFilePath();
        lastAnsweredMessage.clear();
        answerNextMessageBox(QMessageBox::Yes);
        w->openChosenFile(image);
        QVERIFY(lastAnsweredMessage.contains("chelsea-48.png is a data file, not a pipeline"));
        QCOMPARE(doc.filePath(), before);
        const QStringList selected = w->scene().selectedNodes();
        QCOMPARE(selected.size(), 1);
        const Node* loader = doc.node(selected.front());
        QCOMPARE(loader->typeInfo().id, std::string("gratin.image.load"));
        QCOMPARE(QString::fromStdString(loader->settings().at("file").text()), image);
        doc.undoStack().setClean();  // no unsaved-changes prompt before the next file
        const std::string text = doc.text();
        lastAnsweredMessage.clear();
        answerNextMessageBox(QMessageBox::Ok);
        w->openChosenFile(GRATIN_SOURCE_DIR "/README.md");
        QVERIFY(lastAnsweredMessage.contains("not a Gratin pipeline"));
        QVERIFY(lastAnsweredMessage.contains("drop it on the graph"));
        QCOMPARE(doc.text(), text);
        doc.undoStack().setClean();
    }

    void codeIsAutosavedBeforeItRuns() {
        auto w = window(kExamples + "blend.gratin");
        Document& doc = w->document();
        doc.setSource("blend", gl::ShaderStage::Fragment, kEditedCode);
        QVERIFY(doc.evaluationPending());  // not run yet, and already on disk
        QFile file(w->autosave().file());
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readAll().contains("edited before the kill"));
        file.close();
        settle();
        doc.undoStack().setClean();
    }

    void aNodePastTheEvaluationLimitIsReportedAndNamedForRecovery() {
        QSettings().setValue("evaluationLimitSeconds", 0.1);
        auto w = window(kExamples + "blend.gratin");
        QSettings().remove("evaluationLimitSeconds");
        Document& doc = w->document();
        QCOMPARE(doc.watch().limitSeconds(), 0.1);
        doc.setSizeOverride("blend", Size{256, 256});
        settle();
        // A slow shader; while it runs (the UI thread is held), its name appears beside the
        // autosave, and goes when it ends.
        const QString marker = w->autosave().file().chopped(7) + ".running";
        std::atomic<bool> seen{false}, stop{false};
        std::thread poll([&] {
            while (!stop && !seen) {
                QFile file(marker);
                if (file.open(QIODevice::ReadOnly) && file.readAll().startsWith("blend\n"))
                    seen = true;
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
        });
        doc.setSource("blend", gl::ShaderStage::Fragment,
                      "void main() { vec4 s = vec4(0); for (int i = 0; i < 3000; ++i)\n"
                      "  s += sin(texture(a, texcoord) * float(i)); blended = s; }\n");
        settle();
        stop = true;
        poll.join();
        QVERIFY(seen);
        QVERIFY(!QFile::exists(marker));
        QVERIFY2(w->log().toPlainText().contains(QRegularExpression(
                     "node 'blend' took [0-9.]+ s to evaluate, past the 0.1 s limit")),
                 qPrintable(w->log().toPlainText()));

        // Left behind by a session that ended meanwhile, the marker is named at recovery,
        // and automatic updates stay off.
        const QString crashed = Autosave::directory() + "/999999997.gratin";
        QFile::remove(crashed);
        QVERIFY(QFile::copy(w->autosave().file(), crashed));
        QFile running(Autosave::directory() + "/999999997.running");
        QVERIFY(running.open(QIODevice::WriteOnly));
        running.write("blend\n0.1\n");
        running.close();
        doc.undoStack().setClean();
        w.reset();
        const QList<Recovery> pending = Autosave::pending();
        QCOMPARE(pending.size(), 1);
        QVERIFY(pending.front().running);
        QCOMPARE(pending.front().running->node, std::string("blend"));
        auto again = window();
        answerNextMessageBox(QMessageBox::Yes);
        again->offerRecovery();
        settle();
        QVERIFY(!again->document().autoUpdate());
        QVERIFY(again->document().needsApply());
        QVERIFY(Autosave::pending().isEmpty());
        again->document().undoStack().setClean();
    }

    void reloadUndoAndTimelineKeepWorkTimeAndSavedState() {
        auto w = window(kExamples + "blend.gratin");
        Document& doc = w->document();
        // A library reload keeps unsaved work unsaved.
        doc.setParameter("blend", "amount", {0.3});
        w->library().reloadRequested();
        QVERIFY(doc.isModified());
        QCOMPARE(doc.node("blend")->parameters().at("amount").component(0), 0.3f);
        // Undoing a structural edit does not move the current frame.
        doc.setFrame(30);
        doc.addNode("gratin.generic.image", 1, QPointF(0, 400));
        doc.setFrame(40);
        doc.undoStack().undo();
        QCOMPARE(doc.graph().frame(), 40);
        // Setting the timeline it already has is no edit.
        doc.undoStack().setClean();
        doc.setTimeline(doc.graph().timeline());
        QVERIFY(!doc.isModified());
    }

    void aRecoveryThatFailsKeepsTheAutosave() {
        QDir().mkpath(Autosave::directory());
        const QString crashed = Autosave::directory() + "/999999998.gratin";
        QFile file(crashed);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(
            "<?xml version=\"1.0\"?>\n<gratin format=\"1\">\n  <node type=\"no.such.type\" "
            "version=\"1\" name=\"x\" />\n</gratin>\n");
        file.close();
        auto w = window();
        answerNextMessageBox(QMessageBox::Yes);
        w->offerRecovery();
        settle();
        QVERIFY(QFile::exists(crashed));
        QVERIFY(w->log().toPlainText().contains("cannot recover"));
        QCOMPARE(int(w->document().graph().nodeCount()), 0);
        Autosave::discard(Autosave::pending().front());
    }

    void probeReadsTheShownTexelOfAMipLevel() {
        auto w = window(kExamples + "figure9-minmax.gratin");
        w->viewer().selector()->setSource({"minmax", 1});
        ViewSettings settings = w->viewer().settingsBar()->settings();
        settings.level = 2;
        w->viewer().settingsBar()->setSettings(settings);
        settle();
        ViewerWidget* viewer = w->viewer().viewer();
        const gl::Texture2D* texture = w->document().texture("minmax", 1);
        QVERIFY(texture && texture->levels() > 2);
        const QPointF texel(texture->width() - 0.5, texture->height() - 0.5);  // the top right
        viewer->probeAt(texel);
        QVERIFY(viewer->probe());
        const int w2 = std::max(1, texture->width() >> 2), h2 = std::max(1, texture->height() >> 2);
        QCOMPARE(viewer->probe()->x, w2 - 1);
        QCOMPARE(viewer->probe()->y, h2 - 1);
        w->document().gpu().makeCurrent();
        const Image level = gl::readbackImage(*texture, 2);
        const std::size_t at = std::size_t(w2 - 1) * 4;  // top row of the image = last texel row
        for (int c = 0; c < 4; ++c)
            QCOMPARE(viewer->probe()->value[std::size_t(c)], level.pixels[at + std::size_t(c)]);
    }

    void aBadFileIsReportedAndTheOpenPipelineKept() {
        auto w = window(kExamples + "blend.gratin");
        const std::string before = w->document().text();
        QVERIFY(!w->openFile(GRATIN_SOURCE_DIR "/Testing/Data/Bad/unknown-type.gratin"));
        QCOMPARE(w->document().text(), before);
        QVERIFY(w->log().toPlainText().contains("unknown-type.gratin:"));
        QVERIFY(w->log().errorCount() > 0);
    }

    void libraryIsSearchableAndQuickAddAddsByName() {
        auto w = window();
        w->library().setFilter("blur");
        QVERIFY(!w->library().itemOf("gratin.filter.gaussian-blur", 1)->isHidden());
        QVERIFY(w->library().itemOf("gratin.generic.image", 1)->isHidden());
        // Words in any order, each starting a word of the type ("generic im": Generic/Image).
        w->library().setFilter("im generic");
        QVERIFY(!w->library().itemOf("gratin.generic.image", 1)->isHidden());
        QVERIFY(w->library().itemOf("gratin.filter.gaussian-blur", 1)->isHidden());
        w->library().setFilter("");
        QVERIFY(!w->library().itemOf("gratin.generic.image", 1)->isHidden());

        GraphView& view = w->graphView();
        view.showQuickAdd();
        auto* box = view.findChild<QLineEdit*>("quickAdd");
        QVERIFY(box);
        box->setText("Generic/Ping-pong");
        emit box->returnPressed();
        settle();
        QCOMPARE(int(w->document().graph().nodeCount()), 1);
        QCOMPARE(w->document().graph().node(w->document().graph().nodeIds().front()).typeInfo().id,
                 std::string("gratin.generic.pingpong"));

        // Opened with the cursor in the view's corner: the box, and the node it adds, stay
        // inside the view. The suggestion clicked is the node added.
        QCursor::setPos(
            view.viewport()->mapToGlobal(view.viewport()->rect().bottomRight() - QPoint(3, 3)));
        view.showQuickAdd();
        box = view.findChild<QLineEdit*>("quickAdd");
        QVERIFY(box);
        QVERIFY(view.viewport()->rect().contains(box->geometry()));
        QTest::keyClicks(box, "generic im");
        QAbstractItemView* popup = box->completer()->popup();
        QTRY_VERIFY(popup->isVisible());
        const QModelIndex first = popup->model()->index(0, 0);
        QCOMPARE(first.data().toString(), QString("Generic/Image"));
        QTest::mouseClick(popup->viewport(), Qt::LeftButton, {}, popup->visualRect(first).center());
        settle();
        QCOMPARE(int(w->document().graph().nodeCount()), 2);
        const QStringList added = w->scene().selectedNodes();
        QCOMPARE(added.size(), 1);
        QCOMPARE(w->document().graph().findNode(added.front().toStdString())->typeInfo().id,
                 std::string("gratin.generic.image"));
        const QRectF visible = view.mapToScene(view.viewport()->rect()).boundingRect();
        QVERIFY2(
            visible.contains(
                w->scene().nodeItem(added.front())->sceneBoundingRect().adjusted(2, 2, -2, -2)),
            "the node added is out of sight");

        // A type dragged from the library and dropped on the pipeline.
        QMimeData mime;
        mime.setData(kNodeTypeMime, "gratin.filter.fft\n1");
        const QPoint at = w->graphView().viewport()->rect().center();
        QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(w->graphView().viewport(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(w->graphView().viewport(), &drop);
        settle();
        QCOMPARE(int(w->document().graph().nodeCount()), 3);
        QCOMPARE(w->scene().selectedNodes().size(), 1);
        w->document().undoStack().setClean();
    }

    void genericNodeDialogCreatesTheNodeItDescribes() {
        auto w = window();
        GenericNodeDialog dialog(w->document().registry(), "450 core");
        dialog.findChild<QLineEdit*>("inputs")->setText("a, b");
        dialog.findChild<QLineEdit*>("outputs")->setText("sum");
        QVERIFY(dialog.spec().inputs == (std::vector<std::string>{"a", "b"}));
        dialog.show();
        QTimer::singleShot(0, &dialog, [&dialog] { dialog.accept(); });
        QCOMPARE(dialog.exec(), int(QDialog::Accepted));
        std::unique_ptr<Node> node = dialog.takeNode();
        QVERIFY(node);
        QCOMPARE(node->inputNames(), (std::vector<std::string>{"a", "b"}));
        QCOMPARE(node->outputNames(), std::vector<std::string>{"sum"});
    }

    void genericSettingsAreEditedUndoablyAndBadPortNamesRefused() {
        auto w = window(kExamples + "figure6-max.gratin");
        Document& doc = w->document();
        w->scene().selectNodes({"max"});
        settle();
        auto* inputs = w->parameters().settings()->findChild<QLineEdit*>("inputs");
        QVERIFY(inputs);
        QSignalSpy messages(w->parameters().settings(), &NodeSettingsEditor::message);
        inputs->setText("img1, gl_Position");
        emit inputs->editingFinished();
        QCOMPARE(messages.count(), 1);
        QCOMPARE(doc.node("max")->inputNames(), (std::vector<std::string>{"img1", "img2"}));
        QCOMPARE(inputs->text(), QString("img1, img2"));
        // A third input: the edges of the other two stay.
        inputs = w->parameters().settings()->findChild<QLineEdit*>("inputs");
        inputs->setText("img1, img2, img3");
        emit inputs->editingFinished();
        settle();
        QCOMPARE(doc.node("max")->inputCount(), 3);
        QCOMPARE(int(doc.graph().connections().size()), 2);
        doc.undoStack().undo();
        QCOMPARE(doc.node("max")->inputCount(), 2);
        // A new parameter becomes a uniform the code can use; a bad name is refused.
        settle();
        NodeSettingsEditor* settings = w->parameters().settings();
        settings->findChild<QLineEdit*>("newParameterName")->setText("gain");
        settings->findChild<QToolButton*>("addParameter")->click();
        settle();
        QVERIFY(doc.node("max")->parameters().find("gain"));
        QVERIFY(w->parameters().editor("gain"));
        auto* generic = dynamic_cast<GenericNode*>(doc.node("max"));
        QVERIFY(generic->header(gl::ShaderStage::Fragment).find("uniform float gain") !=
                std::string::npos);
        settings = w->parameters().settings();
        QSignalSpy refused(settings, &NodeSettingsEditor::message);
        settings->findChild<QLineEdit*>("newParameterName")->setText("not an identifier");
        settings->findChild<QToolButton*>("addParameter")->click();
        QCOMPARE(refused.count(), 1);
        doc.undoStack().setClean();
    }

    /** Issue 10: a plugin's node with a file setting gets the settings editor with no code in
     *  the workbench: a filtered picker, a choice, undo, and a path that follows Save As. */
    void aPluginNodeWithAFileGetsAPickerAndItsPathFollowsSaveAs() {
        qputenv("GRATIN_NODE_PATH", GRATIN_TEST_PLUGIN_DIR "/FilePlugin");
        QTemporaryDir dir;
        QDir(dir.path()).mkpath("a/numbers");
        QDir(dir.path()).mkpath("b");
        QFile numbers(dir.path() + "/a/numbers/one.txt");
        QVERIFY(numbers.open(QIODevice::WriteOnly));
        numbers.write("0.25\n");
        numbers.close();
        auto w = window();
        Document& doc = w->document();
        const QString node = doc.addNode("test.file-value", 1, QPointF(0, 0));
        doc.save(dir.path() + "/a/p.gratin");
        w->scene().selectNodes({node});
        settle();
        NodeSettingsEditor* settings = w->parameters().settings();
        QLineEdit* file = settings->fileField();
        QVERIFY(file);
        QCOMPARE(file->objectName(), QString("setting-values"));
        auto* channel = settings->findChild<QComboBox*>("setting-channel");
        QVERIFY(channel);
        QCOMPARE(channel->count(), 3);
        file->setText("numbers/one.txt");
        emit file->editingFinished();
        settle();
        QVERIFY2(doc.node(node)->error().empty(), doc.node(node)->error().c_str());
        channel = w->parameters().settings()->findChild<QComboBox*>("setting-channel");
        channel->setCurrentText("green");
        emit channel->activated(channel->currentIndex());
        settle();
        doc.gpu().makeCurrent();
        const Image value = gl::readbackImage(*doc.texture(node, 0));
        QCOMPARE(value.pixel(0, 0)[1], 0.25f);
        // Saved in another folder, the relative path names the same file from there.
        doc.save(dir.path() + "/b/p.gratin");
        QCOMPARE(doc.node(node)->settings().at("values").text(),
                 std::string("../a/numbers/one.txt"));
        QVERIFY(QString::fromStdString(doc.text()).contains("values=\"../a/numbers/one.txt\""));
        // Undo goes back through the setting edits one by one.
        doc.undoStack().undo();
        QCOMPARE(doc.node(node)->settings().at("channel").text(), std::string("red"));
        doc.undoStack().undo();
        QCOMPARE(doc.node(node)->settings().at("values").text(), std::string(""));
        doc.undoStack().setClean();
        qunsetenv("GRATIN_NODE_PATH");
    }

    /** A value the node refuses (a group port with a space) says why, and the field shows the
     *  node's value again. */
    void aRefusedSettingIsReportedAndTheFieldShowsTheNodesValue() {
        auto w = window(kExamples + "sharpen.gratin");
        Document& doc = w->document();
        const QString proxy = "sharpen/in image";
        QVERIFY(doc.node(proxy));
        const std::string port = doc.node(proxy)->settings().at("port").text();
        NodeSettingsEditor editor(doc, proxy);
        auto* field = editor.findChild<QLineEdit*>("setting-port");
        QVERIFY(field);
        QSignalSpy messages(&editor, &NodeSettingsEditor::message);
        field->setText("two words");
        emit field->editingFinished();
        QCOMPARE(messages.count(), 1);
        QVERIFY(messages.front().front().toString().contains("no spaces"));
        QCOMPARE(field->text().toStdString(), port);
        QCOMPARE(doc.node(proxy)->settings().at("port").text(), port);
        QVERIFY(!doc.undoStack().canUndo());
    }

    /** Issue 17: F (or the view's menu) frames the mesh again, undoably; another mesh file is
     *  framed anew, so the view is not left black. */
    void frameAllFramesTheMeshAndAnotherMeshIsFramedAnew() {
        auto w = window(kExamples + "object.gratin");
        Document& doc = w->document();
        w->scene().selectNodes({"angel"});
        settle();
        auto* mesh = dynamic_cast<GenericMeshNode*>(doc.node("angel"));
        QVERIFY(mesh && mesh->sceneBounds());
        ViewerWidget* viewer = w->viewer().viewer();
        QCOMPARE(viewer->source().node, QString("angel"));
        // Lost: the statue far off to the side, as after a wild pan.
        Camera lost = mesh->camera();
        lost.target += glm::vec3(5000.f, 0.f, 0.f);
        doc.setCamera("angel", lost);
        settle();
        // The empty view says why it may be empty, in the viewer and the log.
        QVERIFY(doc.drewNothing("angel"));
        QVERIFY(w->log().toPlainText().contains("node 'angel': nothing drawn"));
        Camera framed = lost;
        framed.fit(mesh->sceneBounds()->first, mesh->sceneBounds()->second);
        viewer->setFocus();
        QTest::keyClick(viewer, Qt::Key_F);
        settle();
        QCOMPARE(mesh->camera(), framed);
        QVERIFY(!doc.drewNothing("angel"));
        doc.undoStack().undo();
        settle();
        QCOMPARE(mesh->camera(), lost);
        // The same from the menu of a right click that does not drag.
        QTest::mouseClick(viewer, Qt::RightButton, {}, QPoint(40, 40));
        settle();
        auto* menu = viewer->findChild<QMenu*>("viewMenu");
        QVERIFY(menu);
        auto* frameAll = menu->findChild<QAction*>("frameAll");
        QVERIFY(frameAll && frameAll->isEnabled());
        frameAll->trigger();
        menu->close();
        settle();
        QCOMPARE(mesh->camera(), framed);
        // Another mesh, a thousand times smaller: framed anew, and drawn.
        doc.setSetting("angel", "mesh", GRATIN_SOURCE_DIR "/Testing/Data/tetrahedron.obj");
        settle();
        QVERIFY2(mesh->camera().distance < 20.f,
                 qPrintable(QString::number(mesh->camera().distance)));
        doc.gpu().makeCurrent();
        const Image shown = gl::readbackImage(*doc.texture("angel", 0));
        int covered = 0;
        for (std::size_t i = 3; i < shown.pixels.size(); i += 4) covered += shown.pixels[i] > 0.5f;
        QVERIFY2(covered > int(shown.pixels.size() / 4) / 20, qPrintable(QString::number(covered)));
        doc.undoStack().setClean();
    }

    /** Issue 11: a volume node is orbited and framed in the viewer as a mesh node is, and another
     *  volume file is framed anew. */
    void variantsOfAParameterFillTheComparisonInOneUndoStep() {
        auto w = window();
        QVERIFY(w->openFile(kExamples + "pattern.gratin"));
        settle();
        Document& doc = w->document();
        w->compareVariants("rings", "frequency", {"4", "30"});
        settle();
        QCOMPARE(int(doc.graph().nodeCount()), 3);
        const QList<SourceSelector*> selectors = w->comparison().selectors();
        QCOMPARE(int(selectors.size()), 3);
        QCOMPARE(selectors[0]->source().node, QString("rings"));
        const double expected[] = {12.0, 4.0, 30.0};  // the original keeps its value
        for (int i = 0; i < 3; ++i) {
            const Node* shown = doc.node(selectors[i]->source().node);
            QVERIFY(shown);
            QCOMPARE(shown->parameters().find("frequency")->component(0), expected[i]);
        }
        const QList<ViewerWidget*> views = w->comparison().views();
        QVERIFY(views[0]->grabFramebuffer() != views[1]->grabFramebuffer());
        QVERIFY(views[1]->grabFramebuffer() != views[2]->grabFramebuffer());
        // One undo step takes every copy away.
        doc.undoStack().undo();
        settle();
        QCOMPARE(int(doc.graph().nodeCount()), 1);
        // A value that is not a number adds nothing.
        w->compareVariants("rings", "frequency", {"8", "high"});
        settle();
        QCOMPARE(int(doc.graph().nodeCount()), 1);
    }

    void aVolumeIsOrbitedAndFramedLikeAMesh() {
        auto w = window(kExamples + "volume-dvr.gratin");
        Document& doc = w->document();
        w->scene().selectNodes({"head"});
        settle();
        auto* volume = dynamic_cast<GenericCameraNode*>(doc.node("head"));
        QVERIFY(volume && volume->sceneBounds());
        ViewerWidget* viewer = w->viewer().viewer();
        QCOMPARE(viewer->source().node, QString("head"));
        const Camera saved = volume->camera();
        const QPoint from(60, 60), to(100, 70);
        QTest::mousePress(viewer, Qt::LeftButton, {}, from);
        QTest::mouseMove(viewer, (from + to) / 2);
        QTest::mouseMove(viewer, to);
        QTest::mouseRelease(viewer, Qt::LeftButton, {}, to);
        settle();
        QVERIFY(volume->camera().yaw != saved.yaw);
        QVERIFY(volume->camera().pitch != saved.pitch);
        doc.undoStack().undo();
        settle();
        QCOMPARE(volume->camera(), saved);
        Camera lost = saved;
        lost.target += glm::vec3(0.f, 0.f, 4000.f);
        doc.setCamera("head", lost);
        settle();
        viewer->setFocus();
        QTest::keyClick(viewer, Qt::Key_F);
        settle();
        Camera framed = lost;
        framed.fit(volume->sceneBounds()->first, volume->sceneBounds()->second);
        QCOMPARE(volume->camera(), framed);
        // The probe says which voxel the centre's ray first meets, and its value.
        const gl::Texture2D* output = doc.texture("head", 0);
        viewer->probeAt(QPointF(output->width() / 2, output->height() / 2));
        QVERIFY(viewer->probe());
        QVERIFY2(viewer->probe()->volume.startsWith("volume: first visible voxel ("),
                 qPrintable(viewer->probe()->volume));
        // Another volume: the protein, 66 voxels of 1 where the head had 48 to 62 of 4.
        doc.setSetting("head", "volume", GRATIN_SOURCE_DIR "/Testing/Data/neghip.slc");
        settle();
        QCOMPARE(volume->camera().target, glm::vec3(32.5f));
        doc.gpu().makeCurrent();
        const Image shown = gl::readbackImage(*doc.texture("head", 0));
        int covered = 0;
        for (std::size_t i = 3; i < shown.pixels.size(); i += 4) covered += shown.pixels[i] > 0.1f;
        QVERIFY2(covered > int(shown.pixels.size() / 4) / 20, qPrintable(QString::number(covered)));
        doc.undoStack().setClean();
    }

    /** Issue 11: a transfer function is edited on its curve over the volume's histogram; each
     *  gesture is one undo step, and editing a preset's points makes them the node's own. */
    void aTransferFunctionIsEditedOnItsCurveUndoably() {
        auto w = window(kExamples + "volume-dvr.gratin");
        Document& doc = w->document();
        w->scene().selectNodes({"ramp"});
        settle();
        auto editor = [&] {
            auto* e = w->parameters().findChild<TransferFunctionEditor*>("transferFunctionEditor");
            if (!e) qFatal("no transfer-function editor");
            return e;
        };
        auto* ramp = dynamic_cast<nodes::TransferFunctionNode*>(doc.node("ramp"));
        QVERIFY(ramp);
        // The histogram counts every voxel of the MR head the ramp colours.
        std::size_t voxels = 0;
        for (std::size_t count : editor()->histogram()) voxels += count;
        QCOMPARE(voxels, std::size_t(48 * 62 * 42));
        // A preset, then a drag of its third point upwards: the points become the node's own.
        doc.setSetting("ramp", "preset", "viridis");
        settle();
        const std::vector<nodes::TransferPoint> viridis = ramp->points();
        const QString customPoints = QString::fromStdString(ramp->settings().at("points").text());
        const QPoint from = editor()->handlePosition(2).toPoint();
        QTest::mousePress(editor(), Qt::LeftButton, {}, from);
        QTest::mouseMove(editor(), from - QPoint(0, 10));
        QTest::mouseMove(editor(), from - QPoint(0, 25));
        QTest::mouseRelease(editor(), Qt::LeftButton, {}, from - QPoint(0, 25));
        settle();
        QCOMPARE(QString::fromStdString(ramp->settings().at("preset").text()), QString("custom"));
        QCOMPARE(ramp->points().size(), viridis.size());
        QVERIFY(ramp->points()[2].color.a > viridis[2].color.a + 0.05f);
        QCOMPARE(ramp->points()[1], viridis[1]);
        doc.undoStack().undo();
        settle();
        QCOMPARE(QString::fromStdString(ramp->settings().at("preset").text()), QString("viridis"));
        QCOMPARE(QString::fromStdString(ramp->settings().at("points").text()), customPoints);
        // A right-click during a drag is ignored: the drag goes on with the same points.
        const std::size_t before = ramp->points().size();
        const QPoint grab = editor()->handlePosition(1).toPoint();
        QTest::mousePress(editor(), Qt::LeftButton, {}, grab);
        QTest::mousePress(editor(), Qt::RightButton, {}, editor()->handlePosition(2).toPoint());
        QTest::mouseMove(editor(), grab + QPoint(3, -8));
        QTest::mouseRelease(editor(), Qt::RightButton, {}, grab + QPoint(3, -8));
        QTest::mouseRelease(editor(), Qt::LeftButton, {}, grab + QPoint(3, -8));
        settle();
        QCOMPARE(ramp->points().size(), before);
        doc.undoStack().undo();
        settle();
        // A double-click on the curve's area adds a point; a right-click on a handle removes it.
        const QPointF a = editor()->handlePosition(0), b = editor()->handlePosition(1);
        QTest::mouseDClick(editor(), Qt::LeftButton, {}, ((a + b) / 2).toPoint());
        settle();
        QCOMPARE(ramp->points().size(), viridis.size() + 1);
        QTest::mouseClick(editor(), Qt::RightButton, {}, editor()->handlePosition(1).toPoint());
        settle();
        QCOMPARE(ramp->points().size(), viridis.size());
        // A colour chosen for a point (what the colour dialog gives) is stored linear.
        editor()->setPointColour(0, QColor(255, 0, 0));
        settle();
        QCOMPARE(ramp->points()[0].color, glm::vec4(1.f, 0.f, 0.f, ramp->points()[0].color.a));
        doc.undoStack().setClean();
    }

    /** Issue 10: with the statue in the pipeline, undo re-reads no file and recompiles nothing
     *  it does not name. */
    void undoWithTheStatueInThePipelineReadsNoFile() {
        auto w = window(kExamples + "object.gratin");
        Document& doc = w->document();
        GenericNodeSpec spec;
        spec.inputs = {"image"};
        spec.outputs = {"result"};
        const QString shade = doc.addNode(makeGenericNode(doc.registry(), spec), QPointF(300, 0));
        settle();
        const std::uint64_t files = readers::filesRead();
        const std::uint64_t builds = gl::Program::buildCount();
        doc.connectPorts("angel", 0, shade, 0);
        settle();
        doc.undoStack().undo();
        settle();
        doc.setParameter("angel", "light", {0.0, 0.0, 1.0});
        settle();
        doc.undoStack().undo();
        settle();
        doc.undoStack().redo();
        settle();
        QCOMPARE(readers::filesRead(), files);
        QCOMPARE(gl::Program::buildCount(), builds);
        QCOMPARE(doc.node("angel")->parameters().at("light").component(2), 1.0);
        doc.undoStack().setClean();
    }

    void aNodeExportedAsANodeTypeIsInTheLibraryAfterReload() {
        QTemporaryDir dir;
        qputenv("GRATIN_NODE_PATH", dir.path().toUtf8());
        auto w = window(kExamples + "figure6-max.gratin");
        NodeTypeInfo info;
        info.id = "test.maximum";
        info.name = "Maximum";
        info.path = "Test/";
        QVERIFY(w->exportNode("max", info, dir.filePath("maximum.gratin-node")));
        QVERIFY(w->document().registry().find("test.maximum", 1));
        QVERIFY(w->library().itemOf("test.maximum", 1));
        const QString added = w->document().addNode("test.maximum", 1, QPointF(0, 400));
        w->document().connectPorts("img1", 0, added, 0);
        w->document().connectPorts("img2", 0, added, 1);
        settle();
        w->document().gpu().makeCurrent();
        QCOMPARE(gl::readbackImage(*w->document().texture(added, 0)).pixels,
                 gl::readbackImage(*w->document().texture("max", 0)).pixels);
        qunsetenv("GRATIN_NODE_PATH");
        w->document().undoStack().setClean();
    }

    void genericNodeSpecMakesANodeAndNamesWhatIsWrong() {
        auto w = window();
        GenericNodeSpec spec;
        spec.inputs = {"src"};
        spec.parameters.push_back({"gain", "float", "2", 0, 4});
        std::unique_ptr<Node> node = makeGenericNode(w->document().registry(), spec);
        QCOMPARE(node->inputCount(), 1);
        QCOMPARE(node->parameters().at("gain").component(0), 2.0);
        const QString name = w->document().addNode(std::move(node), QPointF(0, 0));
        settle();
        QVERIFY(w->document().node(name)->error().empty());
        spec.inputs = {"gl_bad"};
        try {
            makeGenericNode(w->document().registry(), spec);
            QFAIL("a port named gl_bad was accepted");
        } catch (const Error& e) {
            QVERIFY(std::string(e.what()).find("inputs / outputs") != std::string::npos);
        }
        spec.inputs = {"src"};
        spec.parameters = {{"gain", "float", "not a number", 0, 1}};
        try {
            makeGenericNode(w->document().registry(), spec);
            QFAIL("a bad default was accepted");
        } catch (const Error& e) {
            QVERIFY(std::string(e.what()).find("parameter 'gain'") != std::string::npos);
        }
        w->document().undoStack().setClean();
    }
};

int main(int argc, char** argv) {
    configureOpenGL();
    Application app(argc, argv);
    QApplication::setOrganizationName("gratin-tests");
    QApplication::setApplicationName("workbench");
    GpuContext gpu;
    if (qEnvironmentVariableIsSet("GRATIN_EDIT_AND_WAIT")) return editAndWait(gpu);
    WorkbenchTest test(gpu);
    return QTest::qExec(&test, argc, argv);
}

#include "WorkbenchTest.moc"
